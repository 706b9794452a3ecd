// lights.h — C++ twin of shaders/lib/lights.glsl: point lights and the
// Blinn–Phong reflection of the Whitted integrator.
#pragma once

#include "cpu/scene_intersect.h"
#include "render/scene_buffers.h"

namespace vkray::cpu {

/// 1 / (c0 + c1 d + c2 d^2); the default (0, 0, 1) is the inverse square law.
float light_attenuation(const LightData& light, float distance);
/// kd (n.l) + ks (n.h)^shininess for unit n, l, v with n.l > 0.
glm::vec3 blinn_phong(const MaterialData& m, glm::vec3 n, glm::vec3 l, glm::vec3 v);
/// Is the segment from p (offset along n by the shadow epsilon) to the light blocked?
bool light_occluded(const SceneBuffers& scene, const TraversalOptions& traversal, glm::vec3 p,
                    glm::vec3 n, glm::vec3 light_position);

} // namespace vkray::cpu
