// texture_bindings.glsl — the texture table and the texel buffer, as laid out
// in shaders/shared/texture_layout.h, for shaders/lib/textures.glsl.
//
// A kernel picks the bindings by defining TEXTURE_TABLE_BINDING and
// TEXEL_BINDING before its first include of textures.glsl (a test kernel puts
// them at 0 and 1); left undefined they are BINDING_TEXTURE_TABLE (20) and
// BINDING_TEXELS (21). Both buffers are read-only and sit in set 0.
#ifndef VKRAY_LIB_TEXTURE_BINDINGS_GLSL
#define VKRAY_LIB_TEXTURE_BINDINGS_GLSL

#include "shared/texture_layout.h"

#ifndef TEXTURE_TABLE_BINDING
#define TEXTURE_TABLE_BINDING BINDING_TEXTURE_TABLE
#endif
#ifndef TEXEL_BINDING
#define TEXEL_BINDING BINDING_TEXELS
#endif

layout(std430, set = 0, binding = TEXTURE_TABLE_BINDING) readonly buffer TextureTableBuffer {
  TextureData textures[];
};
layout(std430, set = 0, binding = TEXEL_BINDING) readonly buffer TexelBuffer {
  vec4 texels[];  // linear RGBA; each image row-major from its first_texel, bottom row first
};

#endif
