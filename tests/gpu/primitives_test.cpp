// primitives_test.cpp — the GLSL primitives (shaders/lib/intersect*.glsl and
// shape_surface.glsl, run by tests/shaders/primitives_test.comp on lavapipe)
// agree with their C++ twins (host/cpu/intersect*.h, shape_surface.h): the
// same hit or miss, t, normal and UV, on random rays (a quarter from inside)
// at every shape and on a dense grid of rays at a torus.
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "gpu/query_kernel.h"

#include "cpu/intersect.h"
#include "cpu/intersect_quadrics.h"
#include "cpu/intersect_torus.h"
#include "cpu/shape_surface.h"
#include "gpu/buffer.h"
#include "gpu/context.h"
#include "shared/scene_layout.h"

using namespace vkray;
using glm::vec2;
using glm::vec3;
using glm::vec4;

namespace {
/// The kernel's std430 records (tests/shaders/primitives_test.comp).
struct Query {
  vec3 origin;
  float t_min;
  vec3 direction; // unit
  float t_max;
  uint32_t type;  // SHAPE_*
  uint32_t unused0, unused1, unused2;
  vec4 p0, p1, p2; // the shape's parameters, as ShapeData's
};
struct Answer {
  float hit; // 1 when hit
  float t;
  vec2 uv;
  vec3 normal;
  float unused0;
};
static_assert(sizeof(Query) == 96 && sizeof(Answer) == 32);

bool cpu_intersect(const Query& q, float& t) {
  cpu::Ray r{q.origin, q.direction};
  float t_min = q.t_min, t_max = q.t_max;
  switch (q.type) {
  case SHAPE_SPHERE: return cpu::intersect_sphere(r, q.p0, t_min, t_max, t);
  case SHAPE_BOX: return cpu::intersect_box(r, vec3(q.p0), vec3(q.p1), t_min, t_max, t);
  case SHAPE_QUAD:
    return cpu::intersect_quad(r, vec3(q.p0), vec3(q.p1), vec3(q.p2), t_min, t_max, t);
  case SHAPE_DISK: return cpu::intersect_disk(r, q.p0, t_min, t_max, t);
  case SHAPE_CYLINDER: return cpu::intersect_cylinder(r, q.p0, t_min, t_max, t);
  case SHAPE_CONE: return cpu::intersect_cone(r, q.p0, t_min, t_max, t);
  case SHAPE_TORUS: return cpu::intersect_torus(r, q.p0, t_min, t_max, t);
  case SHAPE_PLANE: return cpu::intersect_plane(r, vec3(q.p0), vec3(q.p1), t_min, t_max, t);
  }
  t = 0;
  return false;
}
} // namespace

TEST(GpuPrimitives, MatchCppTwins) {
  struct Shape {
    uint32_t type;
    vec4 p0, p1, p2;
  };
  const Shape shapes[] = {
      {SHAPE_SPHERE, {0.1f, 0.2f, 0.3f, 1}, {}, {}},
      {SHAPE_BOX, {-1, -0.5f, -0.8f, 0}, {1, 0.5f, 0.8f, 0}, {}},
      {SHAPE_QUAD, {-1, -1, 0.2f, 0}, {2, 0, 0.1f, 0}, {0.5f, 2, 0, 0}},
      {SHAPE_DISK, {1, 0.3f, 0, 0}, {}, {}},
      {SHAPE_CYLINDER, {0.7f, 1.5f, 1, 0}, {}, {}},
      {SHAPE_CYLINDER, {0.7f, 1.5f, 0, 0}, {}, {}},
      {SHAPE_CONE, {1, 1.5f, 0, 1}, {}, {}},
      {SHAPE_CONE, {0.4f, 1, 0.9f, 1}, {}, {}},
      {SHAPE_CONE, {0, 1, 1, 0}, {}, {}},
      {SHAPE_TORUS, {1, 0.3f, 0, 0}, {}, {}},
      {SHAPE_TORUS, {1, 0.05f, 0, 0}, {}, {}},
      // through (0.2, -0.3, 0.1), unit normal (2, 6, 3) / 7, a unit tangent (3, 0, -2) / sqrt 13
      {SHAPE_PLANE, {0.2f, -0.3f, 0.1f, 0}, {2 / 7.0f, 6 / 7.0f, 3 / 7.0f, 0}, {0.83205029f, 0, -0.5547002f, 0}},
  };
  std::vector<Query> queries;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> uni(-1, 1);
  for (const Shape& s : shapes)
    for (int i = 0; i < 20000; ++i) {
      vec3 o = (i % 4 == 0 ? 0.8f : 4.0f) * vec3(uni(rng), uni(rng), uni(rng));
      vec3 d = glm::normalize(1.3f * vec3(uni(rng), uni(rng) + 0.5f, uni(rng)) - o);
      queries.push_back({o, 0, d, 1e30f, s.type, 0, 0, 0, s.p0, s.p1, s.p2});
    }
  // a dense grid at the torus (1, 0.25) from four directions
  for (vec3 dir :
       {vec3(0, -1, 0), vec3(0, 0, -1), vec3(0.3f, -0.5f, -0.8f), vec3(-0.7f, -0.15f, 0.5f)}) {
    vec3 d = glm::normalize(dir);
    vec3 up = std::abs(d.y) > 0.9f ? vec3(1, 0, 0) : vec3(0, 1, 0);
    vec3 u = glm::normalize(glm::cross(up, d)), v = glm::cross(d, u);
    for (int i = 0; i < 128; ++i)
      for (int j = 0; j < 128; ++j) {
        float a = 1.3125f * (2 * (i + 0.5f) / 128 - 1), b = 1.3125f * (2 * (j + 0.5f) / 128 - 1);
        vec3 o = -5.0f * d + a * u + b * v;
        queries.push_back({o, 0, d, 1e30f, SHAPE_TORUS, 0, 0, 0, {1, 0.25f, 0, 0}, {}, {}});
      }
  }

  gpu::Context ctx({.device = "lavapipe", .validate = true});
  std::vector<Answer> answers = test::run_query_kernel<Answer>(ctx, "primitives_test", queries);

  size_t hits = 0, hit_differs = 0, t_differs = 0, bit_equal = 0;
  for (size_t i = 0; i < queries.size(); ++i) {
    const Query& q = queries[i];
    const Answer& a = answers[i];
    float t = 0;
    bool hit = cpu_intersect(q, t);
    if (hit != (a.hit != 0)) {
      ++hit_differs;
      continue;
    }
    if (!hit) continue;
    ++hits;
    if (t == a.t) ++bit_equal;
    if (std::abs(t - a.t) > 1e-5f * std::max(t, 1e-3f)) {
      ++t_differs;
      continue;
    }
    vec3 n;
    vec2 uv;
    cpu::shape_surface(q.type, q.p0, q.p1, q.p2,
                       cpu::ray_at({q.origin, q.direction}, t), n, uv);
    ASSERT_LT(glm::length(n - a.normal), 1e-4f) << "query " << i << " type " << q.type;
    float du = std::abs(uv.x - a.uv.x);
    if (q.type == SHAPE_PLANE) {
      // uv are distances on the plane, not in [0, 1]: relative to their size, and no wrap
      float tol = 1e-5f * std::max(1.0f, glm::length(uv));
      EXPECT_LT(du, tol) << "query " << i << " type " << q.type;
      EXPECT_LT(std::abs(uv.y - a.uv.y), tol) << "query " << i << " type " << q.type;
      continue;
    }
    EXPECT_LT(std::min(du, 1 - du), 1e-4f) << "query " << i << " type " << q.type; // u wraps
    EXPECT_LT(std::abs(uv.y - a.uv.y), 1e-4f) << "query " << i << " type " << q.type;
  }
  std::printf(
      "[ gpu prim ] %zu queries, %zu hits, %zu bit-equal t, %zu hit/miss and %zu t differ\n",
      queries.size(), hits, bit_equal, hit_differs, t_differs);
  // float rounding may differ on another device; lavapipe gives 0 and 0
  EXPECT_LE(hit_differs + t_differs, queries.size() / 10000);
  EXPECT_GT(hits, queries.size() / 4);
  EXPECT_EQ(ctx.validation_message_count(), 0u);
}
