// fast_math_test.cpp — the polynomial inverse trigonometric functions of
// host/core/fast_math.h (Abramowitz and Stegun 4.4.49 and 4.4.46) against the
// C library in double precision: the largest error over a grid of each
// domain is bounded, and the exact points (axes, +-1, (0, 0)) are exact.
// tests/gpu/fast_math_test.cpp holds the GLSL twin to the same bounds.
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "core/constants.h"
#include "core/fast_math.h"
#include "cpu/fast_math_grid.h"

using namespace vkray::cpu;
using vkray::test::FastMathBounds;

namespace {

/// The largest |f(x) - g(x)| over xs.
template <typename F, typename G>
double max_error_1d(const std::vector<float>& xs, F f, G g, float* worst = nullptr) {
  double e = 0;
  for (float x : xs) {
    double d = std::abs(double(f(x)) - g(double(x)));
    if (d > e) {
      e = d;
      if (worst) *worst = x;
    }
  }
  return e;
}

} // namespace

TEST(FastMath, Atan2WithinItsBoundOverAGrid) {
  double e = 0;
  float wy = 0, wx = 0;
  for (auto [y, x] : vkray::test::fast_math_atan2_grid()) {
    double d = std::abs(double(fast_atan2(y, x)) - std::atan2(double(y), double(x)));
    if (d > e) e = d, wy = y, wx = x;
  }
  std::printf("fast_atan2: max |error| %.3g at (%g, %g)\n", e, wy, wx);
  EXPECT_LE(e, FastMathBounds::atan2);
}

TEST(FastMath, AtanWithinItsBoundOverAGrid) {
  float worst = 0;
  double unit = max_error_1d(vkray::test::fast_math_grid(0, 1, 100001), fast_atan_unit,
                             [](double x) { return std::atan(x); }, &worst);
  std::printf("fast_atan_unit: max |error| %.3g at %g\n", unit, worst);
  EXPECT_LE(unit, FastMathBounds::atan_unit);
  double any = max_error_1d(vkray::test::fast_math_atan_grid(), fast_atan,
                            [](double x) { return std::atan(x); }, &worst);
  std::printf("fast_atan: max |error| %.3g at %g\n", any, worst);
  EXPECT_LE(any, FastMathBounds::atan);
}

TEST(FastMath, AsinAndAcosWithinTheirBoundsOverAGrid) {
  std::vector<float> xs = vkray::test::fast_math_grid(-1, 1, 200001);
  float worst = 0;
  double s = max_error_1d(xs, fast_asin, [](double x) { return std::asin(x); }, &worst);
  std::printf("fast_asin: max |error| %.3g at %g\n", s, worst);
  EXPECT_LE(s, FastMathBounds::asin);
  double c = max_error_1d(xs, fast_acos, [](double x) { return std::acos(x); }, &worst);
  std::printf("fast_acos: max |error| %.3g at %g\n", c, worst);
  EXPECT_LE(c, FastMathBounds::acos);
}

TEST(FastMath, ExactPointsAndSymmetries) {
  EXPECT_EQ(fast_atan2(0, 0), 0.0f);
  EXPECT_EQ(fast_atan2(0, 1), 0.0f);
  EXPECT_EQ(fast_atan2(0, -1), pi);
  EXPECT_EQ(fast_atan2(1, 0), half_pi);
  EXPECT_EQ(fast_atan2(-1, 0), -half_pi);
  EXPECT_EQ(fast_atan(0), 0.0f);
  EXPECT_EQ(fast_atan(INFINITY), half_pi);
  EXPECT_EQ(fast_asin(1), half_pi);
  EXPECT_EQ(fast_asin(-1), -half_pi);
  EXPECT_EQ(fast_asin(2), half_pi); // clamped
  EXPECT_EQ(fast_acos(1), 0.0f);
  EXPECT_EQ(fast_acos(-1), pi);
  for (float x : {0.1f, 0.5f, 0.9f, 3.0f, 40.0f}) {
    EXPECT_EQ(fast_atan(-x), -fast_atan(x)) << x;
    EXPECT_EQ(fast_atan2(-x, 1), -fast_atan2(x, 1)) << x;
    if (x <= 1) {
      EXPECT_EQ(fast_asin(-x), -fast_asin(x)) << x;
    }
  }
}
