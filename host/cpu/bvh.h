// bvh.h — C++ twin of shaders/lib/bvh.glsl.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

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

/// slab_test4's distance of a child missed: +inf.
inline constexpr float SLAB_MISS = std::numeric_limits<float>::infinity();

/// Four slab tests at once, lane by child of a Bvh4Node (slab_test's
/// arithmetic, in the same order): the entry distances, +inf where the child
/// is missed.
inline glm::vec4 slab_test4(glm::vec4 lo_x, glm::vec4 hi_x, glm::vec4 lo_y, glm::vec4 hi_y,
                            glm::vec4 lo_z, glm::vec4 hi_z, glm::vec3 origin,
                            glm::vec3 inv_direction, float t_min, float t_max) {
  glm::vec4 d(0.0f);
  for (glm::length_t i = 0; i < 4; ++i) {
    float t_entry;
    bool hit = slab_test(glm::vec3(lo_x[i], lo_y[i], lo_z[i]), glm::vec3(hi_x[i], hi_y[i], hi_z[i]),
                         origin, inv_direction, t_min, t_max, t_entry);
    d[i] = hit ? t_entry : SLAB_MISS;
  }
  return d;
}

/// One compare-swap of the four-child sorting network: (da, ra) before
/// (db, rb) unless db is strictly nearer, so that equal distances keep the
/// children's order (both twins must sort alike: the order decides which of
/// two triangles at one t wins).
inline void sort_pair(float& da, uint32_t& ra, float& db, uint32_t& rb) {
  if (db < da) {
    std::swap(da, db);
    std::swap(ra, rb);
  }
}

} // namespace vkray::cpu
