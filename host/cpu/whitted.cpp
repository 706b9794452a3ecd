// whitted.cpp — C++ twin of shaders/whitted.comp (Whitted 1980, Blinn 1977,
// Cook, Porter and Carpenter 1984): local shading with soft shadows plus
// reflected (glossy) and refracted rays, walked with an explicit stack in
// the same order as the kernel; emissive surfaces sampled as area lights
// (cpu/whitted_emitters.h).
#include <algorithm>
#include <cmath>

#include "cpu/aov_albedo.h"
#include "cpu/background.h"
#include "cpu/fresnel.h"
#include "cpu/integrators.h"
#include "cpu/lights.h"
#include "cpu/material_textures.h"
#include "cpu/rng.h"
#include "cpu/sampling.h"
#include "cpu/surface.h"
#include "cpu/whitted_emitters.h"

namespace vkray::cpu {

namespace {

/// One ray of the tree still to trace.
struct RayTask {
  Ray ray;
  glm::vec3 start{0};      ///< the surface point it leaves (its origin before the epsilon offset)
  glm::vec3 throughput{1};
  uint32_t depth = 1;
  uint32_t heap = 1;
  uint32_t branch = 0;     ///< which glossy sample of the camera hit it descends from
  bool aov = false;        ///< no glossy bounce before it: it adds to the albedo AOV
};

uint32_t ray_key(uint32_t heap, uint32_t branch) { return branch * 65536u + heap; }

glm::vec3 local_shading(const Kernel& kernel, const TraversalOptions& traversal,
                        const SurfaceHit& surface, const MaterialData& m, glm::vec3 view,
                        float time, uint32_t key, uint32_t pixel_index, uint32_t sample_index) {
  const SceneBuffers& scene = kernel.scene;
  glm::vec3 p = surface.position;
  glm::vec3 n = surface.shading_normal;
  glm::vec3 radiance = glm::vec3(m.ambient) * glm::vec3(scene.globals.ambient_light);
  uint32_t light_count = scene.globals.light_count;
  uint32_t samples = scene.globals.light_samples;
  uint32_t seed = scene.globals.seed;
  uint32_t dim_u = ray_dimension(key, DIM_LIGHT_U), dim_v = ray_dimension(key, DIM_LIGHT_V);
  for (uint32_t i = 0; i < light_count; ++i) {
    const LightData& light = scene.lights[i];
    uint32_t count = light_sample_count(light, samples);
    bool soft = samples > 0;
    glm::vec3 sum(0);
    for (uint32_t k = 0; k < count; ++k) {
      uint32_t s = sub_seed(seed, i * MAX_LIGHT_SAMPLES + k + 1);
      glm::vec2 u = stratified_sample(k, count, {rng(pixel_index, sample_index, dim_u, s),
                                                 rng(pixel_index, sample_index, dim_v, s)});
      LightSample ls = sample_light(light, p, u, soft);
      glm::vec3 to_light = ls.position - p;
      glm::vec3 l = to_light / glm::length(to_light);
      if (glm::dot(n, l) <= 0) continue;
      if (kernel.options.shadows &&
          light_occluded(scene, traversal, p, surface.normal, ls.position, time,
                         rng_bits(pixel_index, sample_index, ray_dimension(key, DIM_GLOSSY_V), s)))
        continue;
      sum += ls.radiance * blinn_phong(m, n, l, view);
    }
    radiance += sum / float(count);
  }
  radiance += emitter_shading(scene, traversal, m, p, n, surface.normal, view, time, key,
                              std::max(samples, 1u), kernel.options.shadows, pixel_index,
                              sample_index);
  return radiance;
}

bool positive(glm::vec3 c) { return c.x > 0 || c.y > 0 || c.z > 0; }

} // namespace

glm::vec3 whitted(const Kernel& kernel, const Ray& camera_ray, glm::vec2 film_point,
                  uint32_t pixel_index, uint32_t sample_index, AovSample& aov) {
  const SceneBuffers& scene = kernel.scene;
  TraversalOptions traversal = kernel.traversal();
  RayTask stack[MAX_RAY_DEPTH + MAX_GLOSSY_SAMPLES + 2];
  uint32_t sp = 0;
  const bool aovs = kernel.options.aovs;
  stack[sp++] = RayTask{camera_ray, camera_ray.origin, glm::vec3(1), 1, 1, 0, aovs};
  glm::vec3 radiance(0);
  uint32_t max_depth = scene.globals.max_depth;
  float epsilon = scene.globals.shadow_epsilon;
  uint32_t seed = scene.globals.seed;
  while (sp > 0) {
    RayTask task = stack[--sp];
    glm::vec3 d = task.ray.direction;
    float time = task.ray.time;

    // intersect next point
    Hit hit;
    // the ray's coverage key: its glossy dimension under sub-seed 1 (glossy
    // samples use sub-seed 0; its shadow rays take DIM_GLOSSY_V under theirs)
    uint32_t alpha_key = rng_bits(pixel_index, sample_index,
                                  ray_dimension(ray_key(task.heap, task.branch), DIM_GLOSSY_U),
                                  sub_seed(seed, 1));
    if (!intersect_scene(scene, traversal, task.ray, 0.0f, 1e30f, alpha_key, task.depth == 1, hit)) {
      glm::vec3 le = background(scene, d, film_point);
      radiance += task.throughput * le;
      if (aovs && task.aov) aov.albedo += task.throughput * aov_background_albedo(le);
      continue;
    }
    SurfaceHit surface = surface_at(scene, traversal.mesh_bounds, task.ray, hit);
    bool entering = glm::dot(surface.normal, d) < 0;
    face_forward(surface, d);
    MaterialData m = scene.materials[surface.material];
    apply_textures(scene, m, surface);
    apply_vertex_color(m, surface);
    auto type = m.material_type;
    bool transmissive = type == MATERIAL_DIELECTRIC || positive(m.transparency);

    // Beer's law over the segment just travelled inside this material
    glm::vec3 throughput = task.throughput;
    if (!entering)
      throughput *= glm::exp(-glm::vec3(m.absorption) * glm::distance(surface.position, task.start));

    // AOVs: normal and depth at the camera hit; the albedo of this surface,
    // and, through its mirror reflection and refraction, of what they reach
    bool glossy = m.glossy_exponent > 0 && scene.globals.glossy_samples > 0;
    bool aov_chain = false;
    if (aovs && task.aov) {
      if (task.depth == 1) {
        aov.normal = surface.shading_normal;
        aov.depth = hit.t;
      }
      aov.albedo += throughput * whitted_albedo(m, glossy);
      aov_chain = !glossy;
    }
    // points inside a medium get no direct shading, unless the scene asks
    // for it (globals.shade_exits: the CENG795 ray tracer shades every hit)
    if (entering || !transmissive || scene.globals.shade_exits != 0) {
      uint32_t key = ray_key(task.heap, task.branch);
      radiance += throughput * (glm::vec3(m.emission) +
                                local_shading(kernel, traversal, surface, m, -d, time, key,
                                              pixel_index, sample_index));
    }
    if (task.depth >= max_depth) continue;

    // how much goes to the reflected and the refracted ray
    float cos_i = glm::dot(surface.normal, -d);
    float eta = entering ? m.ior : 1.0f / m.ior; // n_t / n_i
    glm::vec3 kr, kt;
    if (type == MATERIAL_DIELECTRIC) {
      float f = m.fresnel == FRESNEL_SCHLICK ? fresnel_schlick(cos_i, eta)
                                                            : fresnel_dielectric(cos_i, eta);
      kr = glm::vec3(f);
      kt = glm::vec3(1.0f - f);
    } else if (type == MATERIAL_CONDUCTOR) {
      kr = fresnel_conductor(cos_i, m.eta, m.k);
      kt = glm::vec3(0);
    } else {
      kr = m.reflectivity;
      kt = m.transparency;
    }
    glm::vec3 refracted(0);
    bool refracts = positive(kt) && refract_direction(d, surface.normal, 1.0f / eta, refracted);
    if (positive(kt) && !refracts) {
      kr += kt; // total internal reflection: what would pass is reflected
      kt = glm::vec3(0);
    }

    // spawn: refraction below reflection, so reflection is traced first
    if (refracts) {
      Ray r{surface.position - epsilon * surface.normal, refracted, time};
      stack[sp++] = RayTask{r, surface.position, throughput * kt, task.depth + 1,
                            2 * task.heap + 1, task.branch, aov_chain};
    }
    if (!positive(kr)) continue;
    glm::vec3 mirror = glm::reflect(d, surface.normal);
    glm::vec3 origin = surface.position + epsilon * surface.normal;
    float exponent = m.glossy_exponent;
    uint32_t glossy_samples = scene.globals.glossy_samples;
    if (exponent <= 0 || glossy_samples == 0) {
      stack[sp++] = RayTask{Ray{origin, mirror, time}, surface.position, throughput * kr,
                            task.depth + 1, 2 * task.heap, task.branch, aov_chain};
      continue;
    }
    // glossy: Phong-lobe directions about the mirror one (Lafortune and
    // Willems 1994), stratified; glossy_samples at the camera hit, one deeper
    uint32_t count = task.depth == 1 ? glossy_samples : 1;
    for (uint32_t j = count; j-- > 0;) {
      uint32_t branch = task.depth == 1 ? j : task.branch;
      uint32_t key = ray_key(2 * task.heap, branch);
      glm::vec2 u = stratified_sample(
          j, count,
          {rng(pixel_index, sample_index, ray_dimension(key, DIM_GLOSSY_U), seed),
           rng(pixel_index, sample_index, ray_dimension(key, DIM_GLOSSY_V), seed)});
      glm::vec3 direction = to_world(sample_power_cosine(u, exponent), mirror);
      if (glm::dot(direction, surface.normal) <= 0) continue;
      stack[sp++] = RayTask{Ray{origin, direction, time}, surface.position,
                            throughput * kr / float(count), task.depth + 1, 2 * task.heap, branch,
                            false};
    }
  }
  return radiance;
}

} // namespace vkray::cpu
