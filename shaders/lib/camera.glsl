// camera.glsl — primary rays: a pinhole, or a thin lens for depth of field
// (Potmesil and Chakravarty, "A Lens and Aperture Camera Model for Synthetic
// Image Generation", SIGGRAPH 1981; Cook, Porter and Carpenter, "Distributed
// Ray Tracing", SIGGRAPH 1984). C++ twin: host/cpu/camera.cpp.
#ifndef VKRAY_LIB_CAMERA_GLSL
#define VKRAY_LIB_CAMERA_GLSL

#include "lib/ray.glsl"
#include "shared/scene_layout.h"

/// The pinhole direction through film point `film` in [0, 1]^2 (x right, y down);
/// right.w and up.w shift the window off the axis (an asymmetric frustum).
vec3 camera_direction(CameraData camera, vec2 film) {
  float sx = 2.0 * film.x - 1.0 + camera.right.w;
  float sy = 1.0 - 2.0 * film.y + camera.up.w;
  return normalize(camera.forward.xyz + sx * camera.right.xyz + sy * camera.up.xyz);
}

/// The camera ray through `film` at `time`. With a lens (camera.lens.x > 0)
/// it leaves `lens_point` of the lens plane (camera right and up, from
/// sample_thin_lens) towards where the pinhole ray meets the plane of focus,
/// `focus_distance` along forward; without one it is the pinhole ray.
Ray camera_ray(CameraData camera, vec2 film, vec2 lens_point, float focus_distance, float time) {
  Ray ray;
  ray.origin = camera.origin.xyz;
  ray.direction = camera_direction(camera, film);
  ray.time = time;
  if (camera.lens.x > 0.0) {
    vec3 focus = ray.origin + (focus_distance / dot(ray.direction, camera.forward.xyz)) * ray.direction;
    ray.origin += lens_point.x * normalize(camera.right.xyz) + lens_point.y * normalize(camera.up.xyz);
    ray.direction = normalize(focus - ray.origin);
  }
  return ray;
}

#endif
