// bounds.h — axis-aligned bounding boxes for the BVH builder.
#pragma once

#include <limits>

#include <glm/glm.hpp>

namespace vkray::bvh {

/// An axis-aligned box; default-constructed it is empty (min > max).
struct Bounds3 {
  glm::vec3 min{std::numeric_limits<float>::max()};
  glm::vec3 max{-std::numeric_limits<float>::max()};

  bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
  void grow(glm::vec3 p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  void grow(const Bounds3& b) {
    min = glm::min(min, b.min);
    max = glm::max(max, b.max);
  }
  glm::vec3 extent() const { return max - min; }
  glm::vec3 centroid() const { return 0.5f * (min + max); }
  /// Surface area; 0 for an empty box.
  float area() const {
    if (empty()) return 0;
    glm::vec3 e = extent();
    return 2 * (e.x * e.y + e.y * e.z + e.z * e.x);
  }
};

/// The bounds of box `b` under the affine transform `m` (its eight corners).
inline Bounds3 transform_bounds(const glm::mat4& m, const Bounds3& b) {
  Bounds3 out;
  for (int i = 0; i < 8; ++i) {
    glm::vec3 corner((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                     (i & 4) ? b.max.z : b.min.z);
    out.grow(glm::vec3(m * glm::vec4(corner, 1)));
  }
  return out;
}

} // namespace vkray::bvh
