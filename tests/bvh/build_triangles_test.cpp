// build_triangles_test.cpp — build_triangle_bvh builds, bit for bit, the tree
// that build_bvh builds over the triangles' boxes, and neither the thread
// count nor the way a node's binning is cut into runs (two halves side by
// side, chunks on threads) changes a bit: boxes merge in order, so that the
// sign a zero keeps (-0 and +0 compare equal) is the one of a single pass.
#include <cmath>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "bvh/build.h"

using namespace vkray::bvh;

namespace {

/// A height field of n x n vertices over [-1, 1]^2, with x = 0 and z = 0 on
/// grid lines and heights that are -0 or +0 along them (a sine times a
/// cosine of either sign), so that boxes tie between -0 and +0.
struct Grid {
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;
};
Grid height_field(uint32_t n) {
  Grid g;
  for (uint32_t j = 0; j < n; ++j) {
    for (uint32_t i = 0; i < n; ++i) {
      float x = -1 + 2.0f * float(i) / float(n - 1), z = -1 + 2.0f * float(j) / float(n - 1);
      g.positions.emplace_back(x, 0.2f * std::sin(3 * x) * std::cos(7 * z), z);
    }
  }
  for (uint32_t j = 0; j + 1 < n; ++j) {
    for (uint32_t i = 0; i + 1 < n; ++i) {
      uint32_t a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      g.triangles.emplace_back(a, c, b);
      g.triangles.emplace_back(b, c, d);
    }
  }
  return g;
}

std::vector<Bounds3> triangle_boxes(const Grid& g) {
  std::vector<Bounds3> out(g.triangles.size());
  for (size_t i = 0; i < g.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) out[i].grow(g.positions[g.triangles[i][k]]);
  return out;
}

/// Node for node, bit for bit (memcmp: -0 is not +0 here), and the same order.
void expect_same_bits(const Bvh& got, const Bvh& want) {
  ASSERT_EQ(got.nodes.size(), want.nodes.size());
  EXPECT_EQ(got.depth, want.depth);
  EXPECT_EQ(got.order, want.order);
  for (size_t i = 0; i < got.nodes.size(); ++i) {
    const BuildNode& g = got.nodes[i];
    const BuildNode& w = want.nodes[i];
    ASSERT_EQ(g.first, w.first) << "node " << i;
    ASSERT_EQ(g.count, w.count) << "node " << i;
    ASSERT_EQ(std::memcmp(&g.bounds, &w.bounds, sizeof(Bounds3)), 0) << "node " << i;
  }
}

size_t signed_zero_bounds(const Bvh& bvh) {
  size_t count = 0;
  for (const BuildNode& n : bvh.nodes)
    for (int a = 0; a < 3; ++a)
      count += (n.bounds.min[a] == 0 && std::signbit(n.bounds.min[a])) +
               (n.bounds.max[a] == 0 && std::signbit(n.bounds.max[a]));
  return count;
}

} // namespace

TEST(BvhBuildTriangles, SameBitsAsTheTreeOverTheirBoxes) {
  for (uint32_t n : {2u, 3u, 40u, 201u}) { // 2 .. 80,000 triangles (past 2^16: parallel)
    Grid g = height_field(n);
    std::vector<Bounds3> boxes = triangle_boxes(g);
    for (uint32_t threads : {1u, 2u, 3u}) {
      SCOPED_TRACE(testing::Message() << g.triangles.size() << " triangles, " << threads
                                      << " threads");
      BuildOptions o{.max_leaf_size = 4, .threads = threads};
      expect_same_bits(build_triangle_bvh(g.positions, g.triangles, o), build_bvh(boxes, o));
    }
  }
  EXPECT_TRUE(build_triangle_bvh({}, {}).nodes.empty());
}

TEST(BvhBuildTriangles, ThreadsAndBinningRunsKeepEveryBit) {
  // 150,000 boxes in [0, 1]^3, a third of them touching x = 0 at -0 or +0
  // at random: nearly every bin and node box has min.x 0, whose sign is the
  // one of the last such box that grew it. The root and its children bin in
  // parallel chunks with 2 to 4 threads, and each run in two halves side by side.
  std::mt19937 rng(13);
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<Bounds3> boxes(150000);
  for (Bounds3& b : boxes) {
    glm::vec3 lo(u(rng), u(rng), u(rng));
    b.grow(lo);
    b.grow(lo + 0.01f * glm::vec3(u(rng), u(rng), u(rng)));
    if (u(rng) < 0.33f) b.min.x = u(rng) < 0.5f ? -0.0f : 0.0f;
  }
  Bvh one = build_bvh(boxes, {.threads = 1});
  EXPECT_GT(signed_zero_bounds(one), 100u) << "the test needs boxes bounded by -0";
  for (uint32_t threads : {2u, 3u, 4u}) {
    SCOPED_TRACE(testing::Message() << threads << " threads");
    expect_same_bits(build_bvh(boxes, {.threads = threads}), one);
  }
  // more bins than the occupancy mask holds, larger leaves: the same rule
  Bvh wide = build_bvh(boxes, {.max_leaf_size = 8, .bins = 80, .threads = 1});
  expect_same_bits(build_bvh(boxes, {.max_leaf_size = 8, .bins = 80, .threads = 2}), wide);
}
