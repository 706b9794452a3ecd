// camera.glsl — primary rays. C++ twin: host/cpu/camera.cpp.
#ifndef VKRAY_LIB_CAMERA_GLSL
#define VKRAY_LIB_CAMERA_GLSL

#include "lib/ray.glsl"
#include "shared/scene_layout.h"

/// The pinhole ray through film point `film` in [0, 1]^2 (x right, y down).
Ray camera_ray(CameraData camera, vec2 film) {
  float sx = 2.0 * film.x - 1.0;
  float sy = 1.0 - 2.0 * film.y;
  Ray ray;
  ray.origin = camera.origin.xyz;
  ray.direction = normalize(camera.forward.xyz + sx * camera.right.xyz + sy * camera.up.xyz);
  return ray;
}

#endif
