// Tests of bench/wide_bvh.cpp: the BVH4 and compressed BVH8 collapsed from
// compile_scene's binary BLAS keep every triangle exactly once, and every
// (decoded) child box holds the triangles below it.
#include <gtest/gtest.h>

#include <random>

#include "render/scene_buffers.h"
#include "scene/scene.h"
#include "../../bench/wide_bvh.h" // (the benchmark's folder is not on the include path)

using namespace vkray;
using namespace vkray::bench;

namespace {

/// One mesh of `count` random triangles of edge up to `size`, centred in
/// clusters around `offset` (far from the origin: the quantization's floats).
Scene triangle_soup(uint32_t count, float size, glm::vec3 offset, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0, 1);
  Mesh m;
  m.name = "soup";
  for (uint32_t i = 0; i < count; ++i) {
    glm::vec3 cluster(float(i % 7), float(i % 3) * 0.01f, float(i % 5) * 100);
    glm::vec3 p = offset + cluster + glm::vec3(unit(rng), unit(rng), unit(rng));
    auto v = uint32_t(m.positions.size());
    for (int k = 0; k < 3; ++k)
      m.positions.push_back(p + size * glm::vec3(unit(rng), unit(rng), unit(rng)));
    m.triangles.push_back({v, v + 1, v + 2});
  }
  Scene s;
  s.materials.push_back({});
  s.meshes.push_back(m);
  Shape shape;
  shape.type = ShapeType::mesh;
  shape.mesh = 0;
  shape.material = 0;
  s.shapes.push_back(shape);
  return s;
}

void expect_valid_trees(const Scene& s) {
  SceneBuffers b = compile_scene(s, s.settings);
  ASSERT_EQ(b.meshes.size(), 1u);
  const std::vector<BvhNode> binary = binary_blas(s);
  const uint32_t root = 0;
  Bvh4 bvh4 = collapse_bvh4(binary, root);
  EXPECT_EQ(check_bvh4(bvh4, binary, root, b.triangles), "");
  std::vector<Bvh4QuantizedNode> q = quantize_bvh4(bvh4);
  EXPECT_EQ(check_bvh4_quantized(q, bvh4), "");
  Bvh8 bvh8 = collapse_bvh8(binary, root, b.triangles);
  EXPECT_EQ(check_bvh8(bvh8, binary, root), "");
  EXPECT_EQ(bvh8.triangles.size(), bvh8.order.size());
  // wider nodes: fewer of them, and shallower trees
  EXPECT_LE(bvh4.nodes.size(), binary.size());
  // the renderer's own 4-wide BLAS is the same collapse
  EXPECT_EQ(bvh4.nodes.size(), b.blas.size());
  EXPECT_LE(bvh8.nodes.size(), bvh4.nodes.size());
  EXPECT_LE(bvh4.depth, b.blas_stats.depth);
  EXPECT_LE(bvh8.depth, bvh4.depth);
  // a node opens its children until it holds four: only the root of a tree
  // of fewer than four leaves, or a node whose children are all leaves, has fewer
  for (const Bvh4Node& n : bvh4.nodes) {
    int empty = 0, inner = 0;
    for (glm::length_t i = 0; i < 4; ++i) {
      empty += n.child[i] == WIDE_LEAF_BIT;
      inner += (n.child[i] & WIDE_LEAF_BIT) == 0;
    }
    if (empty > 0) {
      EXPECT_EQ(inner, 0);
    }
  }
}

} // namespace

TEST(WideBvh, RandomTrianglesFarFromTheOrigin) {
  expect_valid_trees(triangle_soup(5000, 0.05f, {1e4f, -3e3f, 7.5f}, 1));
}

TEST(WideBvh, LargeAndTinyTriangles) {
  expect_valid_trees(triangle_soup(3000, 10.0f, {0, 0, 0}, 2));
  expect_valid_trees(triangle_soup(3000, 1e-4f, {-0.5f, 0.25f, 1e3f}, 3));
}

TEST(WideBvh, OneTriangle) {
  // the binary root is a leaf beside bvh::to_gpu_layout's placeholder
  expect_valid_trees(triangle_soup(1, 1.0f, {0, 0, 0}, 4));
}

TEST(WideBvh, ChecksFindABoxThatMissesItsTriangles) {
  Scene s = triangle_soup(500, 0.1f, {2, 3, 4}, 5);
  SceneBuffers b = compile_scene(s, s.settings);
  const std::vector<BvhNode> binary = binary_blas(s);
  const uint32_t root = 0;
  Bvh4 bvh4 = collapse_bvh4(binary, root);
  Bvh4 shrunk = bvh4;
  shrunk.nodes[0].max_x = shrunk.nodes[0].min_x;
  EXPECT_EQ(check_bvh4(shrunk, binary, root, b.triangles),
            "BVH4: a child box does not hold a triangle of its subtree");
  std::vector<Bvh4QuantizedNode> q = quantize_bvh4(bvh4);
  q[0].hi_x = 0; // hi_x of children 0..3 decoded at the origin
  EXPECT_EQ(check_bvh4_quantized(q, bvh4).rfind("quantized BVH4: node 0 child ", 0), 0u);
  Bvh8 bvh8 = collapse_bvh8(binary, root, b.triangles);
  bvh8.nodes[0].hi_x[0] = bvh8.nodes[0].hi_x[1] = 0;
  EXPECT_EQ(check_bvh8(bvh8, binary, root), "BVH8: a decoded child box misses a triangle below it");
}
