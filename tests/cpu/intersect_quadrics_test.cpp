// intersect_quadrics_test.cpp — disk, cylinder and cone (host/cpu/
// intersect_quadrics.h): hit, miss, from inside, behind the origin, grazing,
// caps on and off, the annulus hole, full and truncated cones. Values are
// worked out by hand; the cone with equal radii is checked against the
// cylinder on a grid of rays.
#include <gtest/gtest.h>

#include "cpu/intersect_quadrics.h"

using namespace vkray::cpu;
using glm::vec3;
using glm::vec4;

namespace {
Ray ray(vec3 o, vec3 d) { return {o, glm::normalize(d)}; }
constexpr float inf = 1e30f;
const vec4 unit_disk{1, 0, 0, 0};
const vec4 annulus{1, 0.5f, 0, 0};
vec4 cylinder(bool capped) { return {1, 2, capped ? 1.0f : 0.0f, 0}; }
vec4 full_cone(bool capped) { return {1, 2, 0, capped ? 1.0f : 0.0f}; } // apex (0, 2, 0)
vec4 truncated_cone(bool capped) { return {1, 1, 0.5f, capped ? 1.0f : 0.0f}; }
vec4 inverted_cone(bool capped) { return {0, 1, 1, capped ? 1.0f : 0.0f}; } // apex at 0
} // namespace

// ---- disk -------------------------------------------------------------------
TEST(IntersectDisk, HitFromAboveAndBelow) {
  float t;
  ASSERT_TRUE(intersect_disk(ray({0.3f, 2, 0.2f}, {0, -1, 0}), unit_disk, 0, inf, t));
  EXPECT_FLOAT_EQ(t, 2.0f);
  ASSERT_TRUE(intersect_disk(ray({0.3f, -2, 0.2f}, {0, 1, 0}), unit_disk, 0, inf, t));
  EXPECT_FLOAT_EQ(t, 2.0f);
}
TEST(IntersectDisk, ObliqueHitThroughCentre) {
  float t;
  ASSERT_TRUE(intersect_disk(ray({0, 1, -1}, {0, -1, 1}), unit_disk, 0, inf, t));
  EXPECT_NEAR(t, std::sqrt(2.0f), 1e-6f);
}
TEST(IntersectDisk, MissOutsideRadius) {
  float t;
  EXPECT_FALSE(intersect_disk(ray({1.01f, 2, 0}, {0, -1, 0}), unit_disk, 0, inf, t));
  EXPECT_FALSE(intersect_disk(ray({0.75f, 2, 0.75f}, {0, -1, 0}), unit_disk, 0, inf, t));
}
TEST(IntersectDisk, AnnulusHole) {
  float t;
  EXPECT_FALSE(intersect_disk(ray({0.2f, 2, 0.2f}, {0, -1, 0}), annulus, 0, inf, t));
  EXPECT_FALSE(intersect_disk(ray({0.49f, 2, 0}, {0, -1, 0}), annulus, 0, inf, t));
  ASSERT_TRUE(intersect_disk(ray({0.51f, 2, 0}, {0, -1, 0}), annulus, 0, inf, t));
  EXPECT_FLOAT_EQ(t, 2.0f);
  EXPECT_FALSE(intersect_disk(ray({1.01f, 2, 0}, {0, -1, 0}), annulus, 0, inf, t));
}
TEST(IntersectDisk, BehindOriginIsNoHit) {
  float t;
  EXPECT_FALSE(intersect_disk(ray({0, 2, 0}, {0, 1, 0}), unit_disk, 0, inf, t));
  // leaving the disk's own surface: t = 0 <= t_min
  EXPECT_FALSE(intersect_disk(ray({0.5f, 0, 0}, {0, 1, 0}), unit_disk, 1e-4f, inf, t));
}
TEST(IntersectDisk, GrazingParallelRayMisses) {
  float t;
  EXPECT_FALSE(intersect_disk(ray({-2, 0, 0}, {1, 0, 0}), unit_disk, 0, inf, t));
  EXPECT_FALSE(intersect_disk(ray({-2, 1e-3f, 0}, {1, 0, 0}), unit_disk, 0, inf, t));
}
TEST(IntersectDisk, RespectsTMax) {
  float t;
  EXPECT_FALSE(intersect_disk(ray({0, 2, 0}, {0, -1, 0}), unit_disk, 0, 1.9f, t));
}

// ---- cylinder ---------------------------------------------------------------
TEST(IntersectCylinder, SideHitFromOutside) {
  for (bool capped : {false, true}) {
    float t;
    ASSERT_TRUE(intersect_cylinder(ray({5, 1, 0}, {-1, 0, 0}), cylinder(capped), 0, inf, t));
    EXPECT_FLOAT_EQ(t, 4.0f);
    // off-centre chord: x = sqrt(1 - 0.36) = 0.8
    ASSERT_TRUE(intersect_cylinder(ray({5, 0.5f, 0.6f}, {-1, 0, 0}), cylinder(capped), 0, inf, t));
    EXPECT_NEAR(t, 4.2f, 1e-6f);
  }
}
TEST(IntersectCylinder, MissBesideAndBeyondTheEnds) {
  for (bool capped : {false, true}) {
    float t;
    EXPECT_FALSE(intersect_cylinder(ray({5, 1, 1.01f}, {-1, 0, 0}), cylinder(capped), 0, inf, t));
    EXPECT_FALSE(intersect_cylinder(ray({5, 2.01f, 0}, {-1, 0, 0}), cylinder(capped), 0, inf, t));
    EXPECT_FALSE(intersect_cylinder(ray({5, -0.01f, 0}, {-1, 0, 0}), cylinder(capped), 0, inf, t));
    // parallel to the axis, outside
    EXPECT_FALSE(intersect_cylinder(ray({1.5f, 5, 0}, {0, -1, 0}), cylinder(capped), 0, inf, t));
  }
}
TEST(IntersectCylinder, FromInsideGivesExit) {
  float t;
  ASSERT_TRUE(intersect_cylinder(ray({0, 1, 0}, {1, 0, 0}), cylinder(false), 0, inf, t));
  EXPECT_FLOAT_EQ(t, 1.0f);
  // along the axis: the top cap when capped, nothing when not
  ASSERT_TRUE(intersect_cylinder(ray({0, 1.5f, 0}, {0, 1, 0}), cylinder(true), 0, inf, t));
  EXPECT_FLOAT_EQ(t, 0.5f);
  EXPECT_FALSE(intersect_cylinder(ray({0, 1.5f, 0}, {0, 1, 0}), cylinder(false), 0, inf, t));
}
TEST(IntersectCylinder, BehindOriginIsNoHit) {
  float t;
  EXPECT_FALSE(intersect_cylinder(ray({5, 1, 0}, {1, 0, 0}), cylinder(true), 0, inf, t));
  // leaving the side: the next hit is the far wall
  ASSERT_TRUE(intersect_cylinder(ray({1, 1, 0}, {-1, 0, 0}), cylinder(false), 1e-4f, inf, t));
  EXPECT_NEAR(t, 2.0f, 1e-6f);
}
TEST(IntersectCylinder, CapsOnAndOff) {
  float t;
  // straight down the inside: the top cap, or nothing
  ASSERT_TRUE(intersect_cylinder(ray({0.5f, 5, 0}, {0, -1, 0}), cylinder(true), 0, inf, t));
  EXPECT_FLOAT_EQ(t, 3.0f);
  EXPECT_FALSE(intersect_cylinder(ray({0.5f, 5, 0}, {0, -1, 0}), cylinder(false), 0, inf, t));
  // at 45 degrees from above the axis: top cap at y = 2, else the inner wall at x = 1, y = 1.5
  ASSERT_TRUE(intersect_cylinder(ray({0, 2.5f, 0}, {1, -1, 0}), cylinder(true), 0, inf, t));
  EXPECT_NEAR(t, 0.5f * std::sqrt(2.0f), 1e-6f);
  ASSERT_TRUE(intersect_cylinder(ray({0, 2.5f, 0}, {1, -1, 0}), cylinder(false), 0, inf, t));
  EXPECT_NEAR(t, std::sqrt(2.0f), 1e-6f);
  // from below through the bottom cap
  ASSERT_TRUE(intersect_cylinder(ray({0.2f, -1, 0.3f}, {0, 1, 0}), cylinder(true), 0, inf, t));
  EXPECT_FLOAT_EQ(t, 1.0f);
}
TEST(IntersectCylinder, GrazingTouchesAtTangent) {
  float t;
  ASSERT_TRUE(intersect_cylinder(ray({1, 1, 5}, {0, 0, -1}), cylinder(false), 0, inf, t));
  EXPECT_NEAR(t, 5.0f, 1e-3f);
  EXPECT_FALSE(intersect_cylinder(ray({1.001f, 1, 5}, {0, 0, -1}), cylinder(false), 0, inf, t));
  // skimming the top rim plane from outside misses; just below it hits the side
  EXPECT_FALSE(intersect_cylinder(ray({5, 2.001f, 0}, {-1, 0, 0}), cylinder(true), 0, inf, t));
  ASSERT_TRUE(intersect_cylinder(ray({5, 1.999f, 0}, {-1, 0, 0}), cylinder(true), 0, inf, t));
  EXPECT_FLOAT_EQ(t, 4.0f);
}
TEST(IntersectCylinder, FarOriginIsPrecise) {
  float t;
  ASSERT_TRUE(intersect_cylinder(ray({10000, 1, 0}, {-1, 0, 0}), {0.01f, 2, 0, 0}, 0, inf, t));
  EXPECT_NEAR(t, 9999.99f, 1e-2f);
}
TEST(IntersectCylinder, RespectsTMax) {
  float t;
  EXPECT_FALSE(intersect_cylinder(ray({5, 1, 0}, {-1, 0, 0}), cylinder(true), 0, 3.9f, t));
}

// ---- cone -------------------------------------------------------------------
TEST(IntersectCone, FullConeSideHit) {
  for (bool capped : {false, true}) {
    float t;
    // radius 1 - y / 2: 0.5 at y = 1
    ASSERT_TRUE(intersect_cone(ray({5, 1, 0}, {-1, 0, 0}), full_cone(capped), 0, inf, t));
    EXPECT_NEAR(t, 4.5f, 1e-5f);
  }
}
TEST(IntersectCone, MissBeyondApexBaseAndMirroredNappe) {
  for (bool capped : {false, true}) {
    float t;
    EXPECT_FALSE(intersect_cone(ray({5, 2.01f, 0}, {-1, 0, 0}), full_cone(capped), 0, inf, t));
    EXPECT_FALSE(intersect_cone(ray({5, 3, 0}, {-1, 0, 0}), full_cone(capped), 0, inf, t));
    EXPECT_FALSE(intersect_cone(ray({5, -0.5f, 0}, {-1, 0, 0}), full_cone(capped), 0, inf, t));
    EXPECT_FALSE(intersect_cone(ray({5, 1, 0.51f}, {-1, 0, 0}), full_cone(capped), 0, inf, t));
  }
}
TEST(IntersectCone, FromInsideGivesExit) {
  float t;
  ASSERT_TRUE(intersect_cone(ray({0, 0.5f, 0}, {1, 0, 0}), full_cone(false), 0, inf, t));
  EXPECT_NEAR(t, 0.75f, 1e-6f);
}
TEST(IntersectCone, BehindOriginIsNoHit) {
  float t;
  EXPECT_FALSE(intersect_cone(ray({5, 1, 0}, {1, 0, 0}), full_cone(true), 0, inf, t));
  ASSERT_TRUE(intersect_cone(ray({0.5f, 1, 0}, {-1, 0, 0}), full_cone(false), 1e-4f, inf, t));
  EXPECT_NEAR(t, 1.0f, 1e-5f); // not the side it leaves, the far one
}
TEST(IntersectCone, FullConeCapIsTheBaseOnly) {
  float t;
  // from below: the base cap, or the side seen from inside (radius 0.2 at y = 1.6)
  ASSERT_TRUE(intersect_cone(ray({0.2f, -3, 0}, {0, 1, 0}), full_cone(true), 0, inf, t));
  EXPECT_FLOAT_EQ(t, 3.0f);
  ASSERT_TRUE(intersect_cone(ray({0.2f, -3, 0}, {0, 1, 0}), full_cone(false), 0, inf, t));
  EXPECT_NEAR(t, 4.6f, 1e-5f);
  // from above: the side near the apex either way (radius 0.1 at y = 1.8)
  for (bool capped : {false, true}) {
    ASSERT_TRUE(intersect_cone(ray({0.1f, 5, 0}, {0, -1, 0}), full_cone(capped), 0, inf, t));
    EXPECT_NEAR(t, 3.2f, 1e-5f);
  }
}
TEST(IntersectCone, TruncatedConeHasTwoCaps) {
  float t;
  // radius 1 - y / 2 on y in [0, 1]: straight down at r = 0.2 only meets the caps
  ASSERT_TRUE(intersect_cone(ray({0.2f, 3, 0}, {0, -1, 0}), truncated_cone(true), 0, inf, t));
  EXPECT_FLOAT_EQ(t, 2.0f);
  ASSERT_TRUE(intersect_cone(ray({0.2f, -3, 0}, {0, 1, 0}), truncated_cone(true), 0, inf, t));
  EXPECT_FLOAT_EQ(t, 3.0f);
  EXPECT_FALSE(intersect_cone(ray({0.2f, 3, 0}, {0, -1, 0}), truncated_cone(false), 0, inf, t));
  // the side at y = 0.5, radius 0.75
  ASSERT_TRUE(intersect_cone(ray({5, 0.5f, 0}, {-1, 0, 0}), truncated_cone(false), 0, inf, t));
  EXPECT_NEAR(t, 4.25f, 1e-5f);
  // above the top plane: nothing
  EXPECT_FALSE(intersect_cone(ray({5, 1.01f, 0}, {-1, 0, 0}), truncated_cone(true), 0, inf, t));
}
TEST(IntersectCone, InvertedConeWidensUpward) {
  float t;
  ASSERT_TRUE(intersect_cone(ray({5, 0.5f, 0}, {-1, 0, 0}), inverted_cone(false), 0, inf, t));
  EXPECT_NEAR(t, 4.5f, 1e-5f);
  // a cap on top only (r0 = 0): from above the cap, from below the side
  ASSERT_TRUE(intersect_cone(ray({0.2f, 3, 0}, {0, -1, 0}), inverted_cone(true), 0, inf, t));
  EXPECT_FLOAT_EQ(t, 2.0f);
  ASSERT_TRUE(intersect_cone(ray({0.2f, -3, 0}, {0, 1, 0}), inverted_cone(true), 0, inf, t));
  EXPECT_NEAR(t, 3.2f, 1e-5f);
}
TEST(IntersectCone, RayParallelToTheSlant) {
  float t;
  // direction along the +x generator (1,0,0)-(0,2,0): a = 0, one root, on the -x side at y = 1.5
  vec3 d(-1, 2, 0);
  ASSERT_TRUE(intersect_cone(ray({0.5f, 0, 0}, d), full_cone(false), 0, inf, t));
  EXPECT_NEAR(t, 0.75f * glm::length(d), 1e-5f);
}
TEST(IntersectCone, GrazingTouchesAtTangent) {
  float t;
  // radius 0.5 at y = 1: tangent at x = 0.5
  ASSERT_TRUE(intersect_cone(ray({0.5f, 1, 5}, {0, 0, -1}), full_cone(false), 0, inf, t));
  EXPECT_NEAR(t, 5.0f, 1e-2f);
  EXPECT_FALSE(intersect_cone(ray({0.501f, 1, 5}, {0, 0, -1}), full_cone(false), 0, inf, t));
}
TEST(IntersectCone, FarOriginIsPrecise) {
  float t;
  ASSERT_TRUE(intersect_cone(ray({0, 1, 10000}, {0, 0, -1}), {0.02f, 2, 0, 0}, 0, inf, t));
  EXPECT_NEAR(t, 9999.99f, 1e-2f);
}
TEST(IntersectCone, EqualRadiiIsTheCylinder) {
  // a grid of rays from several directions, capped and not
  int compared = 0, agreed = 0;
  for (bool capped : {false, true}) {
    for (vec3 from :
         {vec3(3, 1, 0.5f), vec3(0.3f, 4, 0.2f), vec3(-2, -2, 1), vec3(0.2f, 1, 0.1f)}) {
      for (int i = 0; i < 64; ++i) {
        for (int j = 0; j < 64; ++j) {
          vec3 target(-1.2f + 2.4f * i / 63, -0.2f + 2.4f * j / 63, 0.3f * (i - j) / 63);
          Ray r = ray(from, target - from);
          float tc, tk;
          bool hc = intersect_cylinder(r, {1, 2, capped ? 1.0f : 0.0f, 0}, 0, inf, tc);
          bool hk = intersect_cone(r, {1, 2, 1, capped ? 1.0f : 0.0f}, 0, inf, tk);
          ++compared;
          if (hc == hk && (!hc || std::abs(tc - tk) <= 1e-4f * tc)) ++agreed;
        }
      }
    }
  }
  EXPECT_GE(agreed, compared - compared / 1000) << agreed << " of " << compared;
}
