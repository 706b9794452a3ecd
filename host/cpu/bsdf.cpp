// bsdf.cpp — see bsdf.h; follows shaders/lib/bsdf.glsl line by line (papers
// there and in microfacet.h, phong.h, rough_dielectric.h).
#include "cpu/bsdf.h"

#include <algorithm>
#include <cmath>

#include "core/constants.h"
#include "cpu/fresnel.h"
#include "cpu/microfacet.h"
#include "cpu/phong.h"
#include "cpu/rough_dielectric.h"
#include "cpu/sampling.h"

namespace vkray::cpu {

// ---- Properties ------------------------------------------------------------

float bsdf_average(glm::vec3 c) { return (c.x + c.y + c.z) / 3.0f; }

bool bsdf_is_smooth(const Bsdf& b) {
  return (b.type == BSDF_CONDUCTOR || b.type == BSDF_ROUGH_DIELECTRIC) &&
         b.alpha < BSDF_SMOOTH_ALPHA;
}

bool bsdf_is_delta(const Bsdf& b) {
  if (b.type == BSDF_DIELECTRIC) return true;
  if (b.type == BSDF_GLOSSY) return b.sigma >= 1.0f;
  return bsdf_is_smooth(b);
}

bool bsdf_has_transmission(const Bsdf& b) {
  return b.type == BSDF_DIELECTRIC || b.type == BSDF_ROUGH_DIELECTRIC;
}

float bsdf_mr_alpha(const Bsdf& b) { return std::max(b.alpha, BSDF_SMOOTH_ALPHA); }

glm::vec3 bsdf_mr_f0(const Bsdf& b) {
  return glm::mix(glm::vec3(BSDF_DIELECTRIC_F0), b.albedo, b.metallic);
}

float bsdf_specular_probability(const Bsdf& b, glm::vec3 wo) {
  glm::vec3 spec = b.specular;
  glm::vec3 diff = b.albedo;
  if (b.type == BSDF_METALLIC_ROUGHNESS) {
    spec = fresnel_schlick_rgb(wo.z, bsdf_mr_f0(b));
    diff = b.albedo * (1.0f - b.metallic);
  }
  float ws = bsdf_average(spec);
  float sum = ws + bsdf_average(diff);
  return sum > 0.0f ? ws / sum : 1.0f;
}

// ---- The upper copy ------------------------------------------------------------

glm::vec3 bsdf_eval_upper(const Bsdf& b, glm::vec3 wo, glm::vec3 wi, float eta) {
  if (bsdf_is_smooth(b)) return glm::vec3(0.0f);
  if (b.type == BSDF_ROUGH_DIELECTRIC)
    return glm::vec3(rough_dielectric_eval(wo, wi, b.alpha, eta));
  if (b.type == BSDF_DIELECTRIC || wi.z <= 0.0f) return glm::vec3(0.0f);
  switch (b.type) {
  case BSDF_LAMBERT: return b.albedo / pi;
  case BSDF_GLOSSY: return (1.0f - b.sigma) * b.albedo / pi;
  case BSDF_PHONG: return b.albedo / pi + b.specular * phong_lobe(wo, wi, b.exponent);
  case BSDF_BLINN_PHONG: return b.albedo / pi + b.specular * blinn_phong_lobe(wo, wi, b.exponent);
  case BSDF_CONDUCTOR: {
    glm::vec3 wm = glm::normalize(wo + wi);
    glm::vec3 f = fresnel_conductor(glm::dot(wo, wm), b.eta, b.k);
    return b.specular * f * ggx_reflection(wo, wi, b.alpha);
  }
  case BSDF_METALLIC_ROUGHNESS: {
    glm::vec3 wm = glm::normalize(wo + wi);
    glm::vec3 f = fresnel_schlick_rgb(glm::dot(wo, wm), bsdf_mr_f0(b));
    glm::vec3 diffuse = b.albedo * (1.0f - b.metallic) / pi;
    return diffuse + f * ggx_reflection(wo, wi, bsdf_mr_alpha(b));
  }
  }
  return glm::vec3(0.0f);
}

float bsdf_pdf_upper(const Bsdf& b, glm::vec3 wo, glm::vec3 wi, float eta) {
  if (bsdf_is_smooth(b)) return 0.0f;
  if (b.type == BSDF_ROUGH_DIELECTRIC) return rough_dielectric_pdf(wo, wi, b.alpha, eta);
  if (b.type == BSDF_DIELECTRIC || wi.z <= 0.0f) return 0.0f;
  float diffuse = cosine_hemisphere_pdf(wi.z);
  switch (b.type) {
  case BSDF_LAMBERT: return diffuse;
  case BSDF_GLOSSY: return (1.0f - b.sigma) * diffuse;
  case BSDF_PHONG: {
    float ps = bsdf_specular_probability(b, wo);
    return ps * phong_lobe_pdf(wo, wi, b.exponent) + (1.0f - ps) * diffuse;
  }
  case BSDF_BLINN_PHONG: {
    float ps = bsdf_specular_probability(b, wo);
    return ps * blinn_phong_lobe_pdf(wo, wi, b.exponent) + (1.0f - ps) * diffuse;
  }
  case BSDF_CONDUCTOR: return ggx_reflection_pdf(wo, wi, b.alpha);
  case BSDF_METALLIC_ROUGHNESS: {
    float ps = bsdf_specular_probability(b, wo);
    return ps * ggx_reflection_pdf(wo, wi, bsdf_mr_alpha(b)) + (1.0f - ps) * diffuse;
  }
  }
  return 0.0f;
}

glm::vec3 bsdf_sample_upper_direction(const Bsdf& b, glm::vec3 wo, float eta, float u_lobe,
                                      glm::vec2 u) {
  switch (b.type) {
  case BSDF_PHONG:
    if (u_lobe < bsdf_specular_probability(b, wo)) return phong_lobe_sample(wo, b.exponent, u);
    break;
  case BSDF_BLINN_PHONG:
    if (u_lobe < bsdf_specular_probability(b, wo))
      return blinn_phong_lobe_sample(wo, b.exponent, u);
    break;
  case BSDF_CONDUCTOR: return reflect_about(wo, ggx_sample_visible_normal(wo, b.alpha, u));
  case BSDF_ROUGH_DIELECTRIC: return rough_dielectric_sample(wo, b.alpha, eta, u_lobe, u);
  case BSDF_METALLIC_ROUGHNESS:
    if (u_lobe < bsdf_specular_probability(b, wo))
      return reflect_about(wo, ggx_sample_visible_normal(wo, bsdf_mr_alpha(b), u));
    break;
  }
  return sample_cosine_hemisphere(u);
}

// ---- Public interface ------------------------------------------------------------

glm::vec3 bsdf_eval(const Bsdf& b, glm::vec3 wo, glm::vec3 wi) {
  if (wo.z == 0.0f) return glm::vec3(0.0f);
  bool flip = wo.z < 0.0f;
  float eta = flip ? 1.0f / b.ior : b.ior;
  glm::vec3 s(1.0f, 1.0f, flip ? -1.0f : 1.0f);
  return bsdf_eval_upper(b, s * wo, s * wi, eta);
}

float bsdf_pdf(const Bsdf& b, glm::vec3 wo, glm::vec3 wi) {
  if (wo.z == 0.0f) return 0.0f;
  bool flip = wo.z < 0.0f;
  float eta = flip ? 1.0f / b.ior : b.ior;
  glm::vec3 s(1.0f, 1.0f, flip ? -1.0f : 1.0f);
  return bsdf_pdf_upper(b, s * wo, s * wi, eta);
}

BsdfSample bsdf_sample(const Bsdf& b, glm::vec3 wo, float u_lobe, glm::vec2 u) {
  BsdfSample r;
  if (wo.z == 0.0f) return r;
  bool flip = wo.z < 0.0f;
  float eta = flip ? 1.0f / b.ior : b.ior;
  glm::vec3 s(1.0f, 1.0f, flip ? -1.0f : 1.0f);
  glm::vec3 w = s * wo;
  if (b.type == BSDF_DIELECTRIC || (b.type == BSDF_ROUGH_DIELECTRIC && bsdf_is_smooth(b))) {
    // Fresnel picks reflection or refraction (pbrt-v4 DielectricBxDF)
    float f = fresnel_dielectric(w.z, eta);
    r.delta = true;
    if (u_lobe < f) {
      r.wi = phong_mirror(w);
      r.weight = glm::vec3(1.0f);
      r.pdf = f;
    } else if (refract_direction(-w, glm::vec3(0.0f, 0.0f, 1.0f), 1.0f / eta, r.wi)) {
      r.weight = glm::vec3(1.0f / (eta * eta)); // radiance scales by 1 / eta^2
      r.pdf = 1.0f - f;
    }
  } else if (b.type == BSDF_CONDUCTOR && bsdf_is_smooth(b)) {
    r.wi = phong_mirror(w);
    r.weight = b.specular * fresnel_conductor(w.z, b.eta, b.k);
    r.pdf = 1.0f;
    r.delta = true;
  } else if (b.type == BSDF_GLOSSY && u_lobe < b.sigma) {
    r.wi = phong_mirror(w);
    r.weight = b.specular;
    r.pdf = b.sigma;
    r.delta = true;
  } else {
    r.wi = bsdf_sample_upper_direction(b, w, eta, u_lobe, u);
    r.pdf = bsdf_pdf_upper(b, w, r.wi, eta);
    glm::vec3 f = bsdf_eval_upper(b, w, r.wi, eta);
    r.weight = r.pdf > 0.0f ? f * std::abs(r.wi.z) / r.pdf : glm::vec3(0.0f);
  }
  r.wi = s * r.wi;
  return r;
}

} // namespace vkray::cpu
