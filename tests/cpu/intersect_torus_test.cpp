// intersect_torus_test.cpp — the torus (host/cpu/intersect_torus.h): hit,
// miss, from inside the tube and the hole, behind the origin, grazing, and
// "no speckles": dense grids of rays from several directions, rays from
// inside the tube and rays skimming the surface, each compared with an
// independent double-precision reference (sphere tracing the torus's exact
// distance function, which never steps through the surface).
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "cpu/intersect_torus.h"

using namespace vkray::cpu;
using glm::dvec3;
using glm::vec3;
using glm::vec4;

namespace {
Ray ray(vec3 o, vec3 d) { return {o, glm::normalize(d)}; }
constexpr float inf = 1e30f;
const vec4 ring{1, 0.25f, 0, 0};

// ---- double-precision reference ----------------------------------------------

/// Signed distance to the torus (R, r): exact, so |sdf| never exceeds the
/// distance to the surface and sphere tracing cannot step through it.
double torus_sdf(dvec3 p, double major, double minor) {
  double q = std::sqrt(p.x * p.x + p.z * p.z) - major;
  return std::sqrt(q * q + p.y * p.y) - minor;
}

struct Reference {
  bool hit = false;
  double t = 0;
};

/// The first surface crossing for t > 0 by sphere tracing in double (Hart,
/// "Sphere Tracing", The Visual Computer 12(10), 1996), inside a sphere around
/// the torus (R + 2 r, so that the march never starts on the surface); from
/// inside the tube it marches on |sdf| to the exit. A ray is a hit once within
/// 1e-12 (R + r) of the surface.
Reference torus_reference(dvec3 o, dvec3 d, double major, double minor) {
  double bound = major + 2 * minor;
  double b = glm::dot(o, d);
  double disc = b * b - (glm::dot(o, o) - bound * bound);
  if (disc < 0) return {};
  double t_exit = -b + std::sqrt(disc);
  if (t_exit <= 0) return {};
  double t = std::max(0.0, -b - std::sqrt(disc));
  double side = torus_sdf(o + t * d, major, minor) < 0 ? -1 : 1;
  double eps = 1e-12 * (major + minor);
  for (long i = 0; i < 100000000 && t <= t_exit; ++i) {
    double s = side * torus_sdf(o + t * d, major, minor);
    if (s < eps) return {true, t};
    t += s;
  }
  return {};
}

/// Tally of float against double.
struct Agreement {
  long rays = 0, hits = 0;
  long raw_agree = 0;   ///< identical hit/miss and t within tolerance
  long exempt = 0;      ///< disagreements within `band` of a silhouette
  double max_rel_t = 0; ///< of agreeing hits: |t - t_ref| / max(t_ref, 1e-3 (R + r))
  double fraction() const { return double(raw_agree + exempt) / double(rays); }
};

/// Compares one ray; a disagreement is exempt when the reference itself
/// changes (hit/miss, or t by more than the tolerance) as the minor radius
/// moves by +-band: the ray is then within `band` of a silhouette.
void compare(Agreement& a, dvec3 o, dvec3 d, double major, double minor, double band) {
  Ray r{vec3(o), vec3(d)};
  float t = 0;
  bool hit = intersect_torus(r, vec4(float(major), float(minor), 0, 0), 0, inf, t);
  // the float ray as given to the float code, so input rounding is not counted
  dvec3 of(r.origin), df(r.direction);
  Reference ref = torus_reference(of, df, major, minor);
  ++a.rays;
  if (ref.hit) ++a.hits;
  auto close = [&](double t0, double t1) {
    return std::abs(t0 - t1) <= 1e-3 * std::max(t1, 1e-3 * (major + minor));
  };
  if (hit == ref.hit && (!hit || close(t, ref.t))) {
    ++a.raw_agree;
    if (hit)
      a.max_rel_t =
          std::max(a.max_rel_t, std::abs(t - ref.t) / std::max(ref.t, 1e-3 * (major + minor)));
    return;
  }
  Reference thin = torus_reference(of, df, major, minor - band);
  Reference fat = torus_reference(of, df, major, minor + band);
  if (thin.hit != fat.hit || (thin.hit && !close(thin.t, fat.t))) ++a.exempt;
}

/// An orthographic grid of n x n rays along `dir` covering the torus.
void ortho_grid(Agreement& a, dvec3 dir, int n, double major, double minor, double band) {
  dvec3 d = glm::normalize(dir);
  dvec3 up = std::abs(d.y) > 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0);
  dvec3 u = glm::normalize(glm::cross(up, d)), v = glm::cross(d, u);
  double extent = 1.05 * (major + minor), distance = 4 * (major + minor);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double s = extent * (2 * (i + 0.5) / n - 1), w = extent * (2 * (j + 0.5) / n - 1);
      compare(a, -distance * d + s * u + w * v, d, major, minor, band);
    }
}

/// A pinhole camera of n x n rays from `eye` toward the centre, 50 degrees wide.
void camera_grid(Agreement& a, dvec3 eye, int n, double major, double minor, double band) {
  dvec3 f = glm::normalize(-eye);
  dvec3 u = glm::normalize(glm::cross(dvec3(0, 1, 0), f)), v = glm::cross(f, u);
  double half = std::tan(25.0 * 3.141592653589793 / 180);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double s = half * (2 * (i + 0.5) / n - 1), w = half * (2 * (j + 0.5) / n - 1);
      compare(a, eye, glm::normalize(f + s * u + w * v), major, minor, band);
    }
}

/// A point on the torus surface at angles (phi about +y, theta about the tube).
dvec3 torus_point(double phi, double theta, double major, double minor, dvec3* normal) {
  dvec3 radial(std::cos(phi), 0, -std::sin(phi));
  dvec3 n = std::cos(theta) * radial + dvec3(0, std::sin(theta), 0);
  if (normal) *normal = n;
  return major * radial + minor * n;
}

void print(const char* name, const Agreement& a) {
  std::printf("[ torus    ] %-34s rays %7ld hits %7ld raw %.6f with exemptions %.6f "
              "(exempt %ld) max t err %.2e\n",
              name, a.rays, a.hits, double(a.raw_agree) / double(a.rays), a.fraction(), a.exempt,
              a.max_rel_t);
}
} // namespace

// ---- hand-worked cases ---------------------------------------------------------
TEST(IntersectTorus, HitFromOutside) {
  float t;
  // along -z through the tube's centre circle at x = 1: hit at z = 0.75
  ASSERT_TRUE(intersect_torus(ray({1, 0, 5}, {0, 0, -1}), ring, 0, inf, t));
  EXPECT_NEAR(t, 4.25f, 1e-5f);
  // along -x in the plane of the ring: the outer equator at x = 1.25
  ASSERT_TRUE(intersect_torus(ray({5, 0, 0}, {-1, 0, 0}), ring, 0, inf, t));
  EXPECT_NEAR(t, 3.75f, 1e-5f);
  // straight down onto the top of the tube
  ASSERT_TRUE(intersect_torus(ray({0, 5, -1}, {0, -1, 0}), ring, 0, inf, t));
  EXPECT_NEAR(t, 4.75f, 1e-5f);
}
TEST(IntersectTorus, MissThroughTheHoleAndBeside) {
  float t;
  EXPECT_FALSE(intersect_torus(ray({0, 5, 0}, {0, -1, 0}), ring, 0, inf, t));
  EXPECT_FALSE(intersect_torus(ray({0.6f, 5, 0.3f}, {0, -1, 0}), ring, 0, inf, t));
  EXPECT_FALSE(intersect_torus(ray({5, 0.3f, 0}, {-1, 0, 0}), ring, 0, inf, t));
  EXPECT_FALSE(intersect_torus(ray({5, 0, 1.3f}, {-1, 0, 0}), ring, 0, inf, t));
}
TEST(IntersectTorus, FromInsideTheTubeAndTheHole) {
  float t;
  ASSERT_TRUE(intersect_torus(ray({1, 0, 0}, {1, 0, 0}), ring, 0, inf, t));
  EXPECT_NEAR(t, 0.25f, 1e-6f);
  ASSERT_TRUE(intersect_torus(ray({1, 0, 0}, {0, 1, 0}), ring, 0, inf, t));
  EXPECT_NEAR(t, 0.25f, 1e-6f);
  ASSERT_TRUE(intersect_torus(ray({0, 0, 0}, {1, 0, 0}), ring, 0, inf, t));
  EXPECT_NEAR(t, 0.75f, 1e-6f);
}
TEST(IntersectTorus, LaterRootsPastTMin) {
  float t;
  // along -x: x = 1.25, 0.75, -0.75, -1.25 at t = 3.75, 4.25, 5.75, 6.25
  const float expected[] = {3.75f, 4.25f, 5.75f, 6.25f};
  float t_min = 0;
  for (float e : expected) {
    ASSERT_TRUE(intersect_torus(ray({5, 0, 0}, {-1, 0, 0}), ring, t_min, inf, t));
    EXPECT_NEAR(t, e, 1e-5f);
    t_min = t + 1e-3f;
  }
  EXPECT_FALSE(intersect_torus(ray({5, 0, 0}, {-1, 0, 0}), ring, t_min, inf, t));
}
TEST(IntersectTorus, BehindOriginIsNoHit) {
  float t;
  EXPECT_FALSE(intersect_torus(ray({5, 0, 0}, {1, 0, 0}), ring, 0, inf, t));
  // leaving the outer equator outward: nothing beyond t_min
  EXPECT_FALSE(intersect_torus(ray({1.25f, 0, 0}, {1, 0, 0}), ring, 1e-4f, inf, t));
  // leaving it inward: the inner equator, 0.5 on
  ASSERT_TRUE(intersect_torus(ray({1.25f, 0, 0}, {-1, 0, 0}), ring, 1e-4f, inf, t));
  EXPECT_NEAR(t, 0.5f, 1e-5f);
}
TEST(IntersectTorus, RespectsTMax) {
  float t;
  EXPECT_FALSE(intersect_torus(ray({5, 0, 0}, {-1, 0, 0}), ring, 0, 3.7f, t));
}
TEST(IntersectTorus, GrazingSilhouettes) {
  float t;
  // top of the tube (y = 0.25), outer rim (x = 1.25), inner rim (x = 0.75)
  EXPECT_TRUE(intersect_torus(ray({1, 0.2499f, 5}, {0, 0, -1}), ring, 0, inf, t));
  EXPECT_FALSE(intersect_torus(ray({1, 0.2501f, 5}, {0, 0, -1}), ring, 0, inf, t));
  EXPECT_TRUE(intersect_torus(ray({1.2499f, 5, 0}, {0, -1, 0}), ring, 0, inf, t));
  EXPECT_FALSE(intersect_torus(ray({1.2501f, 5, 0}, {0, -1, 0}), ring, 0, inf, t));
  EXPECT_TRUE(intersect_torus(ray({0.7501f, 5, 0}, {0, -1, 0}), ring, 0, inf, t));
  EXPECT_FALSE(intersect_torus(ray({0.7499f, 5, 0}, {0, -1, 0}), ring, 0, inf, t));
  // from inside the hole, 1 degree off tangent to its wall (the inner equator),
  // which magnifies the surface's float rounding some 60 times in t
  double x = 0.7499f;
  ASSERT_TRUE(intersect_torus(ray({0.7499f, 0, 0}, {0, 0, 1}), ring, 0, inf, t));
  EXPECT_NEAR(t, std::sqrt(0.75 * 0.75 - x * x), 2e-5);
  // in the ring's plane the ray meets the outer equator, where |p| = R + r, first
  ASSERT_TRUE(intersect_torus(ray({0.7499f, 0, -5}, {0, 0, 1}), ring, 0, inf, t));
  EXPECT_NEAR(t, 5 - std::sqrt(1.25 * 1.25 - 0.7499 * 0.7499), 1e-5f);
}
TEST(IntersectTorus, FarOriginIsPrecise) {
  float t;
  ASSERT_TRUE(intersect_torus(ray({1, 0, 1000}, {0, 0, -1}), ring, 0, inf, t));
  EXPECT_NEAR(t, 999.25f, 1e-2f);
  ASSERT_TRUE(intersect_torus(ray({1000, 0, 0}, {-1, 0, 0}), {1, 0.01f, 0, 0}, 0, inf, t));
  EXPECT_NEAR(t, 998.99f, 1e-2f);
  // tangent to the centre circle, inside a thin tube for |z| < sqrt(1.01^2 - 1)
  ASSERT_TRUE(intersect_torus(ray({1, 0, 1000}, {0, 0, -1}), {1, 0.01f, 0, 0}, 0, inf, t));
  EXPECT_NEAR(t, 1000 - std::sqrt(1.01 * 1.01 - 1), 1e-2f);
}

// ---- no speckles ------------------------------------------------------------------
// Per torus: orthographic n x n grids from the top, the side (in the ring's
// plane: the inner tube seen edge-on) and two oblique directions, an n x n
// pinhole view, n x n rays from random points inside the tube in random
// directions, and n x n rays skimming the surface (tangent at a random point,
// offset along the normal by up to 1% of r); n = 512 for the main torus, 256
// for a thin, a fat and a large one. >= 99.99% must agree with the reference,
// where a disagreement within 1e-5 (R + r) of a silhouette is exempt.
TEST(IntersectTorus, NoSpeckles) {
  struct Torus {
    double major, minor;
    int n;
  };
  for (Torus tor :
       {Torus{1, 0.25, 512}, Torus{1, 0.05, 256}, Torus{1, 0.8, 256}, Torus{40, 10, 256}}) {
    double R = tor.major, r = tor.minor, B = R + r, band = 1e-5 * B;
    const int n = tor.n;
    Agreement views, inside, skim;
    ortho_grid(views, {0, -1, 0}, n, R, r, band);
    ortho_grid(views, {0, 0, -1}, n, R, r, band);
    ortho_grid(views, {0.3, -0.5, -0.8}, n, R, r, band);
    ortho_grid(views, {-0.7, -0.15, 0.5}, n, R, r, band);
    camera_grid(views, dvec3(0.5, 1.2, 2.5) * B, n, R, r, band);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uni(0, 1);
    auto random_dir = [&] {
      double z = 2 * uni(rng) - 1, a = 2 * 3.141592653589793 * uni(rng), s = std::sqrt(1 - z * z);
      return dvec3(s * std::cos(a), z, s * std::sin(a));
    };
    for (int i = 0; i < n * n; ++i) {
      double phi = 2 * 3.141592653589793 * uni(rng), theta = 2 * 3.141592653589793 * uni(rng);
      double depth = r * std::sqrt(uni(rng)) * 0.999;
      dvec3 o = torus_point(phi, theta, R, depth, nullptr);
      compare(inside, o, random_dir(), R, r, band);
    }
    for (int i = 0; i < n * n; ++i) {
      dvec3 normal;
      dvec3 p = torus_point(2 * 3.141592653589793 * uni(rng), 2 * 3.141592653589793 * uni(rng), R,
                            r, &normal);
      dvec3 tangent = glm::normalize(glm::cross(normal, random_dir()));
      dvec3 o = p + 0.01 * r * (2 * uni(rng) - 1) * normal - 3 * B * tangent;
      compare(skim, o, tangent, R, r, band);
    }
    char name[64];
    std::snprintf(name, sizeof name, "R %g r %g views", R, r);
    print(name, views);
    std::snprintf(name, sizeof name, "R %g r %g inside the tube", R, r);
    print(name, inside);
    std::snprintf(name, sizeof name, "R %g r %g skimming", R, r);
    print(name, skim);
    EXPECT_GE(views.fraction(), 0.9999) << "R " << R << " r " << r;
    EXPECT_GE(inside.fraction(), 0.9999) << "R " << R << " r " << r;
    EXPECT_GE(skim.fraction(), 0.9999) << "R " << R << " r " << r;
    EXPECT_EQ(inside.hits, inside.rays); // every ray leaves the tube
  }
}
