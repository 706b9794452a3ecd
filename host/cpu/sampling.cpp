// sampling.cpp — see sampling.h; the order of operations follows
// shaders/lib/sampling.glsl line by line.
#include "cpu/sampling.h"

#include <algorithm>
#include <cmath>

#include "core/constants.h"

namespace vkray::cpu {

namespace {
/// sqrt(2) and sqrt(2 pi), as the GLSL SAMPLE_SQRT2 and SAMPLE_SQRT_TWO_PI.
constexpr float sample_sqrt2 = 1.41421356237310f;
constexpr float sample_sqrt_two_pi = 2.50662827463100f;
} // namespace

// ---- Stratification ----------------------------------------------------------

glm::uvec2 stratified_grid(uint32_t count) {
  uint32_t n = std::max(count, 1u);
  uint32_t rows = std::max(uint32_t(std::sqrt(float(n))), 1u);
  // correct to floor(sqrt(n)), free of overflow
  while (rows > n / rows)
    --rows;
  while (rows + 1u <= n / (rows + 1u))
    ++rows;
  while (n % rows != 0u)
    --rows;
  return {n / rows, rows};
}

glm::vec2 stratified_sample(uint32_t index, uint32_t count, glm::vec2 u) {
  glm::uvec2 grid = stratified_grid(count);
  uint32_t i = index % (grid.x * grid.y);
  glm::vec2 cell(float(i % grid.x), float(i / grid.x));
  glm::vec2 p = (cell + u) / glm::vec2(grid);
  return glm::min(p, glm::vec2(sample_one_minus_epsilon));
}

glm::vec2 grid_sample(uint32_t index, uint32_t count) {
  return stratified_sample(index, count, glm::vec2(0.5f));
}

// ---- Error function ------------------------------------------------------------

float erf_approx(float x) {
  float t = 1.0f / (1.0f + 0.3275911f * std::abs(x));
  float poly = ((((1.061405429f * t - 1.453152027f) * t + 1.421413741f) * t - 0.284496736f) * t +
                0.254829592f) *
               t;
  float y = 1.0f - poly * std::exp(-x * x);
  return x < 0.0f ? -y : y;
}

float erf_inv(float x) {
  x = std::clamp(x, -sample_one_minus_epsilon, sample_one_minus_epsilon);
  float w = -std::log((1.0f - x) * (1.0f + x));
  float p;
  if (w < 5.0f) {
    w = w - 2.5f;
    p = 2.81022636e-08f;
    p = 3.43273939e-07f + p * w;
    p = -3.5233877e-06f + p * w;
    p = -4.39150654e-06f + p * w;
    p = 0.00021858087f + p * w;
    p = -0.00125372503f + p * w;
    p = -0.00417768164f + p * w;
    p = 0.246640727f + p * w;
    p = 1.50140941f + p * w;
  } else {
    w = std::sqrt(w) - 3.0f;
    p = -0.000200214257f;
    p = 0.000100950558f + p * w;
    p = 0.00134934322f + p * w;
    p = -0.00367342844f + p * w;
    p = 0.00573950773f + p * w;
    p = -0.0076224613f + p * w;
    p = 0.00943887047f + p * w;
    p = 1.00167406f + p * w;
    p = 2.83297682f + p * w;
  }
  return p * x;
}

// ---- Reconstruction filters ------------------------------------------------------

glm::vec2 sample_box_filter(glm::vec2 u, float radius) { return (2.0f * u - 1.0f) * radius; }

float box_filter_pdf(glm::vec2 p, float radius) {
  if (std::abs(p.x) > radius || std::abs(p.y) > radius) return 0.0f;
  return 0.25f / (radius * radius);
}

float sample_tent(float u, float radius) {
  if (u < 0.5f) return radius * (std::sqrt(2.0f * u) - 1.0f);
  return radius * (1.0f - std::sqrt(2.0f - 2.0f * u));
}

glm::vec2 sample_tent_filter(glm::vec2 u, float radius) {
  return {sample_tent(u.x, radius), sample_tent(u.y, radius)};
}

float tent_pdf(float x, float radius) {
  return std::max(radius - std::abs(x), 0.0f) / (radius * radius);
}

float tent_filter_pdf(glm::vec2 p, float radius) {
  return tent_pdf(p.x, radius) * tent_pdf(p.y, radius);
}

float sample_gaussian(float u, float sigma, float radius) {
  float a = erf_approx(radius / (sigma * sample_sqrt2));
  float x = sigma * sample_sqrt2 * erf_inv((2.0f * u - 1.0f) * a);
  return std::clamp(x, -radius, radius);
}

glm::vec2 sample_gaussian_filter(glm::vec2 u, float sigma, float radius) {
  return {sample_gaussian(u.x, sigma, radius), sample_gaussian(u.y, sigma, radius)};
}

float gaussian_pdf(float x, float sigma, float radius) {
  if (std::abs(x) > radius) return 0.0f;
  float a = erf_approx(radius / (sigma * sample_sqrt2));
  float s = x / sigma;
  return std::exp(-0.5f * s * s) / (sigma * sample_sqrt_two_pi * a);
}

float gaussian_filter_pdf(glm::vec2 p, float sigma, float radius) {
  return gaussian_pdf(p.x, sigma, radius) * gaussian_pdf(p.y, sigma, radius);
}

// ---- Disk and directions ------------------------------------------------------------

glm::vec2 concentric_polar(glm::vec2 u) {
  glm::vec2 o = 2.0f * u - 1.0f;
  if (o.x == 0.0f && o.y == 0.0f) return glm::vec2(0.0f);
  if (std::abs(o.x) > std::abs(o.y)) return {o.x, 0.25f * pi * (o.y / o.x)};
  return {o.y, 0.5f * pi - 0.25f * pi * (o.x / o.y)};
}

glm::vec2 sample_uniform_disk_concentric(glm::vec2 u) {
  glm::vec2 polar = concentric_polar(u);
  return polar.x * glm::vec2(std::cos(polar.y), std::sin(polar.y));
}

glm::vec3 spherical_direction(float sin_theta, float cos_theta, float phi) {
  return {sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta};
}

glm::vec3 sample_cosine_hemisphere(glm::vec2 u) {
  glm::vec2 polar = concentric_polar(u);
  float r = polar.x;
  float z = std::sqrt(std::max(0.0f, (1.0f - r) * (1.0f + r)));
  return {r * std::cos(polar.y), r * std::sin(polar.y), z};
}

float cosine_hemisphere_pdf(float cos_theta) { return std::max(cos_theta, 0.0f) / pi; }

float sample_expm1(float x) {
  if (std::abs(x) >= 0.5f) return std::exp(x) - 1.0f;
  float s = 1.0f + 0.111111111f * x;
  s = 1.0f + 0.125f * x * s;
  s = 1.0f + 0.142857143f * x * s;
  s = 1.0f + 0.166666667f * x * s;
  s = 1.0f + 0.2f * x * s;
  s = 1.0f + 0.25f * x * s;
  s = 1.0f + 0.333333333f * x * s;
  s = 1.0f + 0.5f * x * s;
  return x * s;
}

float sample_log(float u) {
  float v = 1.0f - u;
  if (v >= 0.125f) return std::log(std::max(u, 1e-30f));
  float s = 0.142857143f + 0.125f * v;
  s = 0.166666667f + v * s;
  s = 0.2f + v * s;
  s = 0.25f + v * s;
  s = 0.333333333f + v * s;
  s = 0.5f + v * s;
  s = 1.0f + v * s;
  return -v * s;
}

glm::vec3 sample_power_cosine(glm::vec2 u, float exponent) {
  float one_minus_cos = -sample_expm1(sample_log(u.x) / (exponent + 1.0f));
  float cos_theta = 1.0f - one_minus_cos;
  float sin_theta = std::sqrt(std::max(0.0f, one_minus_cos * (2.0f - one_minus_cos)));
  return spherical_direction(sin_theta, cos_theta, two_pi * u.y);
}

float power_cosine_pdf(float cos_theta, float exponent) {
  if (cos_theta <= 0.0f) return 0.0f;
  return (exponent + 1.0f) / two_pi * std::exp(exponent * sample_log(cos_theta));
}

glm::vec3 sample_uniform_sphere(glm::vec2 u) {
  float z = 1.0f - 2.0f * u.x;
  float r = std::sqrt(std::max(0.0f, (1.0f - z) * (1.0f + z)));
  return spherical_direction(r, z, two_pi * u.y);
}

float uniform_sphere_pdf() { return 1.0f / (4.0f * pi); }

glm::vec3 sample_uniform_cone(glm::vec2 u, float cos_theta_max) {
  float one_minus_cos = u.x * (1.0f - cos_theta_max);
  float cos_theta = 1.0f - one_minus_cos;
  float sin_theta = std::sqrt(std::max(0.0f, one_minus_cos * (2.0f - one_minus_cos)));
  return spherical_direction(sin_theta, cos_theta, two_pi * u.y);
}

float uniform_cone_pdf(float cos_theta_max) { return 1.0f / (two_pi * (1.0f - cos_theta_max)); }

// ---- Triangle -----------------------------------------------------------------------

glm::vec2 sample_uniform_triangle(glm::vec2 u) {
  float b0;
  float b1;
  if (u.x < u.y) {
    b0 = u.x / 2.0f;
    b1 = u.y - b0;
  } else {
    b1 = u.y / 2.0f;
    b0 = u.x - b1;
  }
  return {b0, b1};
}

// ---- Frames -------------------------------------------------------------------------

void make_frame(glm::vec3 n, glm::vec3& t, glm::vec3& b) {
  float s = n.z >= 0.0f ? 1.0f : -1.0f;
  float a = -1.0f / (s + n.z);
  float c = n.x * n.y * a;
  t = glm::vec3(1.0f + s * n.x * n.x * a, s * c, -s * n.x);
  b = glm::vec3(c, s + n.y * n.y * a, -n.y);
}

glm::vec3 to_world(glm::vec3 local, glm::vec3 n) {
  glm::vec3 t;
  glm::vec3 b;
  make_frame(n, t, b);
  return local.x * t + local.y * b + local.z * n;
}

// ---- Lens ---------------------------------------------------------------------------

glm::vec2 sample_thin_lens(glm::vec2 u, float aperture_radius) {
  return aperture_radius * sample_uniform_disk_concentric(u);
}

} // namespace vkray::cpu
