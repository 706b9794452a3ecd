// whitted_emitters.h — C++ twin of shaders/lib/whitted_emitters.glsl: the
// Whitted integrator's direct light from emissive surfaces, sampled as area
// lights through the path tracer's emitter table functions (cpu/emitters.h).
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "cpu/scene_intersect.h"
#include "render/scene_buffers.h"

namespace vkray::cpu {

/// The sub-seed of emitter sample k: a light's block after the scene's last.
uint32_t emitter_sub_seed(uint32_t seed, uint32_t light_count, uint32_t k);

/// Blinn–Phong light from the scene's emitters at p (shading normal n,
/// geometric normal ng, both facing `view`): `count` stratified samples of
/// ray `key`'s DIM_LIGHT_U/V, each emitter picked with DIM_GLOSSY_U, its
/// shadow ray's coverage key DIM_GLOSSY_V; Le f / pdf averaged; no shadow
/// rays unless `shadows`.
glm::vec3 emitter_shading(const SceneBuffers& scene, const TraversalOptions& traversal,
                          const MaterialData& m, glm::vec3 p, glm::vec3 n, glm::vec3 ng,
                          glm::vec3 view, float time, uint32_t key, uint32_t count, bool shadows,
                          uint32_t pixel_index, uint32_t sample_index);

} // namespace vkray::cpu
