// bsdf.h — C++ twin of shaders/lib/bsdf.glsl: the path tracer's BSDFs
// (Lambert, CSE167 glossy, modified Phong, Blinn-Phong, GGX conductor, smooth
// and rough dielectric, glTF metallic-roughness), each with eval, pdf and
// sample, in the local shading frame (z = normal, wo and wi pointing away).
// Reflection models are two-sided; the dielectrics read wo.z < 0 as inside
// (relative index 1 / ior). Type tags: shared/bsdf_layout.h. Same names,
// fields and order of operations as the GLSL.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "shared/bsdf_layout.h"

namespace vkray::cpu {

/// A surface's scattering, built per hit (the GLSL struct's twin).
struct Bsdf {
  uint32_t type = BSDF_LAMBERT;  ///< BSDF_*
  glm::vec3 albedo{0.0f};        ///< diffuse reflectance; base colour for metallic-roughness
  glm::vec3 specular{0.0f};      ///< Phong ks, glossy mirror colour, conductor tint
  float exponent = 0.0f;         ///< Phong / Blinn-Phong n
  float alpha = 0.0f;            ///< GGX roughness (metallic-roughness: roughness^2)
  float ior = 1.5f;              ///< dielectric index, inside / outside
  glm::vec3 eta{0.0f};           ///< conductor index, real part
  glm::vec3 k{0.0f};             ///< conductor index, imaginary part
  float metallic = 0.0f;         ///< metallic-roughness
  float sigma = 0.0f;            ///< glossy: probability of the mirror
};

/// One sampled direction: weight = f |cos| / pdf (non-delta) or the delta
/// lobe's reflectance over its probability; pdf per steradian or the delta
/// lobe's discrete probability. pdf 0: no sample.
struct BsdfSample {
  glm::vec3 wi{0.0f};
  glm::vec3 weight{0.0f};
  float pdf = 0.0f;
  bool delta = false;
};

// ---- Properties ------------------------------------------------------------

/// The mean of a colour's channels: the lobe weights of the mixtures.
float bsdf_average(glm::vec3 c);
/// A microfacet type whose alpha (< BSDF_SMOOTH_ALPHA) makes it a delta lobe.
bool bsdf_is_smooth(const Bsdf& b);
/// Only delta lobes: eval and pdf are 0 everywhere, NEE can skip the light.
bool bsdf_is_delta(const Bsdf& b);
/// wi may lie on the other side of the surface from wo.
bool bsdf_has_transmission(const Bsdf& b);
/// max(alpha, BSDF_SMOOTH_ALPHA), the metallic-roughness GGX alpha.
float bsdf_mr_alpha(const Bsdf& b);
/// mix(0.04, albedo, metallic), the metallic-roughness Schlick F0 (glTF 2.0 appendix B).
glm::vec3 bsdf_mr_f0(const Bsdf& b);
/// The probability of the specular lobe of Phong, Blinn-Phong or metallic-roughness.
float bsdf_specular_probability(const Bsdf& b, glm::vec3 wo);

// ---- The upper copy (wo.z > 0; eta = n_transmitted / n_incident) ---------------

glm::vec3 bsdf_eval_upper(const Bsdf& b, glm::vec3 wo, glm::vec3 wi, float eta);
float bsdf_pdf_upper(const Bsdf& b, glm::vec3 wo, glm::vec3 wi, float eta);
glm::vec3 bsdf_sample_upper_direction(const Bsdf& b, glm::vec3 wo, float eta, float u_lobe,
                                      glm::vec2 u);

// ---- Public interface ------------------------------------------------------------

/// f(wo, wi) without the cosine; 0 for delta lobes.
glm::vec3 bsdf_eval(const Bsdf& b, glm::vec3 wo, glm::vec3 wi);
/// The solid-angle pdf with which bsdf_sample draws wi (its non-delta part).
float bsdf_pdf(const Bsdf& b, glm::vec3 wo, glm::vec3 wi);
/// Draws wi for wo: u_lobe picks the lobe (delta or not), u the direction.
BsdfSample bsdf_sample(const Bsdf& b, glm::vec3 wo, float u_lobe, glm::vec2 u);

} // namespace vkray::cpu
