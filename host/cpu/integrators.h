// integrators.h — C++ twins of the integrator kernels' integrate():
// whitted() of shaders/whitted.comp, debug() of shaders/debug.comp.
#pragma once

#include <atomic>

#include "cpu/aov.h"
#include "core/ray.h"
#include "cpu/scene_intersect.h"
#include "render/kernel_options.h"
#include "render/scene_buffers.h"

namespace vkray::cpu {

/// What a kernel sees: the scene's buffers and its specialization constants.
struct Kernel {
  const SceneBuffers& scene;
  KernelOptions options;
  KernelSpec spec;
  std::atomic<uint32_t>* nonfinite = nullptr; ///< COUNTER_NONFINITE
  TraversalOptions traversal() const { return {options.use_bvh, spec.mesh_bounds}; }
};

// Each integrator returns the sample's radiance and, when kernel.options.aovs
// is set, fills in `aov` (cpu/aov.h), which starts as aov_miss().

/// Direct lighting: ambient + Blinn–Phong from each point light, hard shadows.
glm::vec3 whitted(const Kernel& kernel, const Ray& ray, glm::vec2 film_point, uint32_t pixel_index,
                  uint32_t sample_index, AovSample& aov);
/// Path tracing with NEE, MIS and Russian roulette (shaders/path.comp).
glm::vec3 path(const Kernel& kernel, const Ray& ray, glm::vec2 film_point, uint32_t pixel_index,
               uint32_t sample_index, AovSample& aov);
/// Veach's power heuristic (beta = 2) for the strategy with pdf a against b.
float power_heuristic(float a, float b);
/// The emitter entry of the surface a ray hit, EMITTER_NONE if it is not one.
uint32_t hit_emitter(const SceneBuffers& scene, const Hit& hit);
/// The probability that the path tracer's NEE samples the environment rather
/// than an emitter: 0 without an environment light, 1 with nothing else, else 1/2.
float environment_probability(const SceneGlobals& globals);
/// Debug views: shading normals, or BVH nodes visited as a heatmap.
/// They write no AOVs.
glm::vec3 debug(const Kernel& kernel, const Ray& ray, glm::vec2 film_point, uint32_t pixel_index,
                uint32_t sample_index, AovSample& aov);

} // namespace vkray::cpu
