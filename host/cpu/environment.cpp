// environment.cpp — see environment.h; follows shaders/lib/environment.glsl.
#include "cpu/environment.h"

#include <algorithm>
#include <cmath>

#include "core/constants.h"
#include "core/fast_math.h"
#include "cpu/sampling.h"

namespace vkray::cpu {

float environment_cdf(std::span<const float> cdf, uint32_t i) {
  return i < cdf.size() ? cdf[i] : 0.0f;
}

float environment_u(glm::vec3 d) {
  float u = 0.5f + fast_atan2(d.x, -d.z) / two_pi;
  return std::clamp(u, 0.0f, 1.0f);
}

glm::vec3 environment_direction(float u, float z) {
  float phi = two_pi * (u - 0.5f);
  float r = std::sqrt(std::max(0.0f, (1.0f - z) * (1.0f + z)));
  return {r * std::sin(phi), z, -r * std::cos(phi)};
}

uint32_t environment_search(std::span<const float> cdf, uint32_t offset, uint32_t n, float x) {
  uint32_t lo = 0;
  uint32_t size = n;
  for (uint32_t step = 0; step < ENVIRONMENT_SEARCH_STEPS; ++step) {
    uint32_t left = size >> 1u;
    uint32_t mid = lo + left;
    if (environment_cdf(cdf, offset + mid) <= x) {
      lo = mid;
      size -= left;
    } else {
      size = left;
    }
  }
  return lo;
}

EnvironmentSample sample_environment(const EnvironmentData& env, std::span<const float> cdf,
                                     glm::vec2 u) {
  uint32_t w = env.columns;
  uint32_t h = env.rows;
  glm::vec2 s = glm::min(u, glm::vec2(sample_one_minus_epsilon));
  // row by the marginal CDF, and where in it
  uint32_t mo = env.marginal_offset;
  uint32_t j = environment_search(cdf, mo, h, s.y);
  float m0 = environment_cdf(cdf, mo + j);
  float m1 = environment_cdf(cdf, mo + j + 1u);
  float fy = (s.y - m0) / (m1 - m0);
  // column by the row's conditional CDF
  uint32_t co = env.conditional_offset + j * (w + 1u);
  uint32_t i = environment_search(cdf, co, w, s.x);
  float c0 = environment_cdf(cdf, co + i);
  float c1 = environment_cdf(cdf, co + i + 1u);
  float fx = (s.x - c0) / (c1 - c0);
  // uniform in solid angle inside the cell: z linear between the row bounds
  uint32_t bo = env.row_bounds_offset;
  float z0 = environment_cdf(cdf, bo + j);
  float z1 = environment_cdf(cdf, bo + j + 1u);
  float z = z0 + fy * (z1 - z0);
  z = std::clamp(z, z0, z1);
  float uu = (float(i) + fx) / float(w);
  float v = 0.5f + fast_asin(z) / pi;
  EnvironmentSample es;
  es.direction = environment_direction(uu, z);
  es.pdf = environment_cdf(cdf, env.pdf_offset + j * w + i);
  es.uv = glm::vec2(uu, std::clamp(v, 0.0f, 1.0f));
  es.cell = glm::uvec2(i, j);
  return es;
}

glm::uvec2 environment_cell(const EnvironmentData& env, std::span<const float> cdf, glm::vec3 d) {
  uint32_t w = env.columns;
  uint32_t h = env.rows;
  float z = std::clamp(d.y, -1.0f, 1.0f);
  uint32_t j = environment_search(cdf, env.row_bounds_offset, h, z);
  uint32_t i = std::min(uint32_t(environment_u(d) * float(w)), w - 1u);
  return {i, j};
}

float environment_pdf(const EnvironmentData& env, std::span<const float> cdf, glm::vec3 d) {
  glm::uvec2 cell = environment_cell(env, cdf, d);
  return environment_cdf(cdf, env.pdf_offset + cell.y * env.columns + cell.x);
}

} // namespace vkray::cpu
