// background.glsl — radiance of rays that leave the scene. C++ twin:
// host/cpu/background.cpp.
#ifndef VKRAY_LIB_BACKGROUND_GLSL
#define VKRAY_LIB_BACKGROUND_GLSL

#include "lib/scene_bindings.glsl"

/// Constant colour, or a gradient from bottom (-y) to top (+y). `film` is
/// the camera sample's film position in [0, 1]^2 (x right, y down).
vec3 background(vec3 direction, vec2 film) {
  if (globals.image.z == BACKGROUND_GRADIENT)
    return mix(globals.background_b.rgb, globals.background_a.rgb, 0.5 * direction.y + 0.5);
  return globals.background_a.rgb;
}

#endif
