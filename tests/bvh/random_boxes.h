// random_boxes.h — the boxes the BVH tests build over: n small boxes (edges
// up to 0.01) in the unit cube, the same for the same seed; `clustered`
// puts nine in ten of them in one corner, 0.05 wide.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "bvh/build.h"

namespace vkray::bvh {

inline std::vector<Bounds3> random_boxes(uint32_t n, uint32_t seed, bool clustered) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<Bounds3> boxes(n);
  for (auto& b : boxes) {
    glm::vec3 c(u(rng), u(rng), u(rng));
    if (clustered && u(rng) < 0.9f) c *= 0.05f; // most in one corner
    glm::vec3 e = glm::vec3(u(rng), u(rng), u(rng)) * 0.01f;
    b.grow(c - e);
    b.grow(c + e);
  }
  return boxes;
}

} // namespace vkray::bvh
