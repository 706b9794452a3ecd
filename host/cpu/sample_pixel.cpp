// sample_pixel.cpp — see sample_pixel.h.
#include "cpu/sample_pixel.h"

#include <algorithm>

#include "cpu/camera.h"
#include "cpu/rng.h"
#include "cpu/sampling.h"

namespace vkray::cpu {

glm::vec2 film_sample(const SceneBuffers& scene, glm::uvec2 pixel, uint32_t pixel_index,
                      uint32_t sample_index) {
  const SceneGlobals& g = scene.globals;
  uint32_t spp = g.spp;
  uint32_t aa = g.aa;
  glm::vec2 offset(0);
  if (spp > 1 && aa != AA_NONE) {
    glm::vec2 u;
    if (aa == AA_GRID) {
      u = grid_sample(sample_index, spp);
    } else {
      uint32_t seed = g.seed;
      u = stratified_sample(sample_index, spp,
                            {rng(pixel_index, sample_index, DIM_FILM_X, seed),
                             rng(pixel_index, sample_index, DIM_FILM_Y, seed)});
    }
    float radius = g.filter_radius;
    uint32_t filter_type = g.pixel_filter;
    if (filter_type == PIXEL_FILTER_TENT) offset = sample_tent_filter(u, radius);
    else if (filter_type == PIXEL_FILTER_GAUSSIAN)
      offset = sample_gaussian_filter(u, g.filter_sigma, radius);
    else offset = sample_box_filter(u, radius);
  }
  return (glm::vec2(pixel) + 0.5f + offset) / glm::vec2(g.width, g.height);
}

float time_sample(const SceneBuffers& scene, uint32_t pixel_index, uint32_t sample_index) {
  float t_open = scene.globals.shutter_open, t_close = scene.globals.shutter_close;
  if (!(t_close > t_open)) return t_open;
  float u = rng(pixel_index, sample_index, DIM_TIME, scene.globals.seed);
  return std::min(glm::mix(t_open, t_close, u), t_close);
}

glm::vec4 sample_pixel(const Kernel& kernel, IntegrateFn integrate, glm::uvec2 pixel,
                       uint32_t first, uint32_t count, const glm::vec4& film_sum,
                       glm::vec4* aov_sums) {
  const SceneBuffers& scene = kernel.scene;
  const CameraData& camera = scene.globals.camera;
  uint32_t pixel_index = pixel.y * scene.globals.width + pixel.x;
  float focus = camera.focus_distance; // autofocus was resolved on the host (resolve_autofocus)
  glm::vec3 sum(film_sum);
  bool aovs = kernel.options.aovs && aov_sums;
  glm::vec4 albedo_depth_sum(0), normal_sum(0);
  if (aovs) {
    albedo_depth_sum = aov_sums[AOV_FILM_ALBEDO_DEPTH];
    normal_sum = aov_sums[AOV_FILM_NORMAL];
  }
  for (uint32_t k = 0; k < count; ++k) {
    uint32_t sample_index = first + k;
    glm::vec2 film_point = film_sample(scene, pixel, pixel_index, sample_index);
    glm::vec2 lens(0);
    if (camera.aperture_radius > 0) {
      uint32_t seed = scene.globals.seed;
      glm::vec2 u(rng(pixel_index, sample_index, DIM_LENS_U, seed),
                  rng(pixel_index, sample_index, DIM_LENS_V, seed));
      lens = sample_thin_lens(u, camera.aperture_radius);
    }
    Ray ray = camera_ray(camera, film_point, lens, focus,
                         time_sample(scene, pixel_index, sample_index));
    AovSample aov = aov_miss();
    sum += integrate(kernel, ray, film_point, pixel_index, sample_index, aov);
    if (aovs) {
      albedo_depth_sum += glm::vec4(glm::clamp(aov.albedo, glm::vec3(0.0f), glm::vec3(1.0f)), aov.depth);
      normal_sum += glm::vec4(aov.normal, 0.0f);
    }
  }
  if (aovs) {
    aov_sums[AOV_FILM_ALBEDO_DEPTH] = albedo_depth_sum;
    aov_sums[AOV_FILM_NORMAL] = normal_sum;
  }
  return glm::vec4(sum, film_sum.w + float(count));
}

} // namespace vkray::cpu
