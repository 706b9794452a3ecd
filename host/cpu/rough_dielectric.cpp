// rough_dielectric.cpp — see rough_dielectric.h; follows
// shaders/lib/rough_dielectric.glsl line by line (Walter et al. 2007).
#include "cpu/rough_dielectric.h"

#include <cmath>

#include "cpu/fresnel.h"
#include "cpu/microfacet.h"

namespace vkray::cpu {

glm::vec3 rough_dielectric_half_vector(glm::vec3 wo, glm::vec3 wi, float eta) {
  float etap = wi.z > 0.0f ? 1.0f : eta;
  glm::vec3 wm = wo + etap * wi;
  if (wi.z == 0.0f || glm::dot(wm, wm) == 0.0f) return glm::vec3(0.0f);
  wm = glm::normalize(wm);
  if (wm.z < 0.0f) wm = -wm;
  if (glm::dot(wm, wi) * wi.z < 0.0f || glm::dot(wm, wo) < 0.0f) return glm::vec3(0.0f);
  return wm;
}

float rough_dielectric_eval(glm::vec3 wo, glm::vec3 wi, float alpha, float eta) {
  glm::vec3 wm = rough_dielectric_half_vector(wo, wi, eta);
  if (wm.z == 0.0f) return 0.0f;
  float cos_o = wo.z;
  float cos_i = wi.z;
  float f = fresnel_dielectric(glm::dot(wo, wm), eta);
  float dg = ggx_d(wm, alpha) * ggx_g(wo, wi, alpha);
  if (cos_i > 0.0f) return dg * f / (4.0f * cos_o * cos_i);
  float wi_m = glm::dot(wi, wm);
  float wo_m = glm::dot(wo, wm);
  float denom = wi_m + wo_m / eta;
  denom = denom * denom * cos_i * cos_o;
  return dg * (1.0f - f) * std::abs(wi_m * wo_m / denom) / (eta * eta);
}

float rough_dielectric_pdf(glm::vec3 wo, glm::vec3 wi, float alpha, float eta) {
  glm::vec3 wm = rough_dielectric_half_vector(wo, wi, eta);
  if (wm.z == 0.0f) return 0.0f;
  float wo_m = glm::dot(wo, wm);
  float f = fresnel_dielectric(wo_m, eta);
  float pdf_wm = ggx_visible_normal_pdf(wo, wm, alpha);
  if (wi.z > 0.0f) return pdf_wm / (4.0f * wo_m) * f;
  float wi_m = glm::dot(wi, wm);
  float denom = wi_m + wo_m / eta;
  return pdf_wm * std::abs(wi_m) / (denom * denom) * (1.0f - f);
}

glm::vec3 rough_dielectric_sample(glm::vec3 wo, float alpha, float eta, float u_lobe,
                                  glm::vec2 u) {
  glm::vec3 wm = ggx_sample_visible_normal(wo, alpha, u);
  float wo_m = glm::dot(wo, wm);
  float f = fresnel_dielectric(wo_m, eta);
  if (u_lobe < f) {
    glm::vec3 wi = reflect_about(wo, wm);
    return wi.z > 0.0f ? wi : glm::vec3(0.0f);
  }
  glm::vec3 wi;
  if (!refract_direction(-wo, wm, 1.0f / eta, wi) || wi.z >= 0.0f) return glm::vec3(0.0f);
  return wi;
}

} // namespace vkray::cpu
