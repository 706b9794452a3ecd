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
#include "lib/textures.glsl"

/// The latitude-longitude uv of unit direction d (see the file comment).
vec2 latlong_uv(vec3 d) {
  float u = d.x == 0.0 && d.z == 0.0 ? 0.5 : 0.5 + atan(d.x, -d.z) / TWO_PI;
  float v = 0.5 + asin(clamp(d.y, -1.0, 1.0)) / PI;
  return vec2(u, v);
}

/// Constant colour, a gradient from bottom (-y) to top (+y), or an image in
/// screen space or by direction. `film` is the camera sample's film position
/// in [0, 1]^2 (x right, y down).
vec3 background(vec3 direction, vec2 film) {
  uint type = globals.background_type;
  if (type == BACKGROUND_GRADIENT)
    return mix(globals.background_b.rgb, globals.background_a.rgb, 0.5 * direction.y + 0.5);
  bool image = type == BACKGROUND_SCREEN || type == BACKGROUND_LATLONG;
  if (image && textures_enabled != 0u && globals.textures_on != 0u &&
      globals.background_texture != TEXTURE_NONE) {
    vec2 uv = type == BACKGROUND_SCREEN ? vec2(film.x, 1.0 - film.y) : latlong_uv(direction);
    return evaluate_texture(globals.background_texture, uv, direction).rgb;
  }
  return globals.background_a.rgb;
}

#endif
