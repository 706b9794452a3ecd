// debug.cpp — C++ twin of shaders/debug.comp.
#include "cpu/integrators.h"
#include "cpu/scene_intersect.h"

namespace vkray::cpu {

glm::vec3 debug(const SceneBuffers& scene, const KernelOptions& /*options*/, const Ray& ray,
                uint32_t /*pixel_index*/, uint32_t /*sample_index*/) {
  Hit hit;
  if (!intersect_scene(scene, ray, 0.0f, 1e30f, hit)) return glm::vec3(0);
  glm::vec3 n = shape_normal(scene, hit.shape, ray_at(ray, hit.t));
  if (glm::dot(n, ray.direction) > 0) n = -n;
  return 0.5f * n + 0.5f;
}

} // namespace vkray::cpu
