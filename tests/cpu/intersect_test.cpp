// intersect_test.cpp — each primitive: hit, miss, from inside, behind the
// origin, grazing. Values are worked out by hand.
#include <gtest/gtest.h>

#include "cpu/intersect.h"

using namespace vkray::cpu;
using glm::vec3;

namespace {
Ray ray(vec3 o, vec3 d) { return {o, glm::normalize(d)}; }
constexpr float inf = 1e30f;
} // namespace

// ---- sphere -------------------------------------------------------------
TEST(IntersectSphere, HitFromOutsideGivesNearRoot) {
  float t;
  ASSERT_TRUE(intersect_sphere(ray({0, 0, 5}, {0, 0, -1}), {0, 0, 0, 1}, 0, inf, t));
  EXPECT_FLOAT_EQ(t, 4.0f);
}
TEST(IntersectSphere, Miss) {
  float t;
  EXPECT_FALSE(intersect_sphere(ray({0, 2, 5}, {0, 0, -1}), {0, 0, 0, 1}, 0, inf, t));
}
TEST(IntersectSphere, FromInsideGivesFarRoot) {
  float t;
  ASSERT_TRUE(intersect_sphere(ray({0, 0, 0.5f}, {0, 0, -1}), {0, 0, 0, 1}, 0, inf, t));
  EXPECT_FLOAT_EQ(t, 1.5f);
}
TEST(IntersectSphere, BehindOriginIsNoHit) {
  float t;
  EXPECT_FALSE(intersect_sphere(ray({0, 0, 5}, {0, 0, 1}), {0, 0, 0, 1}, 0, inf, t));
}
TEST(IntersectSphere, GrazingTouchesAtTangent) {
  float t;
  ASSERT_TRUE(intersect_sphere(ray({1, 0, 5}, {0, 0, -1}), {0, 0, 0, 1}, 0, inf, t));
  EXPECT_NEAR(t, 5.0f, 1e-3f);
  EXPECT_FALSE(intersect_sphere(ray({1.001f, 0, 5}, {0, 0, -1}), {0, 0, 0, 1}, 0, inf, t));
}
TEST(IntersectSphere, FarSphereIsPrecise) {
  // Haines et al.'s formulation keeps a small sphere far away accurate
  float t;
  ASSERT_TRUE(intersect_sphere(ray({0, 0, 0}, {0, 0, -1}), {0, 0, -10000, 0.01f}, 0, inf, t));
  EXPECT_NEAR(t, 9999.99f, 1e-2f);
}
TEST(IntersectSphere, RespectsTMax) {
  float t;
  EXPECT_FALSE(intersect_sphere(ray({0, 0, 5}, {0, 0, -1}), {0, 0, 0, 1}, 0, 3.9f, t));
}

// ---- box ------------------------------------------------------------------
TEST(IntersectBox, HitAndNormal) {
  float t;
  Ray r = ray({0.2f, 0.3f, 5}, {0, 0, -1});
  ASSERT_TRUE(intersect_box(r, {-1, -1, -1}, {1, 1, 1}, 0, inf, t));
  EXPECT_FLOAT_EQ(t, 4.0f);
  EXPECT_EQ(box_normal({-1, -1, -1}, {1, 1, 1}, ray_at(r, t)), vec3(0, 0, 1));
}
TEST(IntersectBox, Miss) {
  float t;
  EXPECT_FALSE(intersect_box(ray({2, 0, 5}, {0, 0, -1}), {-1, -1, -1}, {1, 1, 1}, 0, inf, t));
}
TEST(IntersectBox, FromInsideGivesExit) {
  float t;
  Ray r = ray({0, 0, 0}, {1, 0, 0});
  ASSERT_TRUE(intersect_box(r, {-1, -1, -1}, {1, 2, 3}, 0, inf, t));
  EXPECT_FLOAT_EQ(t, 1.0f);
  EXPECT_EQ(box_normal({-1, -1, -1}, {1, 2, 3}, ray_at(r, t)), vec3(1, 0, 0));
}
TEST(IntersectBox, FlatBoxNormalIsItsFlatAxis) {
  // the bounds of a planar mesh (CS488's plane.obj): y extent 0, so the
  // point's offset over the half extent would be 0/0 or +-inf
  float t;
  Ray r = ray({0.3f, 5, 0.2f}, {0, -1, 0});
  ASSERT_TRUE(intersect_box(r, {-1, 0, -1}, {1, 0, 1}, 0, inf, t));
  EXPECT_FLOAT_EQ(t, 5.0f);
  EXPECT_EQ(box_normal({-1, 0, -1}, {1, 0, 1}, ray_at(r, t)), vec3(0, 1, 0));
  EXPECT_EQ(box_normal({-1, 0, -1}, {1, 0, 1}, {0.3f, 1e-7f, 0.2f}), vec3(0, 1, 0));
  EXPECT_EQ(box_normal({2, -1, -1}, {2, 1, 1}, {2, 0.5f, 0}), vec3(1, 0, 0));
}
TEST(IntersectBox, BehindOriginIsNoHit) {
  float t;
  EXPECT_FALSE(intersect_box(ray({0, 0, 5}, {0, 0, 1}), {-1, -1, -1}, {1, 1, 1}, 0, inf, t));
}
TEST(IntersectBox, GrazingAlongAFace) {
  float t;
  // a ray just outside the face plane misses, just inside hits the far face
  EXPECT_FALSE(intersect_box(ray({-5, 1.001f, 0}, {1, 0, 0}), {-1, -1, -1}, {1, 1, 1}, 0, inf, t));
  ASSERT_TRUE(intersect_box(ray({-5, 0.999f, 0}, {1, 0, 0}), {-1, -1, -1}, {1, 1, 1}, 0, inf, t));
  EXPECT_FLOAT_EQ(t, 4.0f);
}

// ---- quad -------------------------------------------------------------------
TEST(IntersectQuad, HitInsideParallelogram) {
  float t;
  // a sheared quad: corner (0,0,0), u = (2,0,0), v = (1,1,0)
  ASSERT_TRUE(intersect_quad(ray({1.4f, 0.5f, 3}, {0, 0, -1}), {0, 0, 0}, {2, 0, 0}, {1, 1, 0}, 0, inf, t));
  EXPECT_FLOAT_EQ(t, 3.0f);
}
TEST(IntersectQuad, MissOutsideParallelogram) {
  float t;
  // inside the bounding rectangle but outside the shear
  EXPECT_FALSE(intersect_quad(ray({0.1f, 0.9f, 3}, {0, 0, -1}), {0, 0, 0}, {2, 0, 0}, {1, 1, 0}, 0, inf, t));
}
TEST(IntersectQuad, FromBehindStillHits) {
  float t;
  ASSERT_TRUE(intersect_quad(ray({0.5f, 0.5f, -2}, {0, 0, 1}), {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, inf, t));
  EXPECT_FLOAT_EQ(t, 2.0f);
}
TEST(IntersectQuad, BehindOriginIsNoHit) {
  float t;
  EXPECT_FALSE(intersect_quad(ray({0.5f, 0.5f, 2}, {0, 0, 1}), {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, inf, t));
}
TEST(IntersectQuad, GrazingParallelRayMisses) {
  float t;
  EXPECT_FALSE(intersect_quad(ray({-1, 0.5f, 0}, {1, 0, 0}), {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, inf, t));
}

// ---- triangle ------------------------------------------------------------------
TEST(IntersectTriangle, HitInside) {
  float t;
  ASSERT_TRUE(intersect_triangle(ray({0.25f, 0.25f, 1}, {0, 0, -1}), {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, inf, t));
  EXPECT_FLOAT_EQ(t, 1.0f);
}
TEST(IntersectTriangle, MissOutsideHypotenuse) {
  float t;
  EXPECT_FALSE(intersect_triangle(ray({0.6f, 0.6f, 1}, {0, 0, -1}), {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, inf, t));
}
TEST(IntersectTriangle, BackFaceHits) {
  float t;
  ASSERT_TRUE(intersect_triangle(ray({0.25f, 0.25f, -1}, {0, 0, 1}), {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, inf, t));
  EXPECT_FLOAT_EQ(t, 1.0f);
}
TEST(IntersectTriangle, BehindOriginIsNoHit) {
  float t;
  EXPECT_FALSE(intersect_triangle(ray({0.25f, 0.25f, 1}, {0, 0, 1}), {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, inf, t));
}
TEST(IntersectTriangle, TMinEpsilonRejectsSelfHit) {
  float t;
  // an origin on the surface, as a secondary ray would have: no hit beyond t_min
  EXPECT_FALSE(intersect_triangle(ray({0.25f, 0.25f, 0}, {0, 0, -1}), {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 1e-4f, inf, t));
}
TEST(IntersectTriangle, GrazingInPlaneMisses) {
  float t;
  EXPECT_FALSE(intersect_triangle(ray({-1, 0.2f, 0}, {1, 0, 0}), {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, inf, t));
}
TEST(IntersectTriangle, OnEdgeHits) {
  float t;
  EXPECT_TRUE(intersect_triangle(ray({0.5f, 0, 1}, {0, 0, -1}), {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, inf, t));
}
