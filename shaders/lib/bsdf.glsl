// bsdf.glsl — the path tracer's BSDFs, each with eval, pdf and sample:
// Lambert, CSE167's glossy mirror-or-diffuse surface, modified Phong,
// Blinn-Phong, the GGX conductor, the smooth and the rough dielectric, and
// glTF's metallic-roughness model. Type tags: shared/bsdf_layout.h.
//
// Directions live in the local shading frame: z is the normal, wo and wi
// point away from the surface. Reflection models are two-sided (a wo below
// the surface sees the mirrored model); the dielectrics read wo.z < 0 as
// "inside", where the relative index flips to 1 / ior. Everything is done on
// the upper copy (wo.z > 0) and mirrored back. No rejection loops: the same
// work per call, deterministic in (u_lobe, u). The weight of a non-delta
// sample is eval |cos| / pdf of the whole mixture, so NEE and MIS see the
// same pdf the sampler used. C++ twin: host/cpu/bsdf.cpp (same names, same
// order of operations).
#ifndef VKRAY_LIB_BSDF_GLSL
#define VKRAY_LIB_BSDF_GLSL

#include "shared/bsdf_layout.h"
#include "lib/constants.glsl"
#include "lib/fresnel.glsl"
#include "lib/microfacet.glsl"
#include "lib/phong.glsl"
#include "lib/rough_dielectric.glsl"
#include "lib/sampling.glsl"

/// A surface's scattering, built per hit (not a buffer layout). Which fields
/// a type reads: shared/bsdf_layout.h.
struct Bsdf {
  uint type;      ///< BSDF_*
  vec3 albedo;    ///< diffuse reflectance; base colour for metallic-roughness
  vec3 specular;  ///< Phong ks, glossy mirror colour, conductor tint
  float exponent; ///< Phong / Blinn-Phong n
  float alpha;    ///< GGX roughness (metallic-roughness: roughness^2)
  float ior;      ///< dielectric index, inside / outside
  vec3 eta;       ///< conductor index, real part
  vec3 k;         ///< conductor index, imaginary part
  float metallic; ///< metallic-roughness
  float sigma;    ///< glossy: probability of the mirror
};

/// One sampled direction: weight = f |cos| / pdf (non-delta) or the delta
/// lobe's reflectance over its probability; pdf is per steradian (non-delta)
/// or the discrete probability of the delta lobe. pdf 0: no sample.
struct BsdfSample {
  vec3 wi;
  vec3 weight;
  float pdf;
  bool delta;
};

// ---- Properties ------------------------------------------------------------

/// The mean of a colour's channels: the lobe weights of the mixtures.
float bsdf_average(vec3 c) {
  return (c.x + c.y + c.z) / 3.0;
}

/// A microfacet type whose alpha makes it smooth (delta).
bool bsdf_is_smooth(Bsdf b) {
  return (b.type == BSDF_CONDUCTOR || b.type == BSDF_ROUGH_DIELECTRIC) &&
         b.alpha < BSDF_SMOOTH_ALPHA;
}

/// Only delta lobes: eval and pdf are 0 everywhere, NEE can skip the light.
bool bsdf_is_delta(Bsdf b) {
  if (b.type == BSDF_DIELECTRIC) return true;
  if (b.type == BSDF_GLOSSY) return b.sigma >= 1.0;
  return bsdf_is_smooth(b);
}

/// Transmits: wi may lie on the other side of the surface from wo.
bool bsdf_has_transmission(Bsdf b) {
  return b.type == BSDF_DIELECTRIC || b.type == BSDF_ROUGH_DIELECTRIC;
}

/// The metallic-roughness GGX alpha, kept off the smooth limit.
float bsdf_mr_alpha(Bsdf b) {
  return max(b.alpha, BSDF_SMOOTH_ALPHA);
}

/// The metallic-roughness Schlick F0 (glTF 2.0, appendix B).
vec3 bsdf_mr_f0(Bsdf b) {
  return mix(vec3(BSDF_DIELECTRIC_F0), b.albedo, b.metallic);
}

/// Probability of sampling the specular lobe of a two-lobe model (Phong,
/// Blinn-Phong, metallic-roughness) for wo above: the lobes' albedo weights,
/// the metallic-roughness specular one by Schlick at wo.
float bsdf_specular_probability(Bsdf b, vec3 wo) {
  vec3 spec = b.specular;
  vec3 diff = b.albedo;
  if (b.type == BSDF_METALLIC_ROUGHNESS) {
    spec = fresnel_schlick_rgb(wo.z, bsdf_mr_f0(b));
    diff = b.albedo * (1.0 - b.metallic);
  }
  float ws = bsdf_average(spec);
  float sum = ws + bsdf_average(diff);
  return sum > 0.0 ? ws / sum : 1.0;
}

// ---- The upper copy (wo.z > 0; eta = n_transmitted / n_incident) ---------------

/// f(wo, wi), no cosine, delta lobes excluded.
vec3 bsdf_eval_upper(Bsdf b, vec3 wo, vec3 wi, float eta) {
  if (bsdf_is_smooth(b)) return vec3(0.0);
  if (b.type == BSDF_ROUGH_DIELECTRIC) return vec3(rough_dielectric_eval(wo, wi, b.alpha, eta));
  if (b.type == BSDF_DIELECTRIC || wi.z <= 0.0) return vec3(0.0);
  switch (b.type) {
  case BSDF_LAMBERT: return b.albedo / PI;
  case BSDF_GLOSSY: return (1.0 - b.sigma) * b.albedo / PI;
  case BSDF_PHONG: return b.albedo / PI + b.specular * phong_lobe(wo, wi, b.exponent);
  case BSDF_BLINN_PHONG: return b.albedo / PI + b.specular * blinn_phong_lobe(wo, wi, b.exponent);
  case BSDF_CONDUCTOR: {
    vec3 wm = normalize(wo + wi);
    vec3 f = fresnel_conductor(dot(wo, wm), b.eta, b.k);
    return b.specular * f * ggx_reflection(wo, wi, b.alpha);
  }
  case BSDF_METALLIC_ROUGHNESS: {
    vec3 wm = normalize(wo + wi);
    vec3 f = fresnel_schlick_rgb(dot(wo, wm), bsdf_mr_f0(b));
    vec3 diffuse = b.albedo * (1.0 - b.metallic) / PI;
    return diffuse + f * ggx_reflection(wo, wi, bsdf_mr_alpha(b));
  }
  }
  return vec3(0.0);
}

/// The solid-angle density of bsdf_sample_upper_direction's wi.
float bsdf_pdf_upper(Bsdf b, vec3 wo, vec3 wi, float eta) {
  if (bsdf_is_smooth(b)) return 0.0;
  if (b.type == BSDF_ROUGH_DIELECTRIC) return rough_dielectric_pdf(wo, wi, b.alpha, eta);
  if (b.type == BSDF_DIELECTRIC || wi.z <= 0.0) return 0.0;
  float diffuse = cosine_hemisphere_pdf(wi.z);
  switch (b.type) {
  case BSDF_LAMBERT: return diffuse;
  case BSDF_GLOSSY: return (1.0 - b.sigma) * diffuse;
  case BSDF_PHONG: {
    float ps = bsdf_specular_probability(b, wo);
    return ps * phong_lobe_pdf(wo, wi, b.exponent) + (1.0 - ps) * diffuse;
  }
  case BSDF_BLINN_PHONG: {
    float ps = bsdf_specular_probability(b, wo);
    return ps * blinn_phong_lobe_pdf(wo, wi, b.exponent) + (1.0 - ps) * diffuse;
  }
  case BSDF_CONDUCTOR: return ggx_reflection_pdf(wo, wi, b.alpha);
  case BSDF_METALLIC_ROUGHNESS: {
    float ps = bsdf_specular_probability(b, wo);
    return ps * ggx_reflection_pdf(wo, wi, bsdf_mr_alpha(b)) + (1.0 - ps) * diffuse;
  }
  }
  return 0.0;
}

/// A non-delta direction: the lobe picked by u_lobe, drawn from u. vec3(0)
/// or a direction below the horizon (reflection) is no sample.
vec3 bsdf_sample_upper_direction(Bsdf b, vec3 wo, float eta, float u_lobe, vec2 u) {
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

/// f(wo, wi) without the cosine; 0 for delta lobes.
vec3 bsdf_eval(Bsdf b, vec3 wo, vec3 wi) {
  if (wo.z == 0.0) return vec3(0.0);
  bool flip = wo.z < 0.0;
  float eta = flip ? 1.0 / b.ior : b.ior;
  vec3 s = vec3(1.0, 1.0, flip ? -1.0 : 1.0);
  return bsdf_eval_upper(b, s * wo, s * wi, eta);
}

/// The solid-angle pdf with which bsdf_sample draws wi (its non-delta part).
float bsdf_pdf(Bsdf b, vec3 wo, vec3 wi) {
  if (wo.z == 0.0) return 0.0;
  bool flip = wo.z < 0.0;
  float eta = flip ? 1.0 / b.ior : b.ior;
  vec3 s = vec3(1.0, 1.0, flip ? -1.0 : 1.0);
  return bsdf_pdf_upper(b, s * wo, s * wi, eta);
}

/// Draws wi for wo: u_lobe picks the lobe (delta or not), u the direction.
BsdfSample bsdf_sample(Bsdf b, vec3 wo, float u_lobe, vec2 u) {
  BsdfSample r;
  r.wi = vec3(0.0);
  r.weight = vec3(0.0);
  r.pdf = 0.0;
  r.delta = false;
  if (wo.z == 0.0) return r;
  bool flip = wo.z < 0.0;
  float eta = flip ? 1.0 / b.ior : b.ior;
  vec3 s = vec3(1.0, 1.0, flip ? -1.0 : 1.0);
  vec3 w = s * wo;
  if (b.type == BSDF_DIELECTRIC || (b.type == BSDF_ROUGH_DIELECTRIC && bsdf_is_smooth(b))) {
    // Fresnel picks reflection or refraction (pbrt-v4 DielectricBxDF)
    float f = fresnel_dielectric(w.z, eta);
    r.delta = true;
    if (u_lobe < f) {
      r.wi = phong_mirror(w);
      r.weight = vec3(1.0);
      r.pdf = f;
    } else if (refract_direction(-w, vec3(0.0, 0.0, 1.0), 1.0 / eta, r.wi)) {
      r.weight = vec3(1.0 / (eta * eta)); // radiance scales by 1 / eta^2
      r.pdf = 1.0 - f;
    }
  } else if (b.type == BSDF_CONDUCTOR && bsdf_is_smooth(b)) {
    r.wi = phong_mirror(w);
    r.weight = b.specular * fresnel_conductor(w.z, b.eta, b.k);
    r.pdf = 1.0;
    r.delta = true;
  } else if (b.type == BSDF_GLOSSY && u_lobe < b.sigma) {
    r.wi = phong_mirror(w);
    r.weight = b.specular;
    r.pdf = b.sigma;
    r.delta = true;
  } else {
    r.wi = bsdf_sample_upper_direction(b, w, eta, u_lobe, u);
    r.pdf = bsdf_pdf_upper(b, w, r.wi, eta);
    vec3 f = bsdf_eval_upper(b, w, r.wi, eta);
    r.weight = r.pdf > 0.0 ? f * abs(r.wi.z) / r.pdf : vec3(0.0);
  }
  r.wi = s * r.wi;
  return r;
}

#endif
