// microfacet.cpp — see microfacet.h; follows shaders/lib/microfacet.glsl line
// by line (Walter et al. 2007 eqs. 33-34; Heitz 2014 eq. 99; Heitz 2018).
#include "cpu/microfacet.h"

#include <algorithm>
#include <cmath>

#include "core/constants.h"

namespace vkray::cpu {

float ggx_d(glm::vec3 wm, float alpha) {
  if (wm.z <= 0.0f) return 0.0f;
  float a2 = alpha * alpha;
  float t = wm.x * wm.x + wm.y * wm.y + a2 * wm.z * wm.z;
  return a2 / (pi * t * t);
}

float ggx_lambda(glm::vec3 w, float alpha) {
  float z2 = w.z * w.z;
  if (z2 == 0.0f) return float_max;
  float a = alpha * alpha * (w.x * w.x + w.y * w.y) / z2;
  return a / (2.0f * (std::sqrt(1.0f + a) + 1.0f));
}

float ggx_g1(glm::vec3 w, float alpha) { return 1.0f / (1.0f + ggx_lambda(w, alpha)); }

float ggx_g(glm::vec3 wo, glm::vec3 wi, float alpha) {
  return 1.0f / (1.0f + ggx_lambda(wo, alpha) + ggx_lambda(wi, alpha));
}

glm::vec3 ggx_sample_visible_normal(glm::vec3 wo, float alpha, glm::vec2 u) {
  // section 3.2: transform the view direction to the hemisphere configuration
  glm::vec3 vh = glm::normalize(glm::vec3(alpha * wo.x, alpha * wo.y, wo.z));
  // section 4.1: orthonormal basis (with special case if cross product is zero)
  float lensq = vh.x * vh.x + vh.y * vh.y;
  glm::vec3 t1 = lensq > 0.0f ? glm::vec3(-vh.y, vh.x, 0.0f) * (1.0f / std::sqrt(lensq))
                              : glm::vec3(1.0f, 0.0f, 0.0f);
  glm::vec3 t2 = glm::cross(vh, t1);
  // section 4.2: parameterization of the projected area
  float r = std::sqrt(u.x);
  float phi = two_pi * u.y;
  float p1 = r * std::cos(phi);
  float p2 = r * std::sin(phi);
  float s = 0.5f * (1.0f + vh.z);
  p2 = (1.0f - s) * std::sqrt(std::max(0.0f, 1.0f - p1 * p1)) + s * p2;
  // section 4.3: reprojection onto the hemisphere
  glm::vec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0f, 1.0f - p1 * p1 - p2 * p2)) * vh;
  // section 3.4: transform the normal back to the ellipsoid configuration
  return glm::normalize(glm::vec3(alpha * nh.x, alpha * nh.y, std::max(0.0f, nh.z)));
}

float ggx_visible_normal_pdf(glm::vec3 wo, glm::vec3 wm, float alpha) {
  return ggx_g1(wo, alpha) * std::max(0.0f, glm::dot(wo, wm)) * ggx_d(wm, alpha) / wo.z;
}

glm::vec3 reflect_about(glm::vec3 wo, glm::vec3 wm) { return 2.0f * glm::dot(wo, wm) * wm - wo; }

float ggx_reflection_pdf(glm::vec3 wo, glm::vec3 wi, float alpha) {
  if (wo.z <= 0.0f || wi.z <= 0.0f) return 0.0f;
  glm::vec3 wm = glm::normalize(wo + wi);
  return ggx_g1(wo, alpha) * ggx_d(wm, alpha) / (4.0f * wo.z);
}

float ggx_reflection(glm::vec3 wo, glm::vec3 wi, float alpha) {
  if (wo.z <= 0.0f || wi.z <= 0.0f) return 0.0f;
  glm::vec3 wm = glm::normalize(wo + wi);
  return ggx_d(wm, alpha) * ggx_g(wo, wi, alpha) / (4.0f * wo.z * wi.z);
}

} // namespace vkray::cpu
