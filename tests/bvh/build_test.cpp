// build_test.cpp — the binned SAH builder and the GPU node layout: every
// primitive in exactly one leaf, children inside their parents, leaf sizes
// bounded, SAH better than a median split's on clustered input.
#include <algorithm>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "bvh/build.h"
#include "bvh/gpu_layout.h"
#include "bvh/random_boxes.h"

using namespace vkray::bvh;

namespace {

bool contains(const Bounds3& outer, const Bounds3& inner) {
  return glm::all(glm::lessThanEqual(outer.min, inner.min)) &&
         glm::all(glm::greaterThanEqual(outer.max, inner.max));
}

void check_tree(const Bvh& bvh, const std::vector<Bounds3>& boxes, uint32_t max_leaf) {
  ASSERT_FALSE(bvh.nodes.empty());
  std::vector<uint32_t> seen(boxes.size(), 0);
  for (const BuildNode& n : bvh.nodes) {
    if (n.leaf()) {
      EXPECT_LE(n.count, max_leaf);
      for (uint32_t i = n.first; i < n.first + n.count; ++i) {
        ++seen[bvh.order[i]];
        EXPECT_TRUE(contains(n.bounds, boxes[bvh.order[i]]));
      }
    } else {
      EXPECT_TRUE(contains(n.bounds, bvh.nodes[n.first].bounds));
      EXPECT_TRUE(contains(n.bounds, bvh.nodes[n.first + 1].bounds));
    }
  }
  for (uint32_t s : seen) EXPECT_EQ(s, 1u);
}

} // namespace

TEST(BvhBuild, EveryPrimitiveInOneLeafAndBoundsNest) {
  for (uint32_t n : {1u, 2u, 3u, 17u, 1000u, 50000u}) {
    auto boxes = random_boxes(n, n, false);
    Bvh bvh = build_bvh(boxes, {.max_leaf_size = 4});
    check_tree(bvh, boxes, 4);
    EXPECT_GE(bvh.depth, 1u);
  }
}

TEST(BvhBuild, IdenticalCentroidsStillSplitToLeafSize) {
  std::vector<Bounds3> boxes(100);
  for (auto& b : boxes) {
    b.grow(glm::vec3(-1));
    b.grow(glm::vec3(1));
  }
  Bvh bvh = build_bvh(boxes, {.max_leaf_size = 2});
  check_tree(bvh, boxes, 2);
}

TEST(BvhBuild, EmptyInputGivesEmptyTree) {
  Bvh bvh = build_bvh({});
  EXPECT_TRUE(bvh.nodes.empty());
  EXPECT_TRUE(to_gpu_layout(bvh).empty());
}

TEST(BvhBuild, SahBeatsSpatialMedianOnClusteredInput) {
  auto boxes = random_boxes(20000, 7, true);
  Bvh sah = build_bvh(boxes, {.max_leaf_size = 4});
  // a one-bin "SAH" degenerates to index splits: the median baseline
  Bvh median = build_bvh(boxes, {.max_leaf_size = 4, .bins = 2, .traversal_cost = 1e9f});
  check_tree(median, boxes, 4);
  EXPECT_LT(sah_cost(sah), sah_cost(median));
}

TEST(BvhBuild, ThreadCountDoesNotChangeTheTree) {
  auto boxes = random_boxes(100000, 3, false);
  Bvh one = build_bvh(boxes, {.threads = 1});
  Bvh many = build_bvh(boxes, {.threads = 4});
  EXPECT_EQ(one.order, many.order);
  EXPECT_EQ(one.depth, many.depth);
  EXPECT_DOUBLE_EQ(sah_cost(one), sah_cost(many));
}

TEST(BvhBuild, LeafHistogramCountsEveryPrimitive) {
  auto boxes = random_boxes(999, 11, false);
  Bvh bvh = build_bvh(boxes, {.max_leaf_size = 8});
  std::vector<uint32_t> h = leaf_size_histogram(bvh);
  uint64_t total = 0;
  for (size_t i = 0; i < h.size(); ++i) total += i * h[i];
  EXPECT_EQ(total, 999u);
}

TEST(BvhGpuLayout, ChildSlotsMatchTheBuiltTree) {
  auto boxes = random_boxes(500, 5, false);
  Bvh bvh = build_bvh(boxes);
  std::vector<vkray::BvhNode> gpu = to_gpu_layout(bvh);
  uint32_t inner = 0;
  for (const BuildNode& n : bvh.nodes) inner += n.leaf() ? 0 : 1;
  ASSERT_EQ(gpu.size(), inner);
  // walk the GPU tree and collect primitives: each once
  std::vector<uint32_t> seen(boxes.size(), 0), stack{0};
  while (!stack.empty()) {
    uint32_t i = stack.back();
    stack.pop_back();
    for (BvhChild c : {left_child(gpu[i]), right_child(gpu[i])}) {
      if (c.count == 0) {
        stack.push_back(c.index);
        continue;
      }
      for (uint32_t k = c.index; k < c.index + c.count; ++k) {
        ++seen[bvh.order[k]];
        EXPECT_TRUE(glm::all(glm::lessThanEqual(c.min, boxes[bvh.order[k]].min)));
      }
    }
  }
  for (uint32_t s : seen) EXPECT_EQ(s, 1u);
}

TEST(BvhGpuLayout, LoneLeafRootBecomesOneNode) {
  // three boxes with one centroid: no split helps, so the root is a leaf
  std::vector<Bounds3> boxes(3);
  for (auto& b : boxes) {
    b.grow(glm::vec3(0));
    b.grow(glm::vec3(1));
  }
  Bvh bvh = build_bvh(boxes, {.max_leaf_size = 4});
  ASSERT_EQ(bvh.nodes.size(), 1u);
  std::vector<vkray::BvhNode> gpu = to_gpu_layout(bvh);
  ASSERT_EQ(gpu.size(), 1u);
  EXPECT_EQ(left_child(gpu[0]).count, 3u);
  // the right child is a placeholder no ray with t_max <= 1e30 reaches
  BvhChild right = right_child(gpu[0]);
  EXPECT_EQ(right.count, 1u);
  EXPECT_EQ(right.min, right.max);
  EXPECT_GT(right.min.x, 1e38f);
}

// GpuLayoutWriter (compile_scene's BLAS): blocks written in any order give
// to_gpu_layout's nodes byte for byte, offset as asked, and its numbering
// pass's statistics are sah_cost's and leaf_size_histogram's to the bit
TEST(BvhGpuLayout, WriterInBlocksIsToGpuLayoutOffset) {
  auto offset = [](std::vector<vkray::BvhNode> nodes, uint32_t node_offset, uint32_t leaf_offset) {
    for (vkray::BvhNode& g : nodes) {
      g.left_index += g.left_count > 0 ? leaf_offset : node_offset;
      g.right_index += g.right_count > 0 ? leaf_offset : node_offset;
    }
    return nodes;
  };
  std::vector<Bounds3> lone(3);
  for (auto& b : lone) {
    b.grow(glm::vec3(0));
    b.grow(glm::vec3(1));
  }
  std::vector<Bounds3> flat(40); // zero area everywhere: sah_cost's other branch
  for (size_t i = 0; i < flat.size(); ++i) flat[i].grow(glm::vec3(float(i), 0, 0));
  for (const auto& boxes : {random_boxes(3000, 7, false), random_boxes(2000, 8, true), lone, flat}) {
    Bvh bvh = build_bvh(boxes, {.max_leaf_size = 4});
    for (uint32_t shift : {2u, 5u, 15u}) {
      GpuLayoutWriter writer(bvh, 1.0f, shift);
      writer.number();
      std::vector<vkray::BvhNode> out(writer.size());
      for (uint32_t b = writer.blocks(); b-- > 0;) writer.write(b, out.data(), 100, 7);
      std::vector<vkray::BvhNode> expected = offset(to_gpu_layout(bvh), 100, 7);
      ASSERT_EQ(out.size(), expected.size());
      EXPECT_EQ(std::memcmp(out.data(), expected.data(), out.size() * sizeof(vkray::BvhNode)), 0)
          << boxes.size() << " boxes, blocks of 2^" << shift;
      const double sah = sah_cost(bvh), got = writer.sah_cost();
      EXPECT_EQ(std::memcmp(&sah, &got, sizeof sah), 0) << sah << " " << got;
      EXPECT_EQ(writer.leaf_sizes(), leaf_size_histogram(bvh));
    }
  }
}
