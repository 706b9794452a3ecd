// camera.cpp — see camera.h.
#include "cpu/camera.h"

namespace vkray::cpu {

bool camera_orthographic(const CameraData& camera) {
  return camera.projection == CAMERA_ORTHOGRAPHIC;
}

glm::vec2 camera_film_offset(const CameraData& camera, glm::vec2 film) {
  return {2.0f * film.x - 1.0f + camera.shift_right, 1.0f - 2.0f * film.y + camera.shift_up};
}

glm::vec3 camera_origin(const CameraData& camera, glm::vec2 film) {
  if (!camera_orthographic(camera)) return glm::vec3(camera.origin);
  glm::vec2 s = camera_film_offset(camera, film);
  return glm::vec3(camera.origin) + s.x * glm::vec3(camera.right) + s.y * glm::vec3(camera.up);
}

glm::vec3 camera_direction(const CameraData& camera, glm::vec2 film) {
  if (camera_orthographic(camera)) return glm::vec3(camera.forward);
  glm::vec2 s = camera_film_offset(camera, film);
  return glm::normalize(glm::vec3(camera.forward) + s.x * glm::vec3(camera.right) +
                        s.y * glm::vec3(camera.up));
}

Ray camera_ray(const CameraData& camera, glm::vec2 film, glm::vec2 lens_point,
               float focus_distance, float time) {
  Ray ray;
  ray.origin = camera_origin(camera, film);
  ray.direction = camera_direction(camera, film);
  ray.time = time;
  if (camera.aperture_radius > 0) {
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
