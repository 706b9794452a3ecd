// scene_buffers_blas_test.cpp — compile_scene's BLASes, triangles,
// attributes, colours, mesh records and BLAS statistics are, byte for byte,
// those of the plain recipe (each mesh's triangle boxes in a list, build_bvh,
// to_bvh4_layout, refs made global, triangles appended in leaf order), at
// any thread count: the parallel, in-place assembly changes no bit.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "bvh/build.h"
#include "bvh/bvh4_layout.h"
#include "core/error.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

/// A height field with normals, uvs and (when `colors`) vertex colours.
Mesh height_field(uint32_t n, bool colors) {
  Mesh m;
  m.name = "field";
  for (uint32_t j = 0; j < n; ++j) {
    for (uint32_t i = 0; i < n; ++i) {
      float x = -1 + 2.0f * float(i) / float(n - 1), z = -1 + 2.0f * float(j) / float(n - 1);
      m.positions.emplace_back(x, 0.2f * std::sin(3 * x) * std::cos(7 * z), z);
      m.normals.push_back(glm::normalize(glm::vec3(-x, 1, z)));
      m.uvs.emplace_back(float(i) / float(n), float(j) / float(n));
      if (colors) m.colors.emplace_back(x, z, 0.5f, 1);
    }
  }
  for (uint32_t j = 0; j + 1 < n; ++j) {
    for (uint32_t i = 0; i + 1 < n; ++i) {
      uint32_t a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      m.triangles.emplace_back(a, c, b);
      m.triangles.emplace_back(b, c, d);
    }
  }
  return m;
}

/// What compile_scene must produce for the meshes, the plain way.
struct Plain {
  std::vector<Bvh4Node> blas;
  std::vector<TriangleData> triangles;
  std::vector<TriangleAttributes> attributes;
  std::vector<TriangleColors> colors;
  std::vector<MeshData> meshes;
  double sah_cost = 0;
  uint32_t depth = 0, node_depth = 0;
  std::vector<uint32_t> leaf_sizes;
};

Plain plain_recipe(const Scene& s) {
  Plain p;
  for (const Mesh& m : s.meshes) {
    std::vector<bvh::Bounds3> boxes(m.triangles.size());
    bvh::Bounds3 all;
    for (size_t i = 0; i < m.triangles.size(); ++i) {
      for (int k = 0; k < 3; ++k) boxes[i].grow(m.positions[m.triangles[i][k]]);
      all.grow(boxes[i]);
    }
    bvh::Bvh tree = bvh::build_bvh(boxes, {.max_leaf_size = 4, .threads = 1});
    MeshData d{};
    d.first_node = uint32_t(p.blas.size());
    d.first_triangle = uint32_t(p.triangles.size());
    d.triangle_count = uint32_t(m.triangles.size());
    d.has_normals = m.normals.empty() ? 0 : 1;
    d.bounds_min = vec4(all.min, 0);
    d.bounds_max = vec4(all.max, 0);
    d.first_color = m.colors.empty() ? VERTEX_COLORS_NONE : uint32_t(p.colors.size());
    const std::vector<Bvh4Node> wide = bvh::to_bvh4_layout(tree);
    p.node_depth = std::max(p.node_depth, bvh::bvh4_depth(wide));
    for (Bvh4Node node : wide) {
      for (glm::length_t k = 0; k < 4; ++k) {
        uint32_t& ref = node.child[k];
        if (ref == BVH4_EMPTY) continue;
        ref += (ref & BVH4_LEAF_BIT) != 0 ? d.first_triangle : d.first_node;
      }
      p.blas.push_back(node);
    }
    for (uint32_t t : tree.order) {
      glm::uvec3 v = m.triangles[t];
      p.triangles.push_back({vec4(m.positions[v.x], 0), vec4(m.positions[v.y], 0),
                             vec4(m.positions[v.z], 0)});
      glm::vec3 n[3] = {glm::vec3(0), glm::vec3(0), glm::vec3(0)};
      glm::vec2 uv[3] = {glm::vec2(0), glm::vec2(0), glm::vec2(0)};
      for (int k = 0; k < 3; ++k) {
        if (!m.normals.empty()) n[k] = m.normals[v[k]];
        if (!m.uvs.empty()) uv[k] = m.uvs[v[k]];
      }
      p.attributes.push_back({n[0], uv[0].x, n[1], uv[0].y, n[2], uv[1].x, uv[1].y, uv[2].x,
                              uv[2].y, 0});
      if (!m.colors.empty()) p.colors.push_back({m.colors[v.x], m.colors[v.y], m.colors[v.z]});
    }
    p.meshes.push_back(d);
    p.sah_cost += bvh::sah_cost(tree);
    p.depth = std::max(p.depth, tree.depth);
    std::vector<uint32_t> h = bvh::leaf_size_histogram(tree);
    if (p.leaf_sizes.size() < h.size()) p.leaf_sizes.resize(h.size(), 0);
    for (size_t i = 0; i < h.size(); ++i) p.leaf_sizes[i] += h[i];
  }
  return p;
}

template <class T> void expect_same_bytes(const std::vector<T>& got, const std::vector<T>& want,
                                          const char* what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (size_t i = 0; i < got.size(); ++i)
    ASSERT_EQ(std::memcmp(&got[i], &want[i], sizeof(T)), 0) << what << " " << i;
}

} // namespace

TEST(CompileSceneBlas, SameBytesAsThePlainRecipeAtAnyThreadCount) {
  Scene s;
  s.materials.push_back({});
  s.meshes.push_back(Mesh{.name = "empty"}); // no triangles, first: the next BLAS is moved in
  s.meshes.push_back(height_field(183, true)); // 66,248 triangles: copied in parallel chunks
  Mesh bare;                                   // no normals, uvs or colours
  bare.name = "bare";
  bare.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, -0.0f}};
  bare.triangles = {{0, 1, 2}, {1, 3, 2}, {0, 3, 2}};
  s.meshes.push_back(bare);
  s.meshes.push_back(height_field(12, false)); // appended after the others, indices offset
  for (int i = 1; i < 4; ++i) {
    Shape shape;
    shape.type = ShapeType::mesh;
    shape.mesh = i;
    shape.material = 0;
    s.shapes.push_back(shape);
  }
  ASSERT_GE(s.meshes[1].triangles.size(), size_t(1) << 16);
  const Plain want = plain_recipe(s);
  for (uint32_t threads : {1u, 2u, 3u}) {
    SCOPED_TRACE(testing::Message() << threads << " threads");
    SceneBuffers b = compile_scene(s, s.settings, {.blas_leaf_size = 4, .threads = threads});
    expect_same_bytes(b.blas, want.blas, "BLAS node");
    expect_same_bytes(b.triangles, want.triangles, "triangle");
    expect_same_bytes(b.attributes, want.attributes, "attributes of triangle");
    expect_same_bytes(b.colors, want.colors, "colours of triangle");
    expect_same_bytes(b.meshes, want.meshes, "mesh");
    EXPECT_EQ(b.blas_stats.sah_cost, want.sah_cost);
    EXPECT_EQ(b.blas_stats.depth, want.depth);
    EXPECT_EQ(b.blas_stats.node_depth, want.node_depth);
    EXPECT_EQ(b.blas_stats.leaf_sizes, want.leaf_sizes);
    EXPECT_EQ(b.blas_stats.nodes, uint32_t(want.blas.size()));
  }
}

TEST(CompileSceneBlas, ColourCountMismatchNamesTheMesh) {
  Scene s;
  Mesh m = height_field(3, true);
  m.name = "painted.ply";
  m.colors.pop_back();
  s.meshes.push_back(m);
  try {
    compile_scene(s, s.settings);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "mesh 'painted.ply' has 8 vertex colours for 9 vertices");
  }
}
