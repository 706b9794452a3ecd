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

// The rows r0, r1, r2 of a 3x4 matrix, passed as the GLSL twin passes them.

inline glm::vec3 transform_point(const vec4& r0, const vec4& r1, const vec4& r2, glm::vec3 p) {
  glm::vec4 h(p, 1.0f);
  return {glm::dot(r0, h), glm::dot(r1, h), glm::dot(r2, h)};
}

inline glm::vec3 transform_vector(const vec4& r0, const vec4& r1, const vec4& r2, glm::vec3 v) {
  return {glm::dot(glm::vec3(r0), v), glm::dot(glm::vec3(r1), v), glm::dot(glm::vec3(r2), v)};
}

/// n_world = transpose(inverse) * n_object, given the rows of the inverse.
inline glm::vec3 transform_normal(const vec4& inv_r0, const vec4& inv_r1, const vec4& inv_r2,
                                  glm::vec3 n) {
  return n.x * glm::vec3(inv_r0) + n.y * glm::vec3(inv_r1) + n.z * glm::vec3(inv_r2);
}

/// The ray in object space, direction renormalised; t_object = t_world * scale.
inline Ray transform_ray(const vec4& r0, const vec4& r1, const vec4& r2, const Ray& ray,
                         float& scale) {
  Ray local;
  local.origin = transform_point(r0, r1, r2, ray.origin);
  glm::vec3 d = transform_vector(r0, r1, r2, ray.direction);
  scale = glm::length(d);
  local.direction = d / scale;
  local.time = ray.time;
  return local;
}

} // namespace vkray::cpu
