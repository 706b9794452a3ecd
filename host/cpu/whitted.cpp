// whitted.cpp — C++ twin of shaders/whitted.comp (Whitted 1980, Blinn 1977):
// direct lighting for now.
#include "cpu/background.h"
#include "cpu/integrators.h"
#include "cpu/lights.h"
#include "cpu/surface.h"

namespace vkray::cpu {

glm::vec3 whitted(const Kernel& kernel, const Ray& ray, uint32_t /*pixel_index*/,
                  uint32_t /*sample_index*/) {
  const SceneBuffers& scene = kernel.scene;
  TraversalOptions traversal = kernel.traversal();
  // intersect next point
  Hit hit;
  if (!intersect_scene(scene, traversal, ray, 0.0f, 1e30f, hit))
    return background(scene, ray.direction);

  // shading frame, turned to face the viewer
  SurfaceHit surface = surface_at(scene, traversal.mesh_bounds, ray, hit);
  face_forward(surface, ray.direction);
  glm::vec3 p = surface.position;
  glm::vec3 n = surface.shading_normal;
  const MaterialData& m = scene.materials[surface.material];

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
    if (kernel.options.shadows &&
        light_occluded(scene, traversal, p, surface.normal, light.position))
      continue;
    radiance += glm::vec3(light.intensity) * light_attenuation(light, distance) *
                blinn_phong(m, n, l, -ray.direction);
  }
  return radiance;
}

} // namespace vkray::cpu
