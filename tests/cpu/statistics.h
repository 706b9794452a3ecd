// statistics.h — what the sampling tests share: uniform numbers made as
// lib/rng.glsl makes them, and the chi-square p-value.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include <glm/glm.hpp>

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

} // namespace vkray::test
