// whitted.cpp — C++ twin of shaders/whitted.comp (Whitted 1980, Blinn 1977):
// local shading plus reflected and refracted rays, walked with an explicit
// stack in the same order as the kernel.
#include <cmath>

#include "cpu/background.h"
#include "cpu/fresnel.h"
#include "cpu/integrators.h"
#include "cpu/lights.h"
#include "cpu/surface.h"

namespace vkray::cpu {

namespace {

/// One ray of the tree still to trace.
struct RayTask {
  Ray ray;
  glm::vec3 start{0};      ///< the surface point it leaves (its origin before the epsilon offset)
  glm::vec3 throughput{1};
  uint32_t depth = 1;
  uint32_t heap = 1;
};

glm::vec3 local_shading(const Kernel& kernel, const TraversalOptions& traversal,
                        const SurfaceHit& surface, const MaterialData& m, glm::vec3 view) {
  const SceneBuffers& scene = kernel.scene;
  glm::vec3 p = surface.position;
  glm::vec3 n = surface.shading_normal;
  glm::vec3 radiance = glm::vec3(m.ambient) * glm::vec3(scene.globals.ambient_light);
  uint32_t light_count = scene.globals.counts.y;
  for (uint32_t i = 0; i < light_count; ++i) {
    const LightData& light = scene.lights[i];
    glm::vec3 to_light = glm::vec3(light.position) - p;
    float distance = glm::length(to_light);
    glm::vec3 l = to_light / distance;
    if (glm::dot(n, l) <= 0) continue;
    if (kernel.options.shadows &&
        light_occluded(scene, traversal, p, surface.normal, light.position))
      continue;
    radiance += glm::vec3(light.intensity) * light_attenuation(light, distance) *
                blinn_phong(m, n, l, view);
  }
  return radiance;
}

bool positive(glm::vec3 c) { return c.x > 0 || c.y > 0 || c.z > 0; }

} // namespace

glm::vec3 whitted(const Kernel& kernel, const Ray& camera_ray, glm::vec2 film_point, uint32_t /*pixel_index*/,
                  uint32_t /*sample_index*/) {
  const SceneBuffers& scene = kernel.scene;
  TraversalOptions traversal = kernel.traversal();
  RayTask stack[MAX_RAY_DEPTH + 1];
  uint32_t sp = 0;
  stack[sp++] = RayTask{camera_ray, camera_ray.origin, glm::vec3(1), 1, 1};
  glm::vec3 radiance(0);
  uint32_t max_depth = scene.globals.settings.y;
  float epsilon = scene.globals.params.x;
  while (sp > 0) {
    RayTask task = stack[--sp];
    glm::vec3 d = task.ray.direction;

    // intersect next point
    Hit hit;
    if (!intersect_scene(scene, traversal, task.ray, 0.0f, 1e30f, hit)) {
      radiance += task.throughput * background(scene, d, film_point);
      continue;
    }
    SurfaceHit surface = surface_at(scene, traversal.mesh_bounds, task.ray, hit);
    bool entering = glm::dot(surface.normal, d) < 0;
    face_forward(surface, d);
    const MaterialData& m = scene.materials[surface.material];
    auto type = uint32_t(m.reflectivity.w);
    bool transmissive = type == MATERIAL_DIELECTRIC || positive(m.transparency);

    // Beer's law over the segment just travelled inside this material
    glm::vec3 throughput = task.throughput;
    if (!entering)
      throughput *= glm::exp(-glm::vec3(m.absorption) * glm::distance(surface.position, task.start));
    if (entering || !transmissive)
      radiance += throughput * local_shading(kernel, traversal, surface, m, -d);
    if (task.depth >= max_depth) continue;

    // how much goes to the reflected and the refracted ray
    float cos_i = glm::dot(surface.normal, -d);
    float eta = entering ? m.transparency.w : 1.0f / m.transparency.w; // n_t / n_i
    glm::vec3 kr, kt;
    if (type == MATERIAL_DIELECTRIC) {
      float f = uint32_t(m.absorption.w) == FRESNEL_SCHLICK ? fresnel_schlick(cos_i, eta)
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
      Ray r{surface.position - epsilon * surface.normal, refracted, task.ray.time};
      stack[sp++] = RayTask{r, surface.position, throughput * kt, task.depth + 1, 2 * task.heap + 1};
    }
    if (positive(kr)) {
      Ray r{surface.position + epsilon * surface.normal, glm::reflect(d, surface.normal), task.ray.time};
      stack[sp++] = RayTask{r, surface.position, throughput * kr, task.depth + 1, 2 * task.heap};
    }
  }
  return radiance;
}

} // namespace vkray::cpu
