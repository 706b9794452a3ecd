// bsdf_test.cpp — the BSDFs of host/cpu/bsdf.h, checked as Mitsuba 3 checks
// its own (src/bsdfs/tests): for each non-delta configuration a chi-square
// test of bsdf_sample against bsdf_pdf (10^6 samples on a theta-phi
// histogram, expected counts by integrating the pdf, cells under 5 expected
// pooled, alpha = 0.01 Sidak-corrected over all of them); the pdf integrates
// to the fraction of samples that are valid (<= 1); every sample's weight and
// pdf agree with eval and pdf; reciprocity; energy (white Lambert and
// normal-incidence white Phong reflect exactly 1, a white rough conductor no
// more than 1); and the delta lobes' probabilities and weights.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cpu/statistics.h"

#include "cpu/bsdf.h"
#include "core/constants.h"
#include "cpu/fresnel.h"

using namespace vkray;
using namespace vkray::cpu;
using glm::vec2;
using glm::vec3;

namespace {

using vkray::test::gamma_q;
using vkray::test::Uniform;

/// A direction at polar angle theta_deg from +z, azimuth 0.
vec3 at_angle(float theta_deg, bool below = false) {
  double t = theta_deg * M_PI / 180;
  return {float(std::sin(t)), 0.0f, float(below ? -std::cos(t) : std::cos(t))};
}

/// The direction at (theta, phi).
vec3 spherical(double theta, double phi) {
  return {float(std::sin(theta) * std::cos(phi)), float(std::sin(theta) * std::sin(phi)),
          float(std::cos(theta))};
}

/// Composite Simpson over theta in [t0, t1] x phi in [p0, p1] of f(w) sin(theta).
double integrate_sphere(const std::function<double(vec3)>& f, double t0, double t1, double p0,
                        double p1, int steps) {
  double ht = (t1 - t0) / steps, hp = (p1 - p0) / steps, sum = 0;
  auto weight = [&](int i) { return i == 0 || i == steps ? 1.0 : i % 2 ? 4.0 : 2.0; };
  for (int i = 0; i <= steps; ++i) {
    double theta = t0 + i * ht;
    for (int j = 0; j <= steps; ++j)
      sum += weight(i) * weight(j) * f(spherical(theta, p0 + j * hp)) * std::sin(theta);
  }
  return sum * ht * hp / 9;
}

/// The expected probability of a histogram cell: Simpson's rule with 6 steps
/// per axis, refined to 48 where 12 steps disagree (a cell that a cut of the
/// pdf crosses, such as the rough dielectric's back-facing microfacets).
double integrate_cell(const std::function<double(vec3)>& f, double t0, double t1, double p0,
                      double p1) {
  double coarse = integrate_sphere(f, t0, t1, p0, p1, 6);
  double fine = integrate_sphere(f, t0, t1, p0, p1, 12);
  if (std::abs(coarse - fine) <= 1e-4 * fine + 1e-12) return fine;
  return integrate_sphere(f, t0, t1, p0, p1, 48);
}

/// ∫ f(wo, wi) |cos(wi)| dwi over the sphere: the directional albedo, on
/// 64 x 64 cells of (theta, phi).
vec3 albedo(const Bsdf& b, vec3 wo, int bins = 64) {
  vec3 sum(0);
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < bins; ++i)
      for (int j = 0; j < bins; ++j)
        sum[c] += float(integrate_cell(
            [&](vec3 wi) { return bsdf_eval(b, wo, wi)[c] * std::abs(wi.z); }, M_PI * i / bins,
            M_PI * (i + 1) / bins, 2 * M_PI * j / bins, 2 * M_PI * (j + 1) / bins));
  return sum;
}

/// A non-delta configuration under test.
struct Config {
  std::string name;
  Bsdf bsdf;
  vec3 wo;
};

Bsdf make(uint32_t type) {
  Bsdf b;
  b.type = type;
  return b;
}
Bsdf lambert(vec3 albedo) {
  Bsdf b = make(BSDF_LAMBERT);
  b.albedo = albedo;
  return b;
}
Bsdf glossy(float sigma) {
  Bsdf b = make(BSDF_GLOSSY);
  b.albedo = vec3(0.7f, 0.5f, 0.3f);
  b.specular = vec3(0.9f);
  b.sigma = sigma;
  return b;
}
Bsdf phong(uint32_t type, float kd, float ks, float n) {
  Bsdf b = make(type);
  b.albedo = vec3(kd);
  b.specular = vec3(ks);
  b.exponent = n;
  return b;
}
Bsdf conductor(float alpha, vec3 eta = {0.2f, 0.92f, 1.1f}, vec3 k = {3.9f, 2.45f, 2.14f}) {
  Bsdf b = make(BSDF_CONDUCTOR);
  b.specular = vec3(1.0f);
  b.alpha = alpha;
  b.eta = eta;
  b.k = k;
  return b;
}
Bsdf rough_dielectric(float alpha, float ior) {
  Bsdf b = make(BSDF_ROUGH_DIELECTRIC);
  b.alpha = alpha;
  b.ior = ior;
  return b;
}
Bsdf metallic_roughness(vec3 base, float metallic, float roughness) {
  Bsdf b = make(BSDF_METALLIC_ROUGHNESS);
  b.albedo = base;
  b.metallic = metallic;
  b.alpha = roughness * roughness;
  return b;
}

std::vector<Config> configs() {
  return {
      {"lambert 30", lambert(vec3(0.5f)), at_angle(30)},
      {"glossy s=0.3 60", glossy(0.3f), at_angle(60)},
      {"phong n=5 30", phong(BSDF_PHONG, 0.3f, 0.6f, 5), at_angle(30)},
      {"phong n=40 70", phong(BSDF_PHONG, 0.2f, 0.7f, 40), at_angle(70)},
      {"phong n=20 below 45", phong(BSDF_PHONG, 0.3f, 0.6f, 20), at_angle(45, true)},
      {"blinn n=10 45", phong(BSDF_BLINN_PHONG, 0.3f, 0.6f, 10), at_angle(45)},
      {"blinn n=80 75", phong(BSDF_BLINN_PHONG, 0.1f, 0.8f, 80), at_angle(75)},
      {"conductor a=0.15 20", conductor(0.15f), at_angle(20)},
      {"conductor a=0.5 70", conductor(0.5f), at_angle(70)},
      {"conductor a=1 85", conductor(1.0f), at_angle(85)},
      {"mr m=0 r=0.5 40", metallic_roughness(vec3(0.8f, 0.4f, 0.2f), 0, 0.5f), at_angle(40)},
      {"mr m=1 r=0.3 60", metallic_roughness(vec3(0.9f, 0.6f, 0.3f), 1, 0.3f), at_angle(60)},
      {"mr m=0.5 r=0.7 10", metallic_roughness(vec3(0.5f), 0.5f, 0.7f), at_angle(10)},
      {"rough diel a=0.2 30", rough_dielectric(0.2f, 1.5f), at_angle(30)},
      {"rough diel a=0.1 0", rough_dielectric(0.1f, 1.5f), at_angle(0)},
      {"rough diel a=0.5 in 60", rough_dielectric(0.5f, 1.5f), at_angle(60, true)},
      {"rough diel a=0.3 in 20", rough_dielectric(0.3f, 1.33f), at_angle(20, true)},
      {"rough diel a=0.7 75", rough_dielectric(0.7f, 1.5f), at_angle(75)},
  };
}

} // namespace

// ---- Chi-square ---------------------------------------------------------------------

TEST(BsdfChi2, SamplesMatchPdf) {
  const std::vector<Config> cases = configs();
  const double alpha = 1 - std::pow(1 - 0.01, 1.0 / double(cases.size()));
  const size_t samples = 1000000;
  uint32_t seed = 100;
  for (const Config& c : cases) {
    // theta over the sphere, or over the hemisphere of wo for reflection
    bool full = bsdf_has_transmission(c.bsdf);
    bool below = c.wo.z < 0;
    double t0 = full || !below ? 0 : M_PI / 2, t1 = full || below ? M_PI : M_PI / 2;
    const int res_t = full ? 64 : 32, res_p = 64;
    std::vector<double> observed(size_t(res_t) * res_p, 0), expected(observed.size());
    Uniform uniform(seed++);
    size_t valid = 0, outside = 0;
    double max_weight_error = 0, max_pdf_error = 0;
    for (size_t k = 0; k < samples; ++k) {
      float u_lobe = uniform();
      vec2 u = uniform.pair();
      BsdfSample s = bsdf_sample(c.bsdf, c.wo, u_lobe, u);
      if (s.delta || s.pdf <= 0) continue;
      ++valid;
      // the weight is eval |cos| / pdf and the pdf is bsdf_pdf
      if (k < 20000) {
        float pdf = bsdf_pdf(c.bsdf, c.wo, s.wi);
        vec3 w = bsdf_eval(c.bsdf, c.wo, s.wi) * std::abs(s.wi.z) / pdf;
        max_pdf_error = std::max(max_pdf_error, double(std::abs(pdf - s.pdf) / pdf));
        for (int i = 0; i < 3; ++i)
          max_weight_error = std::max(
              max_weight_error, double(std::abs(w[i] - s.weight[i]) / std::max(w[i], 1e-6f)));
      }
      EXPECT_NEAR(glm::length(s.wi), 1.0f, 1e-5f);
      double theta = std::acos(std::clamp(double(s.wi.z), -1.0, 1.0));
      double phi = std::atan2(double(s.wi.y), double(s.wi.x));
      phi = phi < 0 ? phi + 2 * M_PI : phi;
      int i = int(std::floor((theta - t0) / (t1 - t0) * res_t));
      int j = std::min(int(std::floor(phi / (2 * M_PI) * res_p)), res_p - 1);
      i = std::min(i, res_t - 1);
      if (i < 0) {
        ++outside;
        continue;
      }
      observed[size_t(i) * res_p + j] += 1;
    }
    EXPECT_EQ(outside, 0u) << c.name << ": samples on the wrong side";
    EXPECT_LT(max_pdf_error, 1e-6) << c.name;
    EXPECT_LT(max_weight_error, 1e-5) << c.name;
    double total = 0;
    for (int i = 0; i < res_t; ++i)
      for (int j = 0; j < res_p; ++j) {
        double e = integrate_cell([&](vec3 wi) { return double(bsdf_pdf(c.bsdf, c.wo, wi)); },
                                  t0 + (t1 - t0) * i / res_t, t0 + (t1 - t0) * (i + 1) / res_t,
                                  2 * M_PI * j / res_p, 2 * M_PI * (j + 1) / res_p);
        total += e;
        expected[size_t(i) * res_p + j] = e * double(samples);
      }
    vkray::test::ChiSquare pearson = vkray::test::pooled_chi_square(c.name, observed, expected);
    double chi2 = pearson.chi2;
    int cells = pearson.cells;
    double p = pearson.p_value();
    double fraction = double(valid) / double(samples);
    std::printf("[ bsdf chi2 ] %-24s chi2 = %8.1f dof = %4d p = %.4f  pdf total %.5f valid "
                "%.5f\n",
                c.name.c_str(), chi2, cells - 1, p, total, fraction);
    EXPECT_GT(p, alpha) << c.name;
    // the pdf integrates to the fraction of valid samples, at most 1
    EXPECT_LE(total, 1.0 + 2e-3) << c.name;
    double sd = std::sqrt(fraction * (1 - fraction) / double(samples));
    EXPECT_NEAR(total, fraction, 5 * sd + 2e-3) << c.name;
  }
}

// the chi-square test has power: Phong sampled with n = 20 against the pdf of n = 24 fails
TEST(BsdfChi2, DetectsAWrongPdf) {
  Bsdf b = phong(BSDF_PHONG, 0.0f, 1.0f, 20);
  Bsdf wrong = b;
  wrong.exponent = 24;
  vec3 wo = at_angle(30);
  Uniform uniform(7);
  const int res_t = 32, res_p = 64;
  std::vector<double> observed(size_t(res_t) * res_p, 0);
  for (int k = 0; k < 200000; ++k) {
    float u_lobe = uniform();
    BsdfSample s = bsdf_sample(b, wo, u_lobe, uniform.pair());
    if (s.pdf <= 0) continue;
    double theta = std::acos(std::clamp(double(s.wi.z), 0.0, 1.0));
    double phi = std::atan2(double(s.wi.y), double(s.wi.x));
    phi = phi < 0 ? phi + 2 * M_PI : phi;
    int i = std::min(int(theta / (M_PI / 2) * res_t), res_t - 1);
    int j = std::min(int(phi / (2 * M_PI) * res_p), res_p - 1);
    observed[size_t(i) * res_p + j] += 1;
  }
  double chi2 = 0;
  int cells = 0;
  for (int i = 0; i < res_t; ++i)
    for (int j = 0; j < res_p; ++j) {
      double e = 200000 * integrate_sphere(
                              [&](vec3 wi) { return double(bsdf_pdf(wrong, wo, wi)); },
                              M_PI / 2 * i / res_t, M_PI / 2 * (i + 1) / res_t,
                              2 * M_PI * j / res_p, 2 * M_PI * (j + 1) / res_p, 6);
      if (e < 5) continue;
      double o = observed[size_t(i) * res_p + j];
      chi2 += (o - e) * (o - e) / e, ++cells;
    }
  EXPECT_LT(gamma_q(0.5 * (cells - 1), 0.5 * chi2), 1e-6);
}

// ---- Reciprocity and energy --------------------------------------------------------------

TEST(BsdfEval, Reciprocal) {
  Uniform uniform(3);
  std::vector<Bsdf> bsdfs;
  for (const Config& c : configs())
    bsdfs.push_back(c.bsdf);
  for (const Bsdf& b : bsdfs)
    for (int k = 0; k < 2000; ++k) {
      vec3 wo = glm::normalize(vec3(uniform() * 2 - 1, uniform() * 2 - 1, uniform() + 1e-3f));
      vec3 wi = glm::normalize(vec3(uniform() * 2 - 1, uniform() * 2 - 1, uniform() + 1e-3f));
      // reflection on either side (not refraction, which scales radiance by 1 / eta^2)
      if (k % 2) wo.z = -wo.z, wi.z = -wi.z;
      vec3 a = bsdf_eval(b, wo, wi), c = bsdf_eval(b, wi, wo);
      for (int i = 0; i < 3; ++i)
        // float rounding, amplified by Fresnel's slope near the critical angle
        ASSERT_NEAR(a[i], c[i], 1e-4f * std::max(a[i], 1.0f)) << "type " << b.type;
    }
}

TEST(BsdfEnergy, WhiteLambertReflectsAll) {
  for (float theta : {0.0f, 45.0f, 89.0f}) {
    vec3 a = albedo(lambert(vec3(1.0f)), at_angle(theta));
    EXPECT_NEAR(a.x, 1.0, 1e-4) << theta;
  }
}

// (n + 2) / (2 pi) cos^n about the normal reflects exactly 1 at normal incidence
TEST(BsdfEnergy, WhitePhongAtNormalIncidenceReflectsAll) {
  for (float n : {1.0f, 10.0f, 50.0f})
    EXPECT_NEAR(albedo(phong(BSDF_PHONG, 0, 1, n), at_angle(0)).x, 1.0, 2e-3) << n;
}

// F = 1 (eta = 0): single scattering loses energy with roughness, never gains
TEST(BsdfEnergy, WhiteRoughConductorReflectsAtMostAll) {
  Uniform uniform(5);
  for (float theta : {0.0f, 45.0f, 80.0f}) {
    double previous = 1.0;
    for (float a : {0.1f, 0.3f, 0.6f, 1.0f}) {
      Bsdf b = conductor(a, vec3(0.0f), vec3(1.0f));
      vec3 wo = at_angle(theta);
      double integral = albedo(b, wo).x;
      // the sampler's estimate of the same albedo
      double mean = 0;
      const int n = 200000;
      for (int k = 0; k < n; ++k) {
        float u_lobe = uniform();
        mean += bsdf_sample(b, wo, u_lobe, uniform.pair()).weight.x / n;
      }
      std::printf("[ bsdf      ] white conductor a=%.1f theta=%2.0f: albedo %.5f, sampled %.5f\n",
                  a, theta, integral, mean);
      EXPECT_LE(integral, 1.0 + 1e-3);
      EXPECT_LE(integral, previous + 1e-3) << "rougher reflects less";
      if (a <= 0.1f && theta <= 45.0f) {
        EXPECT_GE(integral, 0.95) << "nearly smooth reflects nearly all";
      }
      EXPECT_NEAR(mean, integral, 5e-3);
      previous = integral;
    }
  }
}

// ---- Delta lobes ----------------------------------------------------------------------------

TEST(BsdfDelta, SmoothDielectricAtNormalIncidence) {
  Bsdf b = make(BSDF_DIELECTRIC);
  b.ior = 1.5f;
  EXPECT_TRUE(bsdf_is_delta(b));
  for (bool inside : {false, true}) {
    vec3 wo = at_angle(0, inside);
    Uniform uniform(11);
    const int n = 1000000;
    int reflected = 0;
    for (int k = 0; k < n; ++k) {
      float u_lobe = uniform();
      BsdfSample s = bsdf_sample(b, wo, u_lobe, uniform.pair());
      ASSERT_TRUE(s.delta);
      if (s.wi.z * wo.z > 0) {
        ++reflected;
        ASSERT_NEAR(s.pdf, 0.04f, 1e-6f);
        ASSERT_EQ(s.weight, vec3(1.0f));
        ASSERT_NEAR(s.wi.z, wo.z, 1e-6f);
      } else {
        ASSERT_NEAR(s.pdf, 0.96f, 1e-6f);
        // radiance scales by (n_wi / n_wo)^2... of the side it ends on: 1 / 2.25 entering
        ASSERT_NEAR(s.weight.x, inside ? 2.25f : 1 / 2.25f, 1e-5f);
        ASSERT_NEAR(s.wi.z, -wo.z, 1e-6f);
      }
    }
    double fraction = double(reflected) / n;
    std::printf("[ bsdf      ] smooth dielectric %s: reflected %.5f of %d\n",
                inside ? "inside" : "outside", fraction, n);
    EXPECT_NEAR(fraction, 0.04, 4 * std::sqrt(0.04 * 0.96 / n));
    EXPECT_EQ(bsdf_eval(b, wo, -wo), vec3(0.0f));
    EXPECT_EQ(bsdf_pdf(b, wo, vec3(0, 0, 1)), 0.0f);
  }
}

TEST(BsdfDelta, SmoothDielectricObliqueAndTotalInternalReflection) {
  Bsdf b = make(BSDF_DIELECTRIC);
  b.ior = 1.5f;
  vec3 wo = at_angle(60);
  float f = fresnel_dielectric(wo.z, 1.5f);
  BsdfSample r = bsdf_sample(b, wo, 0.5f * f, vec2(0.5f));
  EXPECT_NEAR(r.pdf, f, 1e-6f);
  EXPECT_NEAR(r.wi.x, -wo.x, 1e-6f);
  BsdfSample t = bsdf_sample(b, wo, 0.5f + 0.5f * f, vec2(0.5f));
  EXPECT_NEAR(t.pdf, 1 - f, 1e-6f);
  EXPECT_NEAR(-t.wi.x * 1.5f, wo.x, 1e-5f); // Snell: sin_t = sin_i / 1.5, tangent flips
  EXPECT_LT(t.wi.z, 0);
  // inside beyond the critical angle (41.8 degrees): every sample reflects
  vec3 in = at_angle(60, true);
  for (float u_lobe : {0.0f, 0.5f, 0.99f}) {
    BsdfSample s = bsdf_sample(b, in, u_lobe, vec2(0.5f));
    EXPECT_EQ(s.pdf, 1.0f);
    EXPECT_EQ(s.weight, vec3(1.0f));
    EXPECT_LT(s.wi.z, 0);
  }
}

TEST(BsdfDelta, SmoothConductorAndGlossyMirror) {
  Bsdf m = conductor(0.0f);
  EXPECT_TRUE(bsdf_is_delta(m));
  vec3 wo = at_angle(40);
  BsdfSample s = bsdf_sample(m, wo, 0.3f, vec2(0.2f));
  vec3 f = fresnel_conductor(wo.z, m.eta, m.k);
  EXPECT_TRUE(s.delta);
  for (int i = 0; i < 3; ++i)
    EXPECT_FLOAT_EQ(s.weight[i], f[i]);
  EXPECT_FLOAT_EQ(s.wi.x, -wo.x);
  EXPECT_FLOAT_EQ(s.wi.z, wo.z);

  Bsdf g = glossy(0.3f);
  EXPECT_FALSE(bsdf_is_delta(g));
  EXPECT_TRUE(bsdf_is_delta(glossy(1.0f)));
  Uniform uniform(13);
  const int n = 200000;
  int mirrored = 0;
  for (int k = 0; k < n; ++k) {
    float u_lobe = uniform();
    BsdfSample t = bsdf_sample(g, wo, u_lobe, uniform.pair());
    if (!t.delta) {
      ASSERT_NEAR(t.weight.x, g.albedo.x, 1e-5f); // the diffuse lobe weighs its albedo
      continue;
    }
    ++mirrored;
    ASSERT_EQ(t.weight, g.specular);
    ASSERT_FLOAT_EQ(t.pdf, 0.3f);
    ASSERT_FLOAT_EQ(t.wi.x, -wo.x);
  }
  EXPECT_NEAR(double(mirrored) / n, 0.3, 4 * std::sqrt(0.3 * 0.7 / n));
}
