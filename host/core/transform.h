// transform.h — C++ twin of shaders/lib/transform.glsl: 3x4 affine
// transforms stored as rows (InstanceData).
// It lives in core/ rather than cpu/ because the host build (render/'s
// compile_scene and environment tables) needs it as well as the CPU
// reference, and imports run only downward (scripts/check_includes.py);
// it keeps the cpu:: namespace of the twins.
#pragma once

#include <glm/glm.hpp>

#include "core/ray.h"
#include "shared/scene_layout.h"

namespace vkray::cpu {

inline glm::vec3 transform_point(const vec4 rows[3], glm::vec3 p) {
  glm::vec4 h(p, 1.0f);
  return {glm::dot(rows[0], h), glm::dot(rows[1], h), glm::dot(rows[2], h)};
}

inline glm::vec3 transform_vector(const vec4 rows[3], glm::vec3 v) {
  return {glm::dot(glm::vec3(rows[0]), v), glm::dot(glm::vec3(rows[1]), v),
          glm::dot(glm::vec3(rows[2]), v)};
}

/// n_world = transpose(inverse) * n_object, given the rows of the inverse.
inline glm::vec3 transform_normal(const vec4 inverse_rows[3], glm::vec3 n) {
  return n.x * glm::vec3(inverse_rows[0]) + n.y * glm::vec3(inverse_rows[1]) +
         n.z * glm::vec3(inverse_rows[2]);
}

/// The ray in object space, direction renormalised; t_object = t_world * scale.
inline Ray transform_ray(const vec4 rows[3], const Ray& ray, float& scale) {
  Ray local;
  local.origin = transform_point(rows, ray.origin);
  glm::vec3 d = transform_vector(rows, ray.direction);
  scale = glm::length(d);
  local.direction = d / scale;
  local.time = ray.time;
  return local;
}

} // namespace vkray::cpu
