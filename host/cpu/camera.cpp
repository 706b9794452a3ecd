// camera.cpp — see camera.h.
#include "cpu/camera.h"

namespace vkray::cpu {

Ray camera_ray(const CameraData& camera, glm::vec2 film) {
  float sx = 2.0f * film.x - 1.0f;
  float sy = 1.0f - 2.0f * film.y;
  Ray ray;
  ray.origin = camera.origin;
  ray.direction = glm::normalize(glm::vec3(camera.forward) + sx * glm::vec3(camera.right) +
                                 sy * glm::vec3(camera.up));
  return ray;
}

} // namespace vkray::cpu
