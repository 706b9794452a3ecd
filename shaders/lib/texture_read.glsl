// texture_read.glsl — a texture read named before it is made: which texture,
// at which uv and object-space point. lavapipe inlines every call of
// evaluate_texture (image filtering with its wrap modes and texel formats,
// checkerboards, noise), so a kernel compiles that code once for each place
// that reads a texture. A light's texture is therefore carried as a read:
// sample_emitter returns the read of the emission texture at the point it
// sampled, background_read the read of the background a ray leaves by, and
// the path tracer makes the one read of the light a ray reaches where that
// ray's turn of its loop ends (path.comp). C++ twin: host/cpu/texture_read.cpp.
#ifndef VKRAY_LIB_TEXTURE_READ_GLSL
#define VKRAY_LIB_TEXTURE_READ_GLSL

#include "lib/scene_bindings.glsl"
#include "lib/textures.glsl"

/// Texture `texture` (TEXTURE_NONE: no read) at uv, procedural textures at
/// the object-space point.
struct TextureRead {
  uint texture;
  vec2 uv;
  vec3 point;
};

/// The read of texture `texture` at uv and the object-space point.
TextureRead texture_read(uint texture, vec2 uv, vec3 point) {
  TextureRead r;
  r.texture = texture;
  r.uv = uv;
  r.point = point;
  return r;
}

/// No read: read_texture_rgb gives 1.
TextureRead no_texture_read() { return texture_read(TEXTURE_NONE, vec2(0.0), vec3(0.0)); }

/// The value of read r, 1 for no read (a light without a texture; an empty
/// material slot, which apply_texture_values leaves alone).
vec4 texture_read_value(TextureRead r) {
  return r.texture == TEXTURE_NONE ? vec4(1.0) : evaluate_texture(r.texture, r.uv, r.point);
}

/// The rgb of read r; 1 for no read or with textures off (SPEC_TEXTURES,
/// --no-textures).
vec3 read_texture_rgb(TextureRead r) {
  if (textures_enabled == 0u || globals.textures_on == 0u) return vec3(1.0);
  return texture_read_value(r).rgb;
}

#endif
