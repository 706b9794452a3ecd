// whitted.cpp — C++ twin of shaders/whitted.comp (Whitted 1980, Blinn 1977):
// direct lighting for now.
#include "cpu/background.h"
#include "cpu/integrators.h"
#include "cpu/lights.h"
#include "cpu/scene_intersect.h"

namespace vkray::cpu {

glm::vec3 whitted(const SceneBuffers& scene, const KernelOptions& options, const Ray& ray,
                  uint32_t /*pixel_index*/, uint32_t /*sample_index*/) {
  // intersect next point
  Hit hit;
  if (!intersect_scene(scene, ray, 0.0f, 1e30f, hit)) return background(scene, ray.direction);

  // shading frame: the geometric normal, turned to face the viewer
  glm::vec3 p = ray_at(ray, hit.t);
  glm::vec3 n = shape_normal(scene, hit.shape, p);
  if (glm::dot(n, ray.direction) > 0) n = -n;
  const MaterialData& m = scene.materials[scene.shapes[hit.shape].info.y];

  // ambient, then each visible light
  glm::vec3 radiance = glm::vec3(m.ambient) * glm::vec3(scene.globals.ambient_light);
  uint32_t light_count = scene.globals.counts.y;
  for (uint32_t i = 0; i < light_count; ++i) {
    const LightData& light = scene.lights[i];
    glm::vec3 to_light = glm::vec3(light.position) - p;
    float distance = glm::length(to_light);
    glm::vec3 l = to_light / distance;
    float n_dot_l = glm::dot(n, l);
    if (n_dot_l <= 0) continue;
    if (options.shadows && light_occluded(scene, p, n, light.position)) continue;
    radiance += glm::vec3(light.intensity) * light_attenuation(light, distance) *
                blinn_phong(m, n, l, -ray.direction);
  }
  return radiance;
}

} // namespace vkray::cpu
