// background.h — C++ twin of shaders/lib/background.glsl.
#pragma once

#include "render/scene_buffers.h"

namespace vkray::cpu {

/// Constant colour, or a gradient from bottom (-y) to top (+y).
glm::vec3 background(const SceneBuffers& scene, glm::vec3 direction, glm::vec2 film);

} // namespace vkray::cpu
