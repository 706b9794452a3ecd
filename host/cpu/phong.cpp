// phong.cpp — see phong.h; follows shaders/lib/phong.glsl line by line.
#include "cpu/phong.h"

#include "cpu/sampling.h"

namespace vkray::cpu {

glm::vec3 phong_mirror(glm::vec3 wo) { return {-wo.x, -wo.y, wo.z}; }

float phong_lobe(glm::vec3 wo, glm::vec3 wi, float exponent) {
  if (wi.z <= 0.0f) return 0.0f;
  float cos_alpha = glm::dot(phong_mirror(wo), wi);
  return (exponent + 2.0f) / (exponent + 1.0f) * power_cosine_pdf(cos_alpha, exponent);
}

float phong_lobe_pdf(glm::vec3 wo, glm::vec3 wi, float exponent) {
  if (wi.z <= 0.0f) return 0.0f;
  return power_cosine_pdf(glm::dot(phong_mirror(wo), wi), exponent);
}

glm::vec3 phong_lobe_sample(glm::vec3 wo, float exponent, glm::vec2 u) {
  return to_world(sample_power_cosine(u, exponent), phong_mirror(wo));
}

float blinn_phong_lobe(glm::vec3 wo, glm::vec3 wi, float exponent) {
  if (wo.z <= 0.0f || wi.z <= 0.0f) return 0.0f;
  glm::vec3 wh = glm::normalize(wo + wi);
  return (exponent + 8.0f) / (4.0f * (exponent + 1.0f)) * power_cosine_pdf(wh.z, exponent);
}

float blinn_phong_lobe_pdf(glm::vec3 wo, glm::vec3 wi, float exponent) {
  if (wo.z <= 0.0f || wi.z <= 0.0f) return 0.0f;
  glm::vec3 wh = glm::normalize(wo + wi);
  return power_cosine_pdf(wh.z, exponent) / (4.0f * glm::dot(wo, wh));
}

glm::vec3 blinn_phong_lobe_sample(glm::vec3 wo, float exponent, glm::vec2 u) {
  glm::vec3 wh = sample_power_cosine(u, exponent);
  return 2.0f * glm::dot(wo, wh) * wh - wo;
}

} // namespace vkray::cpu
