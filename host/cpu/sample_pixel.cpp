// sample_pixel.cpp — see sample_pixel.h.
#include "cpu/sample_pixel.h"

#include "cpu/camera.h"
#include "cpu/rng.h"

namespace vkray::cpu {

glm::vec2 film_sample(const SceneBuffers& scene, glm::uvec2 pixel, uint32_t pixel_index,
                      uint32_t sample_index) {
  glm::vec2 jitter(0.5f);
  if (scene.globals.settings.x > 1) {
    uint32_t seed = scene.globals.image.w;
    jitter = {rng(pixel_index, sample_index, DIM_FILM_X, seed),
              rng(pixel_index, sample_index, DIM_FILM_Y, seed)};
  }
  return (glm::vec2(pixel) + jitter) / glm::vec2(scene.globals.image.x, scene.globals.image.y);
}

glm::vec4 sample_pixel(const Kernel& kernel, IntegrateFn integrate, glm::uvec2 pixel,
                       uint32_t first, uint32_t count) {
  const SceneBuffers& scene = kernel.scene;
  uint32_t pixel_index = pixel.y * scene.globals.image.x + pixel.x;
  glm::vec3 sum(0);
  for (uint32_t k = 0; k < count; ++k) {
    uint32_t sample_index = first + k;
    Ray ray = camera_ray(scene.globals.camera, film_sample(scene, pixel, pixel_index, sample_index));
    sum += integrate(kernel, ray, pixel_index, sample_index);
  }
  return glm::vec4(sum, float(count));
}

} // namespace vkray::cpu
