// texture_bindings.glsl — the texture table and the texel words, as laid out
// in shaders/shared/texture_layout.h, for shaders/lib/textures.glsl.
//
// A kernel reaches the table by device address by defining
// TEXTURE_TABLE_ADDRESS (a uvec2 expression, as TEXEL_ADDRESS below;
// scene_bindings.glsl: globals.textures_address), or picks its binding by
// defining TEXTURE_TABLE_BINDING before its first include of textures.glsl (a
// test kernel puts it at 0); with neither it is BINDING_TEXTURE_TABLE (20),
// read-only in set 0. The texel
// words are reached by buffer device address, so that no binding limits
// their size: the kernel defines TEXEL_ADDRESS as an expression of type uvec2
// (lo, hi) that is in scope where textures.glsl's functions are defined
// (scene_bindings.glsl: globals.texels_address), and enables
// GL_EXT_buffer_reference and GL_EXT_buffer_reference_uvec2.
#ifndef VKRAY_LIB_TEXTURE_BINDINGS_GLSL
#define VKRAY_LIB_TEXTURE_BINDINGS_GLSL

#include "shared/texture_layout.h"

#ifndef TEXEL_ADDRESS
#error "define TEXEL_ADDRESS (the uvec2 device address of the texel words) before textures.glsl"
#endif

#ifdef TEXTURE_TABLE_ADDRESS
// the table by device address: a lane's TextureData is then a gather, not
// eight bounds-checked loads (lavapipe), at every place that reads a texture
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer TextureTable {
  TextureData items[];
};
#define textures (TextureTable(TEXTURE_TABLE_ADDRESS).items)
#else
#ifndef TEXTURE_TABLE_BINDING
#define TEXTURE_TABLE_BINDING BINDING_TEXTURE_TABLE
#endif
layout(std430, set = 0, binding = TEXTURE_TABLE_BINDING) readonly buffer TextureTableBuffer {
  TextureData textures[];
};
#endif
// the texel words: one word a texel of 8-bit images, the decode tables
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer TexelWords {
  uint words[];
};
// the same words as vec4, for TEXEL_FORMAT_RGBA32F runs (first_word a multiple of 4)
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer TexelFloats {
  vec4 texels[];
};

#endif
