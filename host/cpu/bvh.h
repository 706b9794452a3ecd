// bvh.h — C++ twin of shaders/lib/bvh.glsl.
#pragma once

#include <glm/glm.hpp>

namespace vkray::cpu {

/// Slab test (Kay and Kajiya 1986; Williams et al. 2005): does the ray pass
/// the box within [t_min, t_max]? t_entry is where it enters (>= t_min). The
/// exit is widened by 1 + 2 gamma(3) (Ize, "Robust BVH Ray Traversal", 2013).
inline bool slab_test(glm::vec3 box_min, glm::vec3 box_max, glm::vec3 origin,
                      glm::vec3 inv_direction, float t_min, float t_max, float& t_entry) {
  glm::vec3 t0 = (box_min - origin) * inv_direction;
  glm::vec3 t1 = (box_max - origin) * inv_direction;
  glm::vec3 t_near = glm::min(t0, t1);
  glm::vec3 t_far = glm::max(t0, t1);
  t_entry = std::fmax(std::fmax(t_near.x, t_near.y), std::fmax(t_near.z, t_min));
  float t_exit = std::fmin(std::fmin(t_far.x, t_far.y), t_far.z) * 1.0000004f;
  t_exit = std::fmin(t_exit, t_max);
  return t_entry <= t_exit;
}

} // namespace vkray::cpu
