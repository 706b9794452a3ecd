// camera.h — C++ twin of shaders/lib/camera.glsl.
#pragma once

#include "cpu/ray.h"
#include "shared/scene_layout.h"

namespace vkray::cpu {

/// The pinhole ray through film point `film` in [0, 1]^2 (x right, y down).
Ray camera_ray(const CameraData& camera, glm::vec2 film);

} // namespace vkray::cpu
