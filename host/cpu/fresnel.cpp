// fresnel.cpp — see fresnel.h; follows shaders/lib/fresnel.glsl line by line
// (Pharr, Jakob, Humphreys, PBR 4th ed. 9.3; Schlick 1994; pbrt-v3 FrConductor).
#include "cpu/fresnel.h"

#include <algorithm>
#include <cmath>

namespace vkray::cpu {

float fresnel_dielectric(float cos_i, float eta) {
  float sin2_t = (1.0f - cos_i * cos_i) / (eta * eta);
  if (sin2_t >= 1.0f) return 1.0f;
  float cos_t = std::sqrt(1.0f - sin2_t);
  float r_parallel = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  float r_perpendicular = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  return 0.5f * (r_parallel * r_parallel + r_perpendicular * r_perpendicular);
}

float fresnel_schlick(float cos_i, float eta) {
  float sin2_t = (1.0f - cos_i * cos_i) / (eta * eta);
  if (sin2_t >= 1.0f) return 1.0f;
  float r0 = (eta - 1.0f) / (eta + 1.0f);
  r0 *= r0;
  float c = eta >= 1.0f ? cos_i : std::sqrt(1.0f - sin2_t);
  float m = 1.0f - c;
  return r0 + (1.0f - r0) * m * m * m * m * m;
}

glm::vec3 fresnel_schlick_rgb(float cos_i, glm::vec3 f0) {
  float m = std::clamp(1.0f - cos_i, 0.0f, 1.0f);
  float m5 = m * m * m * m * m;
  return f0 + (glm::vec3(1.0f) - f0) * m5;
}

glm::vec3 fresnel_conductor(float cos_i, glm::vec3 eta, glm::vec3 k) {
  float cos2 = cos_i * cos_i;
  float sin2 = 1.0f - cos2;
  glm::vec3 eta2 = eta * eta, k2 = k * k;
  glm::vec3 t0 = eta2 - k2 - glm::vec3(sin2);
  glm::vec3 a2b2 = glm::sqrt(t0 * t0 + 4.0f * eta2 * k2);
  glm::vec3 t1 = a2b2 + glm::vec3(cos2);
  glm::vec3 a = glm::sqrt(0.5f * (a2b2 + t0));
  glm::vec3 t2 = 2.0f * cos_i * a;
  glm::vec3 rs = (t1 - t2) / (t1 + t2);
  glm::vec3 t3 = cos2 * a2b2 + glm::vec3(sin2 * sin2);
  glm::vec3 t4 = t2 * sin2;
  glm::vec3 rp = rs * (t3 - t4) / (t3 + t4);
  return 0.5f * (rp + rs);
}

bool refract_direction(glm::vec3 d, glm::vec3 n, float eta, glm::vec3& refracted) {
  float cos_i = -glm::dot(n, d);
  float sin2_t = eta * eta * (1.0f - cos_i * cos_i);
  refracted = glm::vec3(0);
  if (sin2_t >= 1.0f) return false;
  float cos_t = std::sqrt(1.0f - sin2_t);
  refracted = glm::normalize(eta * d + (eta * cos_i - cos_t) * n);
  return true;
}

} // namespace vkray::cpu
