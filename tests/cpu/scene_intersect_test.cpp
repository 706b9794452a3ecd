// scene_intersect_test.cpp — the two-level BVH traversal finds exactly what
// brute force finds (the same nearest hit, the same occlusion), on random
// rays through a random scene of transformed shapes and instanced meshes,
// while visiting few nodes.
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "cpu/scene_intersect.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

Mesh random_mesh(std::mt19937& rng, uint32_t triangles) {
  std::uniform_real_distribution<float> u(-1, 1);
  Mesh m;
  for (uint32_t i = 0; i < triangles; ++i) {
    glm::vec3 c(u(rng), u(rng), u(rng));
    for (int k = 0; k < 3; ++k) m.positions.push_back(c + 0.2f * glm::vec3(u(rng), u(rng), u(rng)));
    m.triangles.emplace_back(3 * i, 3 * i + 1, 3 * i + 2);
  }
  return m;
}

/// Random shapes; `centres` gets where each was placed (rays aim at them).
SceneBuffers random_scene(uint32_t seed, std::vector<glm::vec3>& centres) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1, 1);
  Scene s;
  s.materials.push_back({});
  s.meshes = {random_mesh(rng, 300), random_mesh(rng, 50)};
  const ShapeType types[] = {ShapeType::sphere, ShapeType::box,      ShapeType::quad,
                             ShapeType::disk,   ShapeType::cylinder, ShapeType::cone,
                             ShapeType::torus,  ShapeType::mesh};
  for (int i = 0; i < 120; ++i) {
    Shape shape;
    shape.type = types[i % 8];
    shape.material = 0;
    shape.min = glm::vec3(-0.3f);
    shape.max = glm::vec3(0.3f);
    shape.radius = 0.3f;
    shape.height = 0.5f;
    shape.major_radius = 0.3f;
    shape.minor_radius = 0.1f;
    shape.mesh = i % 2;
    glm::mat4 t = glm::translate(glm::mat4(1), 6.0f * glm::vec3(u(rng), u(rng), u(rng)));
    t = glm::rotate(t, 3.0f * u(rng), glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + 1e-3f));
    t = glm::scale(t, glm::vec3(1.0f + 0.5f * u(rng), 1.0f + 0.5f * u(rng), 1.0f + 0.5f * u(rng)));
    shape.transform = t;
    centres.push_back(glm::vec3(t[3]));
    s.shapes.push_back(shape);
  }
  return compile_scene(s, s.settings);
}

} // namespace

TEST(SceneIntersect, BvhFindsWhatBruteForceFinds) {
  for (uint32_t seed : {1u, 2u, 3u}) {
    std::vector<glm::vec3> centres;
    SceneBuffers scene = random_scene(seed, centres);
    std::mt19937 rng(seed * 7);
    std::uniform_real_distribution<float> u(-1, 1);
    cpu::TraversalOptions bvh{true, false}, brute{false, false};
    uint32_t hits = 0, mismatches = 0;
    uint64_t visited_total = 0;
    const uint32_t rays = 4000;
    for (uint32_t i = 0; i < rays; ++i) {
      // from anywhere, towards (near) a random shape
      glm::vec3 origin = 8.0f * glm::vec3(u(rng), u(rng), u(rng));
      glm::vec3 target = centres[i % centres.size()] + 0.3f * glm::vec3(u(rng), u(rng), u(rng));
      cpu::Ray ray{origin, glm::normalize(target - origin)};
      cpu::Hit a, b;
      uint32_t visited = 0;
      bool found_a = cpu::intersect_scene_counted(scene, bvh, ray, 0, 1e30f, 0, false, a, visited);
      bool found_b = cpu::intersect_scene(scene, brute, ray, 0, 1e30f, 0, false, b);
      visited_total += visited;
      EXPECT_EQ(cpu::occluded(scene, bvh, ray, 0, 1e30f, 0), found_b);
      if (found_a != found_b) {
        ++mismatches;
        continue;
      }
      if (!found_a) continue;
      ++hits;
      // the same surface: the same t (instances may differ only where two overlap exactly)
      if (std::abs(a.t - b.t) > 1e-4f * std::max(1.0f, b.t)) ++mismatches;
    }
    EXPECT_EQ(mismatches, 0u) << "seed " << seed;
    EXPECT_GT(hits, rays / 3) << "enough rays hit for the test to mean something";
    double mean_visited = double(visited_total) / rays;
    EXPECT_LT(mean_visited, double(scene.tlas.size() + scene.blas.size()) / 4)
        << "the BVH prunes: mean nodes visited " << mean_visited;
  }
}

namespace {

/// Two walls of 2 x 10 x 10 triangles across x, y in [-1, 1]: at z = 1 and z = 10.
SceneBuffers two_walls() {
  Scene s;
  s.materials.push_back({});
  Mesh m;
  for (float z : {1.0f, 10.0f})
    for (int i = 0; i < 10; ++i)
      for (int j = 0; j < 10; ++j) {
        const float x0 = -1 + 0.2f * float(i), y0 = -1 + 0.2f * float(j);
        const uint32_t v = uint32_t(m.positions.size());
        m.positions.insert(m.positions.end(), {{x0, y0, z}, {x0 + 0.2f, y0, z}, {x0 + 0.2f, y0 + 0.2f, z},
                                               {x0, y0 + 0.2f, z}});
        m.triangles.emplace_back(v, v + 1, v + 2);
        m.triangles.emplace_back(v, v + 2, v + 3);
      }
  s.meshes.push_back(m);
  Shape shape;
  shape.type = ShapeType::mesh;
  shape.material = 0;
  shape.mesh = 0;
  s.shapes.push_back(shape);
  return compile_scene(s, s.settings);
}

} // namespace

// traverse_bvh drops the BLAS entries a nearer hit has put out of reach,
// unloaded: a ray through both walls loads the nodes it loads when its t_max
// stops short of the far wall (whose boxes are then culled before they are
// stacked), none of the far wall's
TEST(SceneIntersect, EntriesBeyondTheNearestHitAreNotLoaded) {
  SceneBuffers scene = two_walls();
  cpu::TraversalOptions bvh{true, false};
  for (glm::vec2 xy : {glm::vec2(0.05f, 0.03f), glm::vec2(-0.55f, 0.71f), glm::vec2(0.9f, -0.3f)}) {
    cpu::Ray ray{glm::vec3(xy, 0.0f), glm::vec3(0, 0, 1)};
    cpu::Hit through, short_of;
    uint32_t visited_through = 0, visited_short = 0;
    ASSERT_TRUE(cpu::intersect_scene_counted(scene, bvh, ray, 0, 1e30f, 0, false, through, visited_through));
    ASSERT_TRUE(cpu::intersect_scene_counted(scene, bvh, ray, 0, 1.5f, 0, false, short_of, visited_short));
    EXPECT_FLOAT_EQ(through.t, 1.0f);
    EXPECT_EQ(through.t, short_of.t);
    EXPECT_GT(visited_through, 1u);
    EXPECT_EQ(visited_through, visited_short) << "ray at " << xy.x << ", " << xy.y;
  }
}
