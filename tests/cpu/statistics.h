// statistics.h — what the sampling tests share: uniform numbers made as
// lib/rng.glsl makes them, and the chi-square p-value.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

namespace vkray::test {

/// u in [0,1) from the top 24 bits of std::mt19937, as lib/rng.glsl makes it.
struct Uniform {
  std::mt19937 engine;
  explicit Uniform(uint32_t seed) : engine(seed) {}
  float operator()() { return float(engine() >> 8u) * (1.0f / 16777216.0f); }
  glm::vec2 pair() { return {(*this)(), (*this)()}; }
};

/// Q(a, x), the regularized upper incomplete gamma function (Press et al.,
/// "Numerical Recipes", 3rd ed., §6.2: series below a + 1, else Lentz's
/// continued fraction). The chi-square p-value is Q(dof / 2, chi2 / 2).
inline double gamma_q(double a, double x) {
  if (x <= 0) return 1.0;
  double log_prefix = -x + a * std::log(x) - std::lgamma(a);
  if (x < a + 1) {
    double term = 1 / a, sum = term;
    for (int n = 1; n < 100000 && std::abs(term) > std::abs(sum) * 1e-15; ++n)
      sum += term *= x / (a + n);
    return 1 - sum * std::exp(log_prefix);
  }
  auto nonzero = [](double v) { return std::abs(v) < 1e-300 ? 1e-300 : v; };
  double b = x + 1 - a, c = 1e300, d = 1 / b, h = d;
  for (int i = 1; i < 100000; ++i) {
    double an = -i * (i - a);
    b += 2;
    d = 1 / nonzero(an * d + b);
    c = nonzero(b + an / c);
    h *= d * c;
    if (std::abs(d * c - 1) < 1e-15) break;
  }
  return std::exp(log_prefix) * h;
}

/// Pearson's chi-square statistic of observed against expected counts.
struct ChiSquare {
  double chi2 = 0;
  int cells = 0; ///< after pooling; the degrees of freedom are cells - 1
  double p_value() const { return gamma_q(0.5 * (cells - 1), 0.5 * chi2); }
};

/// Pearson's statistic with cells of fewer than 5 expected samples pooled
/// in ascending order of expectation (as Mitsuba 3's chi2 tests do); fails
/// the calling test, naming `name`, for samples where the expectation is 0.
inline ChiSquare pooled_chi_square(const std::string& name, const std::vector<double>& observed,
                                   const std::vector<double>& expected) {
  std::vector<size_t> order(expected.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return expected[a] < expected[b]; });
  ChiSquare result;
  double pool_e = 0, pool_o = 0;
  for (size_t k : order) {
    if (expected[k] == 0) {
      EXPECT_EQ(observed[k], 0) << name << ": samples where the pdf is 0";
      continue;
    }
    pool_e += expected[k];
    pool_o += observed[k];
    if (pool_e < 5) continue;
    result.chi2 += (pool_o - pool_e) * (pool_o - pool_e) / pool_e;
    ++result.cells;
    pool_e = pool_o = 0;
  }
  if (pool_e > 0) result.chi2 += (pool_o - pool_e) * (pool_o - pool_e) / pool_e, ++result.cells;
  return result;
}

} // namespace vkray::test
