// integrators.h — C++ twins of the integrator kernels' integrate():
// whitted() of shaders/whitted.comp, debug() of shaders/debug.comp.
#pragma once

#include "cpu/ray.h"
#include "render/kernel_options.h"
#include "render/scene_buffers.h"

namespace vkray::cpu {

/// Direct lighting: ambient + Blinn–Phong from each point light, hard shadows.
glm::vec3 whitted(const SceneBuffers& scene, const KernelOptions& options, const Ray& ray,
                  uint32_t pixel_index, uint32_t sample_index);
/// 0.5 n + 0.5 of the normal facing the viewer; black for misses.
glm::vec3 debug(const SceneBuffers& scene, const KernelOptions& options, const Ray& ray,
                uint32_t pixel_index, uint32_t sample_index);

} // namespace vkray::cpu
