// shape_bounds_test.cpp — object-space bounds of every analytic shape
// (host/bvh/shape_bounds.h): they contain points sampled on the surface, and
// are tight: each of the six faces is touched by a sample within 1e-4.
#include <functional>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "core/constants.h"
#include "bvh/shape_bounds.h"

using namespace vkray;
using namespace vkray::cpu; // pi (core/constants.h)
using namespace vkray::bvh;
using glm::vec3;
using glm::vec4;

namespace {
ShapeData shape(uint32_t type, vec4 p0, vec4 p1 = vec4(0), vec4 p2 = vec4(0)) {
  return ShapeData{type, 0, 0, 0, p0, p1, p2};
}

/// Surface points on a (2 n + 1) x (2 n + 1) grid of each shape's two
/// parameters, so that the angles 0, pi / 2, pi and 3 pi / 2 and both ends of
/// every range are among them.
std::vector<vec3> samples(const ShapeData& s, int n = 32) {
  std::vector<vec3> points;
  vec4 p0 = s.p0;
  auto grid = [&](const std::function<void(float, float)>& add) {
    for (int i = 0; i <= 4 * n; ++i)
      for (int j = 0; j <= 2 * n; ++j)
        add(float(i) / (4 * n), float(j) / (2 * n));
  };
  auto ring = [](float a) { return vec3(std::cos(two_pi * a), 0, -std::sin(two_pi * a)); };
  switch (s.type) {
  case SHAPE_SPHERE:
    grid([&](float a, float b) {
      float theta = pi * b;
      points.push_back(vec3(p0) +
                       p0.w * (std::sin(theta) * ring(a) + vec3(0, -std::cos(theta), 0)));
    });
    break;
  case SHAPE_BOX:
    grid([&](float a, float b) {
      vec3 lo(p0), hi(s.p1);
      for (float side : {0.0f, 1.0f})
        for (vec3 f : {vec3(side, a, b), vec3(a, side, b), vec3(a, b, side)})
          points.push_back(lo + f * (hi - lo));
    });
    break;
  case SHAPE_QUAD:
    grid([&](float a, float b) { points.push_back(vec3(p0) + a * vec3(s.p1) + b * vec3(s.p2)); });
    break;
  case SHAPE_DISK:
    grid([&](float a, float b) { points.push_back((p0.y + b * (p0.x - p0.y)) * ring(a)); });
    break;
  case SHAPE_CYLINDER:
    grid([&](float a, float b) { points.push_back(p0.x * ring(a) + vec3(0, b * p0.y, 0)); });
    break;
  case SHAPE_CONE:
    grid([&](float a, float b) {
      points.push_back((p0.x + b * (p0.z - p0.x)) * ring(a) + vec3(0, b * p0.y, 0));
    });
    break;
  case SHAPE_TORUS:
    grid([&](float a, float b) {
      float theta = two_pi * b;
      points.push_back(p0.x * ring(a) +
                       p0.y * (std::cos(theta) * ring(a) + vec3(0, std::sin(theta), 0)));
    });
    break;
  }
  return points;
}

void expect_tight(const ShapeData& s) {
  auto [lo, hi] = shape_object_bounds(s);
  std::vector<vec3> points = samples(s);
  ASSERT_FALSE(points.empty());
  vec3 seen_lo(1e30f), seen_hi(-1e30f);
  for (vec3 p : points) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(p[k], lo[k] - 1e-5f) << "type " << s.type << " axis " << k;
      EXPECT_LE(p[k], hi[k] + 1e-5f) << "type " << s.type << " axis " << k;
    }
    seen_lo = glm::min(seen_lo, p);
    seen_hi = glm::max(seen_hi, p);
  }
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(seen_lo[k], lo[k], 1e-4f) << "type " << s.type << " axis " << k;
    EXPECT_NEAR(seen_hi[k], hi[k], 1e-4f) << "type " << s.type << " axis " << k;
  }
}
} // namespace

TEST(ShapeBounds, SphereBoxQuad) {
  expect_tight(shape(SHAPE_SPHERE, {1, 2, 3, 0.5f}));
  expect_tight(shape(SHAPE_BOX, {-1, -2, 0, 0}, {1, 2, 3, 0}));
  expect_tight(shape(SHAPE_BOX, {1, 2, 3, 0}, {-1, -2, 0, 0})); // corners given the other way
  expect_tight(shape(SHAPE_QUAD, {1, 0, 0, 0}, {2, 0, 1, 0}, {-1, 1, 0, 0}));
  auto [lo, hi] = shape_object_bounds(shape(SHAPE_BOX, {1, 2, 3, 0}, {-1, -2, 0, 0}));
  EXPECT_EQ(lo, vec3(-1, -2, 0));
  EXPECT_EQ(hi, vec3(1, 2, 3));
}
TEST(ShapeBounds, DiskIsFlat) {
  expect_tight(shape(SHAPE_DISK, {2, 0.5f, 0, 0}));
  auto [lo, hi] = shape_object_bounds(shape(SHAPE_DISK, {2, 0.5f, 0, 0}));
  EXPECT_EQ(lo, vec3(-2, 0, -2));
  EXPECT_EQ(hi, vec3(2, 0, 2));
}
TEST(ShapeBounds, CylindersAndCones) {
  expect_tight(shape(SHAPE_CYLINDER, {0.5f, 3, 0, 0}));
  expect_tight(shape(SHAPE_CYLINDER, {0.5f, 3, 1, 0}));
  expect_tight(shape(SHAPE_CONE, {1, 2, 0, 1}));       // full
  expect_tight(shape(SHAPE_CONE, {1, 2, 0.3f, 0}));    // truncated
  expect_tight(shape(SHAPE_CONE, {0.2f, 1, 1.5f, 1})); // wider at the top
  expect_tight(shape(SHAPE_CONE, {0, 1, 1, 0}));       // apex at the bottom
}
TEST(ShapeBounds, Torus) {
  expect_tight(shape(SHAPE_TORUS, {2, 0.5f, 0, 0}));
  auto [lo, hi] = shape_object_bounds(shape(SHAPE_TORUS, {2, 0.5f, 0, 0}));
  EXPECT_EQ(lo, vec3(-2.5f, -0.5f, -2.5f));
  EXPECT_EQ(hi, vec3(2.5f, 0.5f, 2.5f));
}
TEST(ShapeBounds, UnknownTypeThrows) {
  EXPECT_THROW(shape_object_bounds(shape(42, vec4(1))), std::invalid_argument);
}
