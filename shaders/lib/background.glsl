// background.glsl — radiance of rays that leave the scene. C++ twin:
// host/cpu/background.cpp.
//
// Image backgrounds read texture globals.background_texture:
//   BACKGROUND_SCREEN   at uv = (film.x, 1 - film.y): the picture fills the
//                       frame, upright (texture v runs up, the film's y down).
//   BACKGROUND_LATLONG  by direction d (unit), an equirectangular map:
//                       u = 0.5 + atan(d.x, -d.z) / 2 pi, v = 0.5 + asin(d.y) / pi,
//                       so the image centre is straight ahead along -z, u
//                       grows to the right (+x) seen from inside, v = 1 is
//                       straight up; straight up and down take u = 0.5.
// With textures off (--no-textures) or no texture, they show background_a.
#ifndef VKRAY_LIB_BACKGROUND_GLSL
#define VKRAY_LIB_BACKGROUND_GLSL

#include "lib/constants.glsl"
#include "lib/scene_bindings.glsl"
#include "lib/texture_read.glsl"

/// The latitude-longitude uv of unit direction d (see the file comment).
vec2 latlong_uv(vec3 d) {
  float u = d.x == 0.0 && d.z == 0.0 ? 0.5 : 0.5 + atan(d.x, -d.z) / TWO_PI;
  float v = 0.5 + asin(clamp(d.y, -1.0, 1.0)) / PI;
  return vec2(u, v);
}

/// Does the background read its texture (an image background with textures on)?
bool background_textured() {
  uint type = globals.background_type;
  bool image = type == BACKGROUND_SCREEN || type == BACKGROUND_LATLONG;
  return image && textures_enabled != 0u && globals.textures_on != 0u &&
         globals.background_texture != TEXTURE_NONE;
}

/// The background by direction without its texture: the gradient or the
/// constant colour, and 1 where the texture is the colour.
vec3 background_base(vec3 direction) {
  if (globals.background_type == BACKGROUND_GRADIENT)
    return mix(globals.background_b.rgb, globals.background_a.rgb, 0.5 * direction.y + 0.5);
  return background_textured() ? vec3(1.0) : globals.background_a.rgb;
}

/// The read of the background's texture by direction (or at the film
/// position, BACKGROUND_SCREEN); no read where it has none.
TextureRead background_read(vec3 direction, vec2 film) {
  if (globals.background_type == BACKGROUND_GRADIENT || !background_textured())
    return no_texture_read();
  vec2 uv = globals.background_type == BACKGROUND_SCREEN ? vec2(film.x, 1.0 - film.y)
                                                         : latlong_uv(direction);
  return texture_read(globals.background_texture, uv, direction);
}

/// Constant colour, a gradient from bottom (-y) to top (+y), or an image in
/// screen space or by direction. `film` is the camera sample's film position
/// in [0, 1]^2 (x right, y down). Exactly the base times the read (one of
/// them is 1).
vec3 background(vec3 direction, vec2 film) {
  return background_base(direction) * read_texture_rgb(background_read(direction, film));
}

#endif
