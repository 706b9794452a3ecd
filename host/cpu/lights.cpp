// lights.cpp — see lights.h.
#include "cpu/lights.h"

#include <cmath>

#include "cpu/scene_intersect.h"

namespace vkray::cpu {

float light_attenuation(const LightData& light, float distance) {
  glm::vec3 c = light.attenuation;
  return 1.0f / (c.x + c.y * distance + c.z * distance * distance);
}

glm::vec3 blinn_phong(const MaterialData& m, glm::vec3 n, glm::vec3 l, glm::vec3 v) {
  glm::vec3 h = glm::normalize(l + v);
  float n_dot_h = std::fmax(glm::dot(n, h), 0.0f);
  float specular = n_dot_h > 0 ? std::pow(n_dot_h, m.specular.w) : 0.0f;
  return glm::vec3(m.diffuse) * glm::dot(n, l) + glm::vec3(m.specular) * specular;
}

bool light_occluded(const SceneBuffers& scene, const TraversalOptions& traversal, glm::vec3 p,
                    glm::vec3 n, glm::vec3 light_position) {
  Ray shadow;
  shadow.origin = p + scene.globals.params.x * n;
  glm::vec3 to_light = light_position - shadow.origin;
  float distance = glm::length(to_light);
  shadow.direction = to_light / distance;
  return occluded(scene, traversal, shadow, 0.0f, distance);
}

} // namespace vkray::cpu
