// bvh4_layout_test.cpp — the renderer's 4-wide BLAS layout (host/bvh/
// bvh4_layout.cpp): Bvh4LayoutWriter's blocks, written in any order, are
// to_bvh4_layout's nodes byte for byte, offset as asked; and the tree keeps
// the invariants the benchmark's prototype was checked by (bench/wide_bvh.cpp,
// WideBvh.*): every primitive in exactly one leaf, every child box holding
// the boxes of the primitives below it, empty slots only where no inner
// child is left to open, fewer nodes and levels than the binary tree.
#include <algorithm>
#include <cfloat>
#include <cstring>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "bvh/build.h"
#include "bvh/bvh4_layout.h"
#include "bvh/random_boxes.h"
#include "core/error.h"

using namespace vkray::bvh;
using vkray::Bvh4Node;

namespace {

std::vector<Bvh4Node> offset(std::vector<Bvh4Node> nodes, uint32_t node_offset, uint32_t leaf_offset) {
  for (Bvh4Node& n : nodes)
    for (glm::length_t k = 0; k < 4; ++k) {
      if (n.child[k] == vkray::BVH4_EMPTY) continue;
      n.child[k] += (n.child[k] & vkray::BVH4_LEAF_BIT) ? leaf_offset : node_offset;
    }
  return nodes;
}

/// Walks the subtree of `ref` inside box [lo, hi] (the intersection of the
/// boxes above it): its primitives into `seen`; false where a box misses one.
bool walk(const std::vector<Bvh4Node>& nodes, const Bvh& bvh, const std::vector<Bounds3>& boxes,
          uint32_t ref, glm::vec3 lo, glm::vec3 hi, std::vector<uint32_t>& seen) {
  if (ref & vkray::BVH4_LEAF_BIT) {
    uint32_t count = (ref >> vkray::BVH4_COUNT_SHIFT) & vkray::BVH4_COUNT_MASK;
    uint32_t first = ref & vkray::BVH4_FIRST_MASK;
    for (uint32_t i = first; i < first + count; ++i) {
      const Bounds3& b = boxes[bvh.order[i]];
      if (!glm::all(glm::lessThanEqual(lo, b.min)) || !glm::all(glm::lessThanEqual(b.max, hi))) return false;
      seen.push_back(bvh.order[i]);
    }
    return true;
  }
  const Bvh4Node& n = nodes[ref];
  for (glm::length_t k = 0; k < 4; ++k) {
    glm::vec3 clo(n.min_x[k], n.min_y[k], n.min_z[k]), chi(n.max_x[k], n.max_y[k], n.max_z[k]);
    if (n.child[k] == vkray::BVH4_EMPTY) {
      if (clo != glm::vec3(FLT_MAX) || chi != glm::vec3(FLT_MAX)) return false;
      continue;
    }
    if (!walk(nodes, bvh, boxes, n.child[k], glm::max(clo, lo), glm::min(chi, hi), seen)) return false;
  }
  return true;
}

void expect_valid(const std::vector<Bvh4Node>& nodes, const Bvh& bvh, const std::vector<Bounds3>& boxes) {
  ASSERT_FALSE(nodes.empty());
  std::vector<uint32_t> seen;
  glm::vec3 inf(std::numeric_limits<float>::infinity());
  ASSERT_TRUE(walk(nodes, bvh, boxes, 0, -inf, inf, seen)) << "a child box misses a primitive below it";
  std::sort(seen.begin(), seen.end());
  std::vector<uint32_t> all(boxes.size());
  for (uint32_t i = 0; i < all.size(); ++i) all[i] = i;
  EXPECT_EQ(seen, all) << "every primitive in exactly one leaf";
  // a node opens its children until it holds four: only a node whose
  // children are all leaves (or a lone leaf root) has an empty slot
  for (const Bvh4Node& n : nodes) {
    int empty = 0, inner = 0;
    for (glm::length_t k = 0; k < 4; ++k) {
      empty += n.child[k] == vkray::BVH4_EMPTY;
      inner += (n.child[k] & vkray::BVH4_LEAF_BIT) == 0;
    }
    if (empty > 0) {
      EXPECT_EQ(inner, 0);
    }
  }
  const size_t inner_binary = bvh.nodes[0].leaf() ? 1 : (bvh.nodes.size() - 1) / 2;
  EXPECT_LE(nodes.size(), inner_binary);
  EXPECT_LE(bvh4_depth(nodes), std::max(1u, bvh.depth - 1)); // (bvh.depth counts the leaves)
}

} // namespace

TEST(Bvh4Layout, WriterInBlocksIsToBvh4LayoutOffset) {
  std::vector<Bounds3> lone(3);
  for (auto& b : lone) {
    b.grow(glm::vec3(0));
    b.grow(glm::vec3(1));
  }
  std::vector<Bounds3> flat(40);
  for (size_t i = 0; i < flat.size(); ++i) flat[i].grow(glm::vec3(float(i), 0, 0));
  for (const auto& boxes : {random_boxes(3000, 7, false), random_boxes(2000, 8, true), lone, flat}) {
    Bvh bvh = build_bvh(boxes, {.max_leaf_size = 4});
    const std::vector<Bvh4Node> reference = to_bvh4_layout(bvh);
    expect_valid(reference, bvh, boxes);
    for (uint32_t shift : {0u, 3u, 13u}) {
      Bvh4LayoutWriter writer(bvh, shift);
      writer.number();
      ASSERT_EQ(writer.size(), reference.size());
      EXPECT_EQ(writer.depth(), bvh4_depth(reference));
      std::vector<Bvh4Node> out(writer.size());
      for (uint32_t b = writer.blocks(); b-- > 0;) writer.write(b, out.data(), 100, 7);
      std::vector<Bvh4Node> expected = offset(reference, 100, 7);
      EXPECT_EQ(std::memcmp(out.data(), expected.data(), out.size() * sizeof(Bvh4Node)), 0)
          << boxes.size() << " boxes, blocks of 2^" << shift;
    }
  }
}

TEST(Bvh4Layout, LoneLeafRootHasThreeEmptySlots) {
  std::vector<Bounds3> boxes(2); // one box twice: nothing to split
  for (auto& b : boxes) {
    b.grow(glm::vec3(0));
    b.grow(glm::vec3(1));
  }
  Bvh bvh = build_bvh(boxes, {.max_leaf_size = 4});
  ASSERT_TRUE(bvh.nodes[0].leaf());
  std::vector<Bvh4Node> nodes = to_bvh4_layout(bvh);
  ASSERT_EQ(nodes.size(), 1u);
  EXPECT_EQ(nodes[0].child[0], vkray::BVH4_LEAF_BIT | 2u << vkray::BVH4_COUNT_SHIFT);
  for (int k = 1; k < 4; ++k) EXPECT_EQ(nodes[0].child[k], vkray::BVH4_EMPTY) << "slot " << k;
  EXPECT_EQ(nodes[0].max_x, glm::vec4(1, FLT_MAX, FLT_MAX, FLT_MAX));
  EXPECT_EQ(bvh4_depth(nodes), 1u);
  expect_valid(nodes, bvh, boxes);
}

TEST(Bvh4Layout, EmptyTreeHasNoNodes) {
  Bvh bvh = build_bvh({});
  EXPECT_TRUE(to_bvh4_layout(bvh).empty());
  Bvh4LayoutWriter writer(bvh);
  writer.number();
  EXPECT_EQ(writer.size(), 0u);
  EXPECT_EQ(writer.blocks(), 0u);
}

TEST(Bvh4Layout, LeafTooLargeIsAnError) {
  std::vector<Bounds3> boxes(64);
  for (auto& b : boxes) b.grow(glm::vec3(0.5f)); // one point: nothing to split
  Bvh bvh = build_bvh(boxes, {.max_leaf_size = 64});
  ASSERT_TRUE(bvh.nodes[0].leaf());
  try {
    to_bvh4_layout(bvh);
    FAIL() << "no error";
  } catch (const vkray::RuntimeError& e) {
    EXPECT_STREQ(e.what(), "BVH4 layout: a leaf of 64 triangles; a 4-wide node holds at most 63 in a leaf");
  }
}
