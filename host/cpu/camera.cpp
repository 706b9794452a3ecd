// camera.cpp — see camera.h.
#include "cpu/camera.h"

namespace vkray::cpu {

glm::vec3 camera_direction(const CameraData& camera, glm::vec2 film) {
  float sx = 2.0f * film.x - 1.0f + camera.right.w; // window shift (asymmetric frustum)
  float sy = 1.0f - 2.0f * film.y + camera.up.w;
  return glm::normalize(glm::vec3(camera.forward) + sx * glm::vec3(camera.right) +
                        sy * glm::vec3(camera.up));
}

Ray camera_ray(const CameraData& camera, glm::vec2 film, glm::vec2 lens_point,
               float focus_distance, float time) {
  Ray ray;
  ray.origin = camera.origin;
  ray.direction = camera_direction(camera, film);
  ray.time = time;
  if (camera.lens.x > 0) {
    glm::vec3 focus =
        ray.origin + (focus_distance / glm::dot(ray.direction, glm::vec3(camera.forward))) *
                         ray.direction;
    ray.origin += lens_point.x * glm::normalize(glm::vec3(camera.right)) +
                  lens_point.y * glm::normalize(glm::vec3(camera.up));
    ray.direction = glm::normalize(focus - ray.origin);
  }
  return ray;
}

} // namespace vkray::cpu
