// camera.h — C++ twin of shaders/lib/camera.glsl: pinhole and orthographic
// camera rays, either with a thin lens (Potmesil and Chakravarty 1981; Cook,
// Porter and Carpenter 1984; telecentric for the orthographic camera).
#pragma once

#include "core/ray.h"
#include "shared/scene_layout.h"

namespace vkray::cpu {

/// True for CAMERA_ORTHOGRAPHIC (camera.projection).
bool camera_orthographic(const CameraData& camera);

/// Film point `film` in [0, 1]^2 (x right, y down) as (sx, sy) in [-1, 1]^2
/// (y up), shifted by shift_right and shift_up (an off-centre window).
glm::vec2 camera_film_offset(const CameraData& camera, glm::vec2 film);

/// Where the pinhole ray through `film` starts: the eye point (perspective)
/// or the film point on the plane through it (orthographic).
glm::vec3 camera_origin(const CameraData& camera, glm::vec2 film);

/// The pinhole ray's direction through `film`: towards the film point
/// (perspective) or forward (orthographic).
glm::vec3 camera_direction(const CameraData& camera, glm::vec2 film);

/// The camera ray through `film` at `time`; with a lens (camera.aperture_radius > 0)
/// from `lens_point` (around the pinhole ray's origin) towards where the
/// pinhole ray meets the plane of focus at `focus_distance`.
Ray camera_ray(const CameraData& camera, glm::vec2 film, glm::vec2 lens_point,
               float focus_distance, float time);

} // namespace vkray::cpu
