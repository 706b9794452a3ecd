// sampling_test.cpp — the warps of host/cpu/sampling.h: each maps [0,1)^2 into its
// domain, each pdf integrates to 1, each distribution passes a chi-square test
// against its pdf (Mitsuba 3's ChiSquareTest: bins on a chart of the domain,
// expected counts by integrating the pdf, cells under 5 expected pooled, alpha =
// 0.01 Sidak-corrected), stratification puts one sample per stratum, make_frame
// is orthonormal everywhere, and the special functions are accurate.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cpu/statistics.h"

#include "core/constants.h"
#include "cpu/sampling.h"

using namespace vkray::cpu;
using glm::vec2;
using glm::vec3;

namespace {

using vkray::test::gamma_q;
using vkray::test::Uniform;

// ---- Chi-square machinery ----------------------------------------------------------

/// The chi-square tests of SamplingChi2.EachDistributionMatchesItsPdf share
/// alpha = 0.01 by Sidak's correction.
constexpr int chi2_test_count = 9;
const double chi2_alpha = 1 - std::pow(1 - 0.01, 1.0 / chi2_test_count);

/// Composite Simpson's rule over [s0, s1] x [t0, t1], `steps` (even) per axis.
double integrate(const std::function<double(double, double)>& f, double s0, double s1, double t0,
                 double t1, int steps) {
  double hs = (s1 - s0) / steps, ht = (t1 - t0) / steps, sum = 0;
  auto weight = [&](int i) { return i == 0 || i == steps ? 1.0 : i % 2 ? 4.0 : 2.0; };
  for (int i = 0; i <= steps; ++i)
    for (int j = 0; j <= steps; ++j)
      sum += weight(i) * weight(j) * f(s0 + i * hs, t0 + j * ht);
  return sum * hs * ht / 9;
}

/// A distribution seen through a chart of its domain onto [0,1]^2: `warp`
/// takes u to the sample's chart coordinates, `density` is the pdf in chart
/// coordinates (the pdf times the chart's Jacobian).
struct Chart {
  std::function<vec2(vec2)> warp;
  std::function<double(double, double)> density;
};

/// The total probability of a chart's density (1 for a normalised pdf); the
/// grid has the chi-square bins' edges, where the pdfs have their kinks.
double total_probability(const Chart& chart) { return integrate(chart.density, 0, 1, 0, 1, 256); }

/// Bins `samples` warps of mt19937 numbers on a res_s x res_t grid of the
/// chart and returns the p-value of Pearson's statistic; fails the calling
/// test on a sample outside the support.
double chi2_p_value(const char* name, const Chart& chart, int res_s, int res_t, uint32_t seed,
                    size_t samples = 1000000) {
  std::vector<double> observed(size_t(res_s) * res_t, 0), expected(observed.size());
  Uniform uniform(seed);
  size_t outside = 0;
  for (size_t k = 0; k < samples; ++k) {
    vec2 c = chart.warp(uniform.pair());
    int i = int(std::floor(c.x * res_s)), j = int(std::floor(c.y * res_t));
    i = c.x == 1.0f ? res_s - 1 : i; // a chart edge at exactly 1 stays in
    j = c.y == 1.0f ? res_t - 1 : j;
    bool inside = i >= 0 && i < res_s && j >= 0 && j < res_t && std::isfinite(c.x + c.y);
    outside += !inside;
    if (inside) observed[size_t(i) * res_t + j] += 1;
  }
  EXPECT_EQ(outside, 0u) << name << ": samples outside the chart";
  for (int i = 0; i < res_s; ++i)
    for (int j = 0; j < res_t; ++j)
      expected[size_t(i) * res_t + j] =
          samples * integrate(chart.density, double(i) / res_s, double(i + 1) / res_s,
                              double(j) / res_t, double(j + 1) / res_t, 4);
  vkray::test::ChiSquare pearson = vkray::test::pooled_chi_square(name, observed, expected);
  double chi2 = pearson.chi2;
  int cells = pearson.cells;
  double p = pearson.p_value();
  std::printf("[ chi2     ] %-22s chi2 = %9.2f  dof = %4d  p = %.4f  (alpha %.5f)\n", name, chi2,
              cells - 1, p, chi2_alpha);
  return p;
}

// ---- Charts -----------------------------------------------------------------------------

/// The azimuth of (x, y) as a fraction of a turn, in [0, 1].
float azimuth(float x, float y) {
  double phi = std::atan2(double(y), double(x));
  return float((phi < 0 ? phi + 2 * M_PI : phi) / (2 * M_PI));
}

/// Directions in the cap theta <= theta_max, charted by (theta / theta_max,
/// phi / 2 pi); the density is pdf(w) sin(theta) theta_max 2 pi.
Chart direction_chart(std::function<vec3(vec2)> sample, std::function<double(vec3)> pdf,
                      double theta_max) {
  return {[=](vec2 u) {
            vec3 w = sample(u);
            double theta = std::acos(std::clamp(double(w.z), -1.0, 1.0));
            return vec2(float(theta / theta_max), azimuth(w.x, w.y));
          },
          [=](double s, double t) {
            double theta = s * theta_max, phi = t * 2 * M_PI;
            vec3 w(float(std::sin(theta) * std::cos(phi)), float(std::sin(theta) * std::sin(phi)),
                   float(std::cos(theta)));
            return pdf(w) * std::sin(theta) * theta_max * 2 * M_PI;
          }};
}

/// Points in [-r, r]^2 charted by ((x + r) / 2r, (y + r) / 2r).
Chart square_chart(std::function<vec2(vec2, float)> sample, std::function<float(vec2, float)> pdf,
                   float r) {
  return {[=](vec2 u) { return (sample(u, r) + r) / (2 * r); },
          [=](double s, double t) {
            return pdf(vec2(float((2 * s - 1) * r), float((2 * t - 1) * r)), r) * 4.0 * r * r;
          }};
}

/// The unit disk charted by (radius, phi / 2 pi), density 2 pi r / pi = 2 r.
Chart disk_chart() {
  return {[](vec2 u) {
            vec2 p = sample_uniform_disk_concentric(u);
            return vec2(glm::length(p), azimuth(p.x, p.y));
          },
          [](double r, double) { return 2 * M_PI * r / M_PI; }};
}

/// Barycentrics charted by (b0 + b1, b0 / (b0 + b1)): density 2 s for a
/// uniform triangle (pdf 2 per unit barycentric area, Jacobian s).
Chart triangle_chart() {
  return {[](vec2 u) {
            vec2 b = sample_uniform_triangle(u);
            float s = b.x + b.y;
            return vec2(s, s > 0 ? b.x / s : 0.0f);
          },
          [](double s, double) { return 2 * s; }};
}

Chart cosine_chart() {
  return direction_chart(
      sample_cosine_hemisphere, [](vec3 w) { return cosine_hemisphere_pdf(w.z); }, M_PI / 2);
}
Chart power_cosine_chart(float n) {
  return direction_chart([n](vec2 u) { return sample_power_cosine(u, n); },
                         [n](vec3 w) { return power_cosine_pdf(w.z, n); }, M_PI / 2);
}
Chart cone_chart(float cos_max) {
  return direction_chart([cos_max](vec2 u) { return sample_uniform_cone(u, cos_max); },
                         [cos_max](vec3) { return uniform_cone_pdf(cos_max); },
                         std::acos(double(cos_max)));
}
Chart sphere_chart() {
  return direction_chart(
      sample_uniform_sphere, [](vec3) { return uniform_sphere_pdf(); }, M_PI);
}
Chart gaussian_chart(float sigma, float r) {
  return square_chart([sigma](vec2 u, float rr) { return sample_gaussian_filter(u, sigma, rr); },
                      [sigma](vec2 p, float rr) { return gaussian_filter_pdf(p, sigma, rr); }, r);
}

} // namespace

// ---- Chi-square tests ----------------------------------------------------------------------

TEST(SamplingChi2, EachDistributionMatchesItsPdf) {
  struct Case {
    const char* name;
    Chart chart;
    int res_s, res_t;
  };
  const Case cases[chi2_test_count] = {
      {"cosine hemisphere", cosine_chart(), 24, 48},
      {"power cosine n=20", power_cosine_chart(20), 48, 32},
      {"uniform cone cos=0.8", cone_chart(0.8f), 24, 48},
      {"uniform sphere", sphere_chart(), 24, 48},
      {"concentric disk", disk_chart(), 24, 48},
      {"box filter r=0.5", square_chart(sample_box_filter, box_filter_pdf, 0.5f), 32, 32},
      {"tent filter r=1", square_chart(sample_tent_filter, tent_filter_pdf, 1.0f), 32, 32},
      {"gaussian s=0.5 r=1.5", gaussian_chart(0.5f, 1.5f), 32, 32},
      {"uniform triangle", triangle_chart(), 32, 32},
  };
  uint32_t seed = 1;
  for (const Case& c : cases)
    EXPECT_GT(chi2_p_value(c.name, c.chart, c.res_s, c.res_t, seed++), chi2_alpha) << c.name;
}

// the test has power: a near miss fails (not in Sidak's count)
TEST(SamplingChi2, DetectsAWrongPdf) {
  Chart wrong = direction_chart([](vec2 u) { return sample_power_cosine(u, 20); },
                                [](vec3 w) { return power_cosine_pdf(w.z, 21); }, M_PI / 2);
  EXPECT_LT(chi2_p_value("n=20 against n=21 pdf", wrong, 48, 32, 10), 1e-6);
}

// ---- Pdfs, domains -------------------------------------------------------------------------

TEST(SamplingPdf, IntegratesToOne) {
  auto expect_one = [](const Chart& chart, const std::string& what) {
    EXPECT_NEAR(total_probability(chart), 1.0, 1e-5) << what;
  };
  for (float n : {0.0f, 1.0f, 20.0f, 200.0f})
    expect_one(power_cosine_chart(n), "power cosine n = " + std::to_string(n));
  for (float c : {-0.999f, -0.3f, 0.0f, 0.8f, 0.999f})
    expect_one(cone_chart(c), "cone cos_theta_max = " + std::to_string(c));
  expect_one(cosine_chart(), "cosine hemisphere");
  expect_one(sphere_chart(), "sphere");
  expect_one(disk_chart(), "disk");
  expect_one(triangle_chart(), "triangle");
  for (float r : {0.5f, 1.0f, 2.0f}) {
    std::string radius = " r = " + std::to_string(r);
    expect_one(square_chart(sample_box_filter, box_filter_pdf, r), "box" + radius);
    expect_one(square_chart(sample_tent_filter, tent_filter_pdf, r), "tent" + radius);
    for (float sigma : {0.25f, 0.5f, 1.0f})
      expect_one(gaussian_chart(sigma, r), "gaussian sigma = " + std::to_string(sigma) + radius);
  }
}

TEST(SamplingWarp, MapsUnitSquareIntoDomain) {
  Uniform uniform(21);
  std::vector<vec2> us; // the edges: each coordinate 0, 0.5 or the largest float below 1
  for (float a : {0.0f, 0.5f, sample_one_minus_epsilon})
    for (float b : {0.0f, 0.5f, sample_one_minus_epsilon})
      us.push_back({a, b});
  for (int k = 0; k < 20000; ++k)
    us.push_back(uniform.pair());
  const float eps = 1e-6f;
  auto expect_unit_above = [&](vec3 w, float z_min) {
    EXPECT_NEAR(glm::length(w), 1, eps);
    EXPECT_GE(w.z, z_min);
  };
  for (vec2 u : us) {
    SCOPED_TRACE(testing::Message() << "u = (" << u.x << ", " << u.y << ")");
    EXPECT_LE(glm::length(sample_uniform_disk_concentric(u)), 1 + eps);
    EXPECT_LE(glm::length(sample_thin_lens(u, 0.25f)), 0.25f * (1 + eps));
    expect_unit_above(sample_cosine_hemisphere(u), 0);
    for (float n : {0.0f, 20.0f, 1e4f})
      expect_unit_above(sample_power_cosine(u, n), 0);
    expect_unit_above(sample_uniform_sphere(u), -1);
    for (float c : {-1.0f, 0.0f, 0.8f, 0.99999f})
      expect_unit_above(sample_uniform_cone(u, c), c - eps);
    vec2 b = sample_uniform_triangle(u);
    EXPECT_TRUE(b.x >= 0 && b.y >= 0 && b.x + b.y <= 1) << b.x << ", " << b.y;
    for (float r : {0.5f, 1.5f}) {
      for (vec2 p : {sample_box_filter(u, r), sample_tent_filter(u, r),
                     sample_gaussian_filter(u, 0.5f, r), sample_gaussian_filter(u, 0.1f, r)})
        EXPECT_TRUE(std::abs(p.x) <= r && std::abs(p.y) <= r) << p.x << ", " << p.y << " r " << r;
    }
    for (uint32_t count : {1u, 7u, 16u, 30u}) {
      vec2 s = stratified_sample(uint32_t(u.x * 64), count, u);
      EXPECT_TRUE(s.x >= 0 && s.x < 1 && s.y >= 0 && s.y < 1) << "count " << count;
    }
  }
}

// ---- Stratification ------------------------------------------------------------------------

TEST(SamplingStratified, GridIsLargestFactorisation) {
  for (uint32_t count = 1; count <= 300; ++count) {
    glm::uvec2 g = stratified_grid(count);
    ASSERT_EQ(g.x * g.y, count);
    ASSERT_LE(g.y, g.x);
    for (uint32_t rows = g.y + 1; rows * rows <= count; ++rows)
      ASSERT_NE(count % rows, 0u) << count << " has a squarer factorisation than " << g.y;
  }
  EXPECT_EQ(stratified_grid(0), glm::uvec2(1, 1));
  EXPECT_EQ(stratified_grid(64), glm::uvec2(8, 8));
  EXPECT_EQ(stratified_grid(12), glm::uvec2(4, 3));
  EXPECT_EQ(stratified_grid(13), glm::uvec2(13, 1));
  EXPECT_EQ(stratified_grid(65536u * 65535u), glm::uvec2(65536, 65535));
  EXPECT_EQ(stratified_grid(0xFFFFFFFFu).x * stratified_grid(0xFFFFFFFFu).y, 0xFFFFFFFFu);
}

TEST(SamplingStratified, OneSamplePerStratum) {
  Uniform uniform(22);
  for (uint32_t count : {1u, 2u, 3u, 4u, 7u, 9u, 12u, 16u, 30u, 64u, 97u, 100u, 256u, 1000u}) {
    glm::uvec2 g = stratified_grid(count);
    std::set<std::pair<uint32_t, uint32_t>> cells; // (col, row) of each sample
    for (uint32_t i = 0; i < count; ++i) {
      vec2 s = stratified_sample(i, count, uniform.pair());
      auto cell = std::make_pair(uint32_t(s.x * float(g.x)), uint32_t(s.y * float(g.y)));
      EXPECT_EQ(cell, std::make_pair(i % g.x, i / g.x)) << "count " << count << " index " << i;
      cells.insert(cell);
      vec2 c = grid_sample(i, count);
      EXPECT_EQ(c, (vec2(cell.first, cell.second) + 0.5f) / vec2(g));
    }
    EXPECT_EQ(cells.size(), count) << "count " << count;
    EXPECT_EQ(stratified_sample(count + 3, count, vec2(0.25f)),
              stratified_sample(3 % count, count, vec2(0.25f)));
  }
}

// ---- Frames --------------------------------------------------------------------------------

TEST(SamplingFrame, OrthonormalEverywhere) {
  Uniform uniform(23);
  std::vector<vec3> normals = {{0, 0, 1},     {0, 0, -1},      {0, 0, -0.0f},      {1, 0, 0},
                               {0, 1, 0},     {1e-4f, 0, -1},  {0, 1e-4f, -1},     {1e-7f, 0, -1},
                               {3e-4f, 0, 1}, {0.6f, 0.8f, 0}, {0.6f, 0.8f, -0.0f}};
  for (int k = 0; k < 10000; ++k)
    normals.push_back(sample_uniform_sphere(uniform.pair()));
  for (vec3 n : normals) {
    n = glm::length(n) > 0.5f ? glm::normalize(n) : vec3(0, 0, 1);
    SCOPED_TRACE(testing::Message() << "n = (" << n.x << ", " << n.y << ", " << n.z << ")");
    vec3 t, b;
    make_frame(n, t, b);
    glm::mat3 frame(t, b, n);
    glm::mat3 gram = glm::transpose(frame) * frame - glm::mat3(1); // 0 if orthonormal
    EXPECT_LT(std::max({glm::length(gram[0]), glm::length(gram[1]), glm::length(gram[2])}), 2e-6f);
    EXPECT_LT(glm::length(glm::cross(t, b) - n), 2e-6f); // right-handed
    EXPECT_LT(glm::length(to_world(vec3(0, 0, 1), n) - n), 1e-7f);
    vec3 local = sample_cosine_hemisphere(uniform.pair());
    vec3 w = to_world(local, n);
    EXPECT_NEAR(glm::dot(w, n), local.z, 2e-6f);
    EXPECT_NEAR(glm::length(w), 1, 2e-6f);
  }
}

// ---- Special functions --------------------------------------------------------------------

TEST(SamplingSpecial, ApproximationsAreAccurate) {
  double erf_error = 0, inv_error = 0, log_error = 0, expm1_error = 0;
  for (int k = -4000; k <= 4000; ++k) {
    float x = k * 1e-3f;
    erf_error = std::max(erf_error, std::abs(double(erf_approx(x)) - std::erf(double(x))));
    float y = float(std::erf(double(x)));
    if (std::abs(y) < 0.9999f) {
      // erf^-1(y) = x up to y's rounding, scaled by d erf^-1 / dy = sqrt(pi) / 2 exp(x^2)
      double slack = std::abs(double(y) - std::erf(double(x))) * 0.886227 * std::exp(x * x);
      double error = std::abs(erf_inv(y) - double(x)) - slack;
      inv_error = std::max(inv_error, error / std::max(1e-3, std::abs(double(x))));
    }
    float e = x * 2.5e-4f; // [-1, 1]
    expm1_error = std::max(expm1_error, std::abs(sample_expm1(e) / std::expm1(double(e)) - 1));
    float u = 1.0f - std::ldexp(float(k + 4001), -13 - (k + 4001) % 12); // u near and below 1
    log_error = std::max(log_error, std::abs(sample_log(u) / std::log(double(u)) - 1));
  }
  std::printf("[ special  ] max |erf_approx - erf| = %.3g; max relative error: erf_inv %.3g, "
              "sample_log %.3g, sample_expm1 %.3g\n",
              erf_error, inv_error, log_error, expm1_error);
  EXPECT_LT(erf_error, 5e-7); // 1.5e-7 in exact arithmetic, plus float rounding
  EXPECT_LT(inv_error, 2e-6);
  EXPECT_LT(log_error, 3e-7);
  EXPECT_LT(expm1_error, 3e-7);
  EXPECT_TRUE(erf_inv(0.0f) == 0 && sample_log(1.0f) == 0 && sample_expm1(0.0f) == 0);
  EXPECT_TRUE(std::isfinite(erf_inv(1.0f) + erf_inv(-1.0f) + sample_log(0.0f)));
}
