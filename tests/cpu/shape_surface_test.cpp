// shape_surface_test.cpp — normals and UVs of every analytic shape
// (host/cpu/shape_surface.h): values at known points worked out by hand,
// normals unit and outward against independent analytic forms, the part
// selection of cylinders and cones, the box's unmirrored face orientation,
// and no NaN or out-of-range UV at the hits of many random rays.
#include <random>

#include <gtest/gtest.h>

#include "core/constants.h"
#include "cpu/intersect.h"
#include "cpu/intersect_quadrics.h"
#include "cpu/intersect_torus.h"
#include "cpu/shape_surface.h"
#include "shared/scene_layout.h"

using namespace vkray;
using namespace vkray::cpu;
using glm::vec2;
using glm::vec3;
using glm::vec4;

namespace {
constexpr float tol = 1e-5f;

struct Surface {
  vec3 normal;
  vec2 uv;
};
Surface surface(uint32_t type, vec4 p0, vec3 p, vec4 p1 = vec4(0), vec4 p2 = vec4(0)) {
  Surface s;
  shape_surface(type, p0, p1, p2, p, s.normal, s.uv);
  return s;
}

#define EXPECT_VEC3_NEAR(a, b)                                                                     \
  do {                                                                                             \
    vec3 a_ = (a);                                                                                 \
    vec3 b_ = (b);                                                                                 \
    EXPECT_NEAR(a_.x, b_.x, tol);                                                                  \
    EXPECT_NEAR(a_.y, b_.y, tol);                                                                  \
    EXPECT_NEAR(a_.z, b_.z, tol);                                                                  \
  } while (0)
#define EXPECT_SURFACE(s, n, u, v)                                                                 \
  do {                                                                                             \
    Surface s_ = (s);                                                                              \
    EXPECT_VEC3_NEAR(s_.normal, (n));                                                              \
    EXPECT_NEAR(s_.uv.x, (u), tol);                                                                \
    EXPECT_NEAR(s_.uv.y, (v), tol);                                                                \
  } while (0)
} // namespace

// ---- the angle about +y --------------------------------------------------------
TEST(ShapeSurface, AngleAboutYIsRightHandedFromX) {
  const float pi_2 = 0.5f * pi;
  EXPECT_NEAR(shape_angle_y({1, 0, 0}), 0, tol);
  EXPECT_NEAR(shape_angle_y({0, 5, -1}), pi_2, tol); // +x toward -z
  EXPECT_NEAR(shape_angle_y({-1, 0, 0}), pi, tol);
  EXPECT_NEAR(shape_angle_y({0, 0, 1}), 3 * pi_2, tol);
  EXPECT_EQ(shape_angle_y({0, 3, 0}), 0.0f); // on the axis
  for (float a = 0; a < two_pi; a += 0.1f) {
    float phi = shape_angle_y({std::cos(a), 0, -std::sin(a)});
    EXPECT_GE(phi, 0.0f);
    EXPECT_LT(phi, two_pi);
    EXPECT_NEAR(phi, a, 1e-4f);
  }
}

// ---- sphere ------------------------------------------------------------------------
TEST(ShapeSurface, SphereLatitudeLongitude) {
  vec4 s(1, 2, 3, 2);
  vec3 c(1, 2, 3);
  EXPECT_SURFACE(surface(SHAPE_SPHERE, s, c + vec3(2, 0, 0)), vec3(1, 0, 0), 0, 0.5f);
  EXPECT_SURFACE(surface(SHAPE_SPHERE, s, c + vec3(0, 0, -2)), vec3(0, 0, -1), 0.25f, 0.5f);
  EXPECT_SURFACE(surface(SHAPE_SPHERE, s, c + vec3(-2, 0, 0)), vec3(-1, 0, 0), 0.5f, 0.5f);
  EXPECT_SURFACE(surface(SHAPE_SPHERE, s, c + vec3(0, 0, 2)), vec3(0, 0, 1), 0.75f, 0.5f);
  EXPECT_SURFACE(surface(SHAPE_SPHERE, s, c + vec3(0, -2, 0)), vec3(0, -1, 0), 0, 0);
  EXPECT_SURFACE(surface(SHAPE_SPHERE, s, c + vec3(0, 2, 0)), vec3(0, 1, 0), 0, 1);
  float h = std::sqrt(2.0f);
  EXPECT_SURFACE(surface(SHAPE_SPHERE, s, c + vec3(h, h, 0)), vec3(h, h, 0) / 2.0f, 0, 0.75f);
}

// ---- box ----------------------------------------------------------------------------
TEST(ShapeSurface, BoxFaces) {
  vec4 lo(-1, -2, -3, 0), hi(1, 2, 3, 0);
  // l = (p - min) / (max - min) per axis
  EXPECT_SURFACE(surface(SHAPE_BOX, lo, {1, 1, -1.5f}, hi), vec3(1, 0, 0), 0.75f, 0.75f);
  EXPECT_SURFACE(surface(SHAPE_BOX, lo, {-1, 1, -1.5f}, hi), vec3(-1, 0, 0), 0.25f, 0.75f);
  EXPECT_SURFACE(surface(SHAPE_BOX, lo, {0.5f, 2, 1.5f}, hi), vec3(0, 1, 0), 0.75f, 0.25f);
  EXPECT_SURFACE(surface(SHAPE_BOX, lo, {0.5f, -2, 1.5f}, hi), vec3(0, -1, 0), 0.75f, 0.75f);
  EXPECT_SURFACE(surface(SHAPE_BOX, lo, {0.5f, -1, 3}, hi), vec3(0, 0, 1), 0.75f, 0.25f);
  EXPECT_SURFACE(surface(SHAPE_BOX, lo, {0.5f, -1, -3}, hi), vec3(0, 0, -1), 0.25f, 0.25f);
  EXPECT_SURFACE(surface(SHAPE_BOX, lo, {-1, -2, -3}, hi), vec3(-1, 0, 0), 0, 0); // a corner
}
TEST(ShapeSurface, BoxFacesAreNotMirroredFromOutside) {
  // seen from outside along -n, with up +y on the side faces (-z on top, +z
  // below), u grows to the right and v grows up
  vec4 lo(0, 0, 0, 0), hi(2, 3, 4, 0);
  vec3 centre(1, 1.5f, 2), half(1, 1.5f, 2);
  for (vec3 n : {vec3(1, 0, 0), vec3(-1, 0, 0), vec3(0, 1, 0), vec3(0, -1, 0), vec3(0, 0, 1),
                 vec3(0, 0, -1)}) {
    vec3 up = n.y > 0 ? vec3(0, 0, -1) : n.y < 0 ? vec3(0, 0, 1) : vec3(0, 1, 0);
    vec3 right = glm::cross(-n, up);
    vec3 p = centre + n * half;
    Surface s = surface(SHAPE_BOX, lo, p, hi);
    Surface r = surface(SHAPE_BOX, lo, p + 0.1f * right, hi);
    Surface u = surface(SHAPE_BOX, lo, p + 0.1f * up, hi);
    EXPECT_VEC3_NEAR(s.normal, n);
    EXPECT_NEAR(s.uv.x, 0.5f, tol);
    EXPECT_NEAR(s.uv.y, 0.5f, tol);
    EXPECT_GT(r.uv.x, s.uv.x) << n.x << n.y << n.z;
    EXPECT_NEAR(r.uv.y, s.uv.y, tol);
    EXPECT_GT(u.uv.y, s.uv.y) << n.x << n.y << n.z;
    EXPECT_NEAR(u.uv.x, s.uv.x, tol);
  }
}

// ---- quad ------------------------------------------------------------------------------
TEST(ShapeSurface, QuadBilinear) {
  vec4 corner(1, 0, 0, 0), eu(2, 0, 0, 0), ev(1, 1, 0, 0); // sheared
  EXPECT_SURFACE(surface(SHAPE_QUAD, corner, {2, 0.5f, 0}, eu, ev), vec3(0, 0, 1), 0.25f, 0.5f);
  EXPECT_SURFACE(surface(SHAPE_QUAD, corner, {1, 0, 0}, eu, ev), vec3(0, 0, 1), 0, 0);
  EXPECT_SURFACE(surface(SHAPE_QUAD, corner, {4, 1, 0}, eu, ev), vec3(0, 0, 1), 1, 1);
  // the normal follows edge_u x edge_v: swapping the edges flips it
  EXPECT_SURFACE(surface(SHAPE_QUAD, corner, {2, 0.5f, 0}, ev, eu), vec3(0, 0, -1), 0.5f, 0.25f);
}

// ---- disk ------------------------------------------------------------------------------
TEST(ShapeSurface, DiskAndAnnulus) {
  vec4 annulus(2, 0.5f, 0, 0);
  EXPECT_SURFACE(surface(SHAPE_DISK, annulus, {1.25f, 0, 0}), vec3(0, 1, 0), 0, 0.5f);
  EXPECT_SURFACE(surface(SHAPE_DISK, annulus, {0, 0, -2}), vec3(0, 1, 0), 0.25f, 1);
  EXPECT_SURFACE(surface(SHAPE_DISK, annulus, {-0.5f, 0, 0}), vec3(0, 1, 0), 0.5f, 0);
  EXPECT_SURFACE(surface(SHAPE_DISK, {1, 0, 0, 0}, {0, 0, 0}), vec3(0, 1, 0), 0, 0);
  EXPECT_SURFACE(surface(SHAPE_DISK, {1, 0, 0, 0}, {0, 0, 0.5f}), vec3(0, 1, 0), 0.75f, 0.5f);
}

// ---- cylinder ---------------------------------------------------------------------------
TEST(ShapeSurface, CylinderSideAndCaps) {
  vec4 capped(1, 2, 1, 0), open(1, 2, 0, 0);
  EXPECT_SURFACE(surface(SHAPE_CYLINDER, capped, {1, 0.5f, 0}), vec3(1, 0, 0), 0, 0.25f);
  EXPECT_SURFACE(surface(SHAPE_CYLINDER, capped, {0, 1, 1}), vec3(0, 0, 1), 0.75f, 0.5f);
  EXPECT_SURFACE(surface(SHAPE_CYLINDER, capped, {0.5f, 2, 0}), vec3(0, 1, 0), 0, 0.5f);
  EXPECT_SURFACE(surface(SHAPE_CYLINDER, capped, {0, 0, -0.5f}), vec3(0, -1, 0), 0.25f, 0.5f);
  // near the rim the nearest part wins; without caps it is always the side
  vec3 near_rim(0.999f, 1.9995f, 0);
  EXPECT_SURFACE(surface(SHAPE_CYLINDER, capped, near_rim), vec3(0, 1, 0), 0, 0.999f);
  EXPECT_SURFACE(surface(SHAPE_CYLINDER, open, near_rim), vec3(1, 0, 0), 0, 0.99975f);
  // on the rim itself the tie goes to the side
  EXPECT_SURFACE(surface(SHAPE_CYLINDER, capped, {1, 2, 0}), vec3(1, 0, 0), 0, 1);
  EXPECT_SURFACE(surface(SHAPE_CYLINDER, capped, {0, 0, 1}), vec3(0, 0, 1), 0.75f, 0);
}

// ---- cone ------------------------------------------------------------------------------
TEST(ShapeSurface, FullCone) {
  vec4 cone(1, 2, 0, 1); // radius 1 - y / 2, apex (0, 2, 0)
  float s5 = 1 / std::sqrt(5.0f);
  EXPECT_SURFACE(surface(SHAPE_CONE, cone, {0.5f, 1, 0}), vec3(2 * s5, s5, 0), 0, 0.5f);
  EXPECT_SURFACE(surface(SHAPE_CONE, cone, {0, 1, -0.5f}), vec3(0, s5, -2 * s5), 0.25f, 0.5f);
  EXPECT_SURFACE(surface(SHAPE_CONE, cone, {0.3f, 0, 0}), vec3(0, -1, 0), 0, 0.3f);
  // near the apex there is no top cap: the side, with a finite unit normal at the apex
  Surface apex = surface(SHAPE_CONE, cone, {0, 2, 0});
  EXPECT_NEAR(glm::length(apex.normal), 1, tol);
  EXPECT_GT(apex.normal.y, 0);
  EXPECT_NEAR(apex.uv.y, 1, tol);
}
TEST(ShapeSurface, TruncatedAndInvertedCones) {
  vec4 truncated(1, 1, 0.5f, 1); // radius 1 - y / 2 on [0, 1]
  EXPECT_SURFACE(surface(SHAPE_CONE, truncated, {0.2f, 1, 0}), vec3(0, 1, 0), 0, 0.4f);
  EXPECT_SURFACE(surface(SHAPE_CONE, truncated, {0, 0, 0.6f}), vec3(0, -1, 0), 0.75f, 0.6f);
  float s5 = 1 / std::sqrt(5.0f);
  EXPECT_SURFACE(surface(SHAPE_CONE, truncated, {-0.75f, 0.5f, 0}), vec3(-2 * s5, s5, 0), 0.5f,
                 0.5f);
  vec4 inverted(0, 1, 1, 1); // radius y: a funnel, apex at the origin
  float h = 1 / std::sqrt(2.0f);
  EXPECT_SURFACE(surface(SHAPE_CONE, inverted, {0.5f, 0.5f, 0}), vec3(h, -h, 0), 0, 0.5f);
  EXPECT_SURFACE(surface(SHAPE_CONE, inverted, {0, 1, 0.5f}), vec3(0, 1, 0), 0.75f, 0.5f);
}

// ---- torus ------------------------------------------------------------------------------
TEST(ShapeSurface, TorusAngles) {
  vec4 ring(1, 0.25f, 0, 0);
  EXPECT_SURFACE(surface(SHAPE_TORUS, ring, {1.25f, 0, 0}), vec3(1, 0, 0), 0, 0);
  EXPECT_SURFACE(surface(SHAPE_TORUS, ring, {1, 0.25f, 0}), vec3(0, 1, 0), 0, 0.25f);
  EXPECT_SURFACE(surface(SHAPE_TORUS, ring, {0.75f, 0, 0}), vec3(-1, 0, 0), 0, 0.5f);
  EXPECT_SURFACE(surface(SHAPE_TORUS, ring, {1, -0.25f, 0}), vec3(0, -1, 0), 0, 0.75f);
  EXPECT_SURFACE(surface(SHAPE_TORUS, ring, {0, 0, -1.25f}), vec3(0, 0, -1), 0.25f, 0);
  EXPECT_SURFACE(surface(SHAPE_TORUS, ring, {0, 0, 0.75f}), vec3(0, 0, -1), 0.75f, 0.5f);
}

// ---- unit and outward, against independent analytic normals ------------------------------
TEST(ShapeSurface, NormalsAreUnitAndOutward) {
  for (int i = 0; i < 32; ++i) {
    for (int j = 0; j <= 16; ++j) {
      float phi = two_pi * i / 32, a = float(j) / 16; // a: a fraction along the second parameter
      vec3 radial(std::cos(phi), 0, -std::sin(phi));
      // sphere: along the direction from the centre
      vec3 dir = std::sin(pi * a) * radial + vec3(0, -std::cos(pi * a), 0);
      Surface s = surface(SHAPE_SPHERE, {1, -2, 0.5f, 3}, vec3(1, -2, 0.5f) + 3.0f * dir);
      EXPECT_VEC3_NEAR(s.normal, dir);
      // cylinder side (uncapped): radial
      s = surface(SHAPE_CYLINDER, {0.5f, 2, 0, 0}, 0.5f * radial + vec3(0, 2 * a, 0));
      EXPECT_VEC3_NEAR(s.normal, radial);
      // cone side: perpendicular to the slant (r1 - r0, height) in the (radial, y) plane
      for (vec4 cone : {vec4(1, 2, 0, 0), vec4(0.3f, 1, 1.5f, 0), vec4(2, 0.5f, 1, 0)}) {
        float y = cone.y * a, radius = cone.x + (cone.z - cone.x) * a;
        if (radius == 0) continue;
        vec3 n = glm::normalize(cone.y * radial + vec3(0, cone.x - cone.z, 0));
        EXPECT_VEC3_NEAR(surface(SHAPE_CONE, cone, radius * radial + vec3(0, y, 0)).normal, n);
      }
      // torus: from the tube's centre circle
      float theta = two_pi * a;
      vec3 n = std::cos(theta) * radial + vec3(0, std::sin(theta), 0);
      s = surface(SHAPE_TORUS, {2, 0.5f, 0, 0}, 2.0f * radial + 0.5f * n);
      EXPECT_VEC3_NEAR(s.normal, n);
      EXPECT_NEAR(s.uv.x, phi / two_pi, tol);
      if (j < 16) {
        EXPECT_NEAR(s.uv.y, a, tol); // (theta = 2 pi wraps to 0)
      }
    }
  }
}

// ---- at the hits of random rays: finite, unit, UV in range --------------------------------
TEST(ShapeSurface, FiniteAtRandomHits) {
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
  };
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> uni(-1, 1);
  for (const Shape& shape : shapes) {
    int hits = 0;
    for (int i = 0; i < 20000; ++i) {
      vec3 o = 4.0f * vec3(uni(rng), uni(rng), uni(rng));
      vec3 target = 1.2f * vec3(uni(rng), uni(rng) + 0.5f, uni(rng));
      Ray r{o, glm::normalize(target - o)};
      float t = 0;
      bool hit = false;
      switch (shape.type) {
      case SHAPE_SPHERE: hit = intersect_sphere(r, shape.p0, 0, 1e30f, t); break;
      case SHAPE_BOX: hit = intersect_box(r, vec3(shape.p0), vec3(shape.p1), 0, 1e30f, t); break;
      case SHAPE_QUAD:
        hit = intersect_quad(r, vec3(shape.p0), vec3(shape.p1), vec3(shape.p2), 0, 1e30f, t);
        break;
      case SHAPE_DISK: hit = intersect_disk(r, shape.p0, 0, 1e30f, t); break;
      case SHAPE_CYLINDER: hit = intersect_cylinder(r, shape.p0, 0, 1e30f, t); break;
      case SHAPE_CONE: hit = intersect_cone(r, shape.p0, 0, 1e30f, t); break;
      case SHAPE_TORUS: hit = intersect_torus(r, shape.p0, 0, 1e30f, t); break;
      }
      if (!hit) continue;
      ++hits;
      Surface s = surface(shape.type, shape.p0, ray_at(r, t), shape.p1, shape.p2);
      ASSERT_NEAR(glm::length(s.normal), 1, 1e-5f) << "type " << shape.type;
      ASSERT_GE(s.uv.x, -1e-5f) << "type " << shape.type;
      ASSERT_LE(s.uv.x, 1 + 1e-5f) << "type " << shape.type;
      ASSERT_GE(s.uv.y, -1e-4f) << "type " << shape.type;
      ASSERT_LE(s.uv.y, 1 + 1e-4f) << "type " << shape.type;
    }
    EXPECT_GT(hits, 1000) << "type " << shape.type;
  }
}

TEST(ShapeSurface, UnknownTypeGivesUpAndZero) {
  EXPECT_SURFACE(surface(99u, {1, 1, 1, 1}, {1, 2, 3}), vec3(0, 1, 0), 0, 0);
}
