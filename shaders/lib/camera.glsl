// camera.glsl — primary rays: a pinhole or an orthographic camera, either
// with a thin lens for depth of field (Potmesil and Chakravarty, "A Lens and
// Aperture Camera Model for Synthetic Image Generation", SIGGRAPH 1981; Cook,
// Porter and Carpenter, "Distributed Ray Tracing", SIGGRAPH 1984). The
// orthographic lens is telecentric: its chief rays are parallel. C++ twin:
// host/cpu/camera.cpp.
#ifndef VKRAY_LIB_CAMERA_GLSL
#define VKRAY_LIB_CAMERA_GLSL

#include "lib/ray.glsl"
#include "shared/scene_layout.h"

/// True for CAMERA_ORTHOGRAPHIC (camera.projection).
bool camera_orthographic(CameraData camera) {
  return camera.projection == CAMERA_ORTHOGRAPHIC;
}

/// Film point `film` in [0, 1]^2 (x right, y down) as (sx, sy) in [-1, 1]^2
/// (y up), shifted by shift_right and shift_up off the axis (an off-centre window).
vec2 camera_film_offset(CameraData camera, vec2 film) {
  return vec2(2.0 * film.x - 1.0 + camera.shift_right, 1.0 - 2.0 * film.y + camera.shift_up);
}

/// Where the pinhole ray through `film` starts: the eye point (perspective)
/// or the film point on the plane through it (orthographic).
vec3 camera_origin(CameraData camera, vec2 film) {
  if (!camera_orthographic(camera)) return camera.origin.xyz;
  vec2 s = camera_film_offset(camera, film);
  return camera.origin.xyz + s.x * camera.right.xyz + s.y * camera.up.xyz;
}

/// The pinhole ray's direction through `film`: towards the film point
/// (perspective; an off-centre window is an asymmetric frustum) or forward
/// (orthographic).
vec3 camera_direction(CameraData camera, vec2 film) {
  if (camera_orthographic(camera)) return camera.forward.xyz;
  vec2 s = camera_film_offset(camera, film);
  return normalize(camera.forward.xyz + s.x * camera.right.xyz + s.y * camera.up.xyz);
}

/// The camera ray through `film` at `time`. With a lens (camera.aperture_radius > 0)
/// it leaves `lens_point` of the lens plane (camera right and up, from
/// sample_thin_lens, around the pinhole ray's origin) towards where the
/// pinhole ray meets the plane of focus, `focus_distance` along forward;
/// without one it is the pinhole ray.
Ray camera_ray(CameraData camera, vec2 film, vec2 lens_point, float focus_distance, float time) {
  Ray ray;
  ray.origin = camera_origin(camera, film);
  ray.direction = camera_direction(camera, film);
  ray.time = time;
  if (camera.aperture_radius > 0.0) {
    vec3 focus = ray.origin + (focus_distance / dot(ray.direction, camera.forward.xyz)) * ray.direction;
    ray.origin += lens_point.x * normalize(camera.right.xyz) + lens_point.y * normalize(camera.up.xyz);
    ray.direction = normalize(focus - ray.origin);
  }
  return ray;
}

#endif
