// fast_math_grid.h — the arguments on which tests/cpu/fast_math_test.cpp and
// tests/gpu/fast_math_test.cpp check the polynomials of host/core/fast_math.h,
// and the error bounds both sides are held to (absolute, in radians, against
// the C library in double precision; float rounding of the argument and of
// pi / 2 and pi, not the polynomials' 2e-8, sets them).
#pragma once

#include <cmath>
#include <utility>
#include <vector>

namespace vkray::test {

struct FastMathBounds {
  static constexpr double atan_unit = 1.5e-7; ///< fast_atan_unit on [0, 1]
  static constexpr double atan = 2.5e-7;      ///< fast_atan on [-1e4, 1e4]
  static constexpr double atan2 = 4e-7;       ///< fast_atan2 on the grid below
  static constexpr double asin = 3.5e-7;      ///< fast_asin on [-1, 1]
  static constexpr double acos = 5e-7;        ///< fast_acos on [-1, 1]
};

/// n evenly spaced floats from a to b, both included.
inline std::vector<float> fast_math_grid(float a, float b, int n) {
  std::vector<float> xs;
  for (int i = 0; i < n; ++i) xs.push_back(a + (b - a) * float(double(i) / double(n - 1)));
  return xs;
}

/// fast_atan's arguments: [-4, 4] finely, then magnitudes up to 1e4.
inline std::vector<float> fast_math_atan_grid() {
  std::vector<float> xs = fast_math_grid(-4, 4, 80001);
  for (float x = 4; x < 1e4f; x *= 1.001f) {
    xs.push_back(x);
    xs.push_back(-x);
  }
  return xs;
}

/// (y, x) pairs: a 401 x 401 grid over [-1, 1]^2, the same scaled by 1e-3
/// and 1e3, and 4096 directions round the unit circle.
inline std::vector<std::pair<float, float>> fast_math_atan2_grid() {
  std::vector<std::pair<float, float>> p;
  std::vector<float> g = fast_math_grid(-1, 1, 401);
  for (float scale : {1.0f, 1e-3f, 1e3f})
    for (float y : g)
      for (float x : g) p.emplace_back(scale * y, scale * x);
  for (int i = 0; i < 4096; ++i) {
    double phi = 2 * 3.14159265358979323846 * (i + 0.5) / 4096;
    p.emplace_back(float(std::sin(phi)), float(std::cos(phi)));
  }
  return p;
}

} // namespace vkray::test
