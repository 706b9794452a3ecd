// sample_pixel.h — C++ twin of shaders/lib/sample_pixel.glsl: the per-pixel
// sample loop every integrator shares, with the film, lens and time samples.
#pragma once

#include "cpu/integrators.h"

namespace vkray::cpu {

/// One integrator's integrate(): radiance along a camera ray that went
/// through `film_point` in [0, 1]^2.
using IntegrateFn = glm::vec3 (*)(const Kernel&, const Ray&, glm::vec2 film_point,
                                  uint32_t pixel_index, uint32_t sample_index, AovSample& aov);

/// Film position of a sample: the pixel centre at 1 spp or --aa none, else
/// a stratum (jittered or its centre) warped by the reconstruction filter.
glm::vec2 film_sample(const SceneBuffers& scene, glm::uvec2 pixel, uint32_t pixel_index,
                      uint32_t sample_index);

/// The sample's time in the shutter interval.
float time_sample(const SceneBuffers& scene, uint32_t pixel_index, uint32_t sample_index);

/// The pixel's film sum with samples [first, first + count) added, each onto
/// the running sum in sample order (so batching never changes the float
/// sums), and count added to alpha. As the GPU kernel's sample_pixel.glsl.
/// With kernel.options.aovs, `aov_sums` (the pixel's AOV_FILM_STRIDE sums
/// in the AOV film) get the samples' AOVs added the same way.
glm::vec4 sample_pixel(const Kernel& kernel, IntegrateFn integrate, glm::uvec2 pixel,
                       uint32_t first, uint32_t count, const glm::vec4& film_sum,
                       glm::vec4* aov_sums = nullptr);

} // namespace vkray::cpu
