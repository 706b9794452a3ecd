// whitted_emitters.cpp — see whitted_emitters.h; the same steps as
// shaders/lib/whitted_emitters.glsl (Cook, Porter and Carpenter 1984;
// Shirley, Wang and Zimmerman 1996: Le f / pdf per sample).
#include "cpu/whitted_emitters.h"

#include <cmath>

#include "cpu/emitters.h"
#include "cpu/lights.h"
#include "cpu/rng.h"
#include "cpu/sampling.h"

namespace vkray::cpu {

uint32_t emitter_sub_seed(uint32_t seed, uint32_t light_count, uint32_t k) {
  return sub_seed(seed, (light_count + 1) * MAX_LIGHT_SAMPLES + k + 1);
}

glm::vec3 emitter_shading(const SceneBuffers& scene, const TraversalOptions& traversal,
                          const MaterialData& m, glm::vec3 p, glm::vec3 n, glm::vec3 ng,
                          glm::vec3 view, float time, uint32_t key, uint32_t count, bool shadows,
                          uint32_t pixel_index, uint32_t sample_index) {
  if (scene.globals.emitter_count == 0) return glm::vec3(0);
  uint32_t seed = scene.globals.seed;
  uint32_t light_count = scene.globals.light_count;
  uint32_t dim_u = ray_dimension(key, DIM_LIGHT_U), dim_v = ray_dimension(key, DIM_LIGHT_V);
  glm::vec3 sum(0);
  for (uint32_t k = 0; k < count; ++k) {
    uint32_t s = emitter_sub_seed(seed, light_count, k);
    glm::vec2 u = stratified_sample(k, count, {rng(pixel_index, sample_index, dim_u, s),
                                               rng(pixel_index, sample_index, dim_v, s)});
    float u_pick = rng(pixel_index, sample_index, ray_dimension(key, DIM_GLOSSY_U), s);
    EmitterSample es = sample_emitter(scene, pick_emitter(scene, u_pick), p, u);
    glm::vec3 radiance = emitter_sample_radiance(scene, es);
    if (!(es.pdf > 0) || !(radiance.x > 0 || radiance.y > 0 || radiance.z > 0)) continue;
    // a point of the surface's own emitter at p itself (a sphere sampled from
    // its surface): no direction; NaN fails the test too
    glm::vec3 to_light = es.position - p;
    float distance = glm::length(to_light);
    if (!(distance > 0)) continue;
    glm::vec3 l = to_light / distance;
    if (!(glm::dot(n, l) > 0)) continue;
    if (shadows &&
        emitter_occluded(scene, traversal, p, ng, es.position, time,
                         rng_bits(pixel_index, sample_index, ray_dimension(key, DIM_GLOSSY_V), s)))
      continue;
    sum += radiance * blinn_phong(m, n, l, view) / es.pdf;
  }
  return sum / float(count);
}

} // namespace vkray::cpu
