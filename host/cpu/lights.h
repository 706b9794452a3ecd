// lights.h — C++ twin of shaders/lib/lights.glsl: point, spot, directional,
// sphere, quad and disk lights, which both integrators sample, and the
// Whitted integrator's Blinn–Phong reflection.
#pragma once

#include "cpu/scene_intersect.h"
#include "render/scene_buffers.h"

namespace vkray::cpu {

/// 1 / (c0 + c1 d + c2 d^2); the default (0, 0, 1) is the inverse square law.
float light_attenuation(const LightData& light, float distance);
/// kd (n.l) + ks (n.h)^shininess for unit n, l, v with n.l > 0.
glm::vec3 blinn_phong(const MaterialData& m, glm::vec3 n, glm::vec3 l, glm::vec3 v);

/// A spot light's falloff towards unit direction w (leaving the light):
/// t^exponent, t = clamp((cos θ - cos_outer) / (cos_inner - cos_outer), 0, 1).
float spot_falloff(const LightData& light, glm::vec3 w);

/// Shadow samples per shading point: `samples` for lights with an extent,
/// else (point lights, samples 0) one.
uint32_t light_sample_count(const LightData& light, uint32_t samples);

/// A point of a light and the light arriving at p from it.
struct LightSample {
  glm::vec3 position{0};
  glm::vec3 radiance{0};
};
/// The light's point for u in [0, 1)^2 (its centre unless `soft`; for a
/// directional light a point 1e18 back along its direction).
LightSample sample_light(const LightData& light, glm::vec3 p, glm::vec2 u, bool soft);

/// Is the segment from p (offset along n by the shadow epsilon) to q blocked
/// at `time` within `reach` of its length (1: up to q)? `alpha_key` is the
/// shadow ray's coverage key.
bool segment_occluded(const SceneBuffers& scene, const TraversalOptions& traversal, glm::vec3 p,
                      glm::vec3 n, glm::vec3 q, float time, uint32_t alpha_key, float reach);

/// Is the segment from p to the light blocked at `time` (segment_occluded)?
bool light_occluded(const SceneBuffers& scene, const TraversalOptions& traversal, glm::vec3 p,
                    glm::vec3 n, glm::vec3 light_position, float time, uint32_t alpha_key);

} // namespace vkray::cpu
