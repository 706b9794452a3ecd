// camera.h — C++ twin of shaders/lib/camera.glsl: pinhole and thin-lens
// camera rays (Potmesil and Chakravarty 1981; Cook, Porter and Carpenter 1984).
#pragma once

#include "cpu/ray.h"
#include "shared/scene_layout.h"

namespace vkray::cpu {

/// The pinhole direction through film point `film` in [0, 1]^2 (x right, y down).
glm::vec3 camera_direction(const CameraData& camera, glm::vec2 film);

/// The camera ray through `film` at `time`; with a lens (camera.lens.x > 0)
/// from `lens_point` towards the plane of focus at `focus_distance`.
Ray camera_ray(const CameraData& camera, glm::vec2 film, glm::vec2 lens_point,
               float focus_distance, float time);

} // namespace vkray::cpu
