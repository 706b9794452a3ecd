// phong.glsl — the specular lobes of the normalized ("modified") Phong and
// Blinn-Phong BRDFs: value, pdf and sampling of each, wo above the horizon.
// lib/bsdf.glsl adds the Lambert lobe and mixes them. C++ twin:
// host/cpu/phong.cpp (same names, same order of operations).
//
// cos^n is exp(n sample_log(cos)) as in power_cosine_pdf: a GPU's pow loses
// the peak of a narrow lobe.
#ifndef VKRAY_LIB_PHONG_GLSL
#define VKRAY_LIB_PHONG_GLSL

#include "lib/constants.glsl"
#include "lib/sampling.glsl"

/// wo mirrored about the normal z.
vec3 phong_mirror(vec3 wo) {
  return vec3(-wo.x, -wo.y, wo.z);
}

/// The modified Phong lobe (Lafortune and Willems, "Using the Modified Phong
/// Reflectance Model for Physically Based Rendering", Tech. Rep. CW 197, KU
/// Leuven, 1994): (n + 2) / (2 pi) cos^n(alpha), alpha between wi and the
/// mirror direction of wo, which reflects at most all of the light; 0 when
/// wi is below the horizon.
float phong_lobe(vec3 wo, vec3 wi, float exponent) {
  if (wi.z <= 0.0) return 0.0;
  float cos_alpha = dot(phong_mirror(wo), wi);
  return (exponent + 2.0) / (exponent + 1.0) * power_cosine_pdf(cos_alpha, exponent);
}

/// The lobe's sampling density, (n + 1) / (2 pi) cos^n(alpha) about the
/// mirror direction (Lafortune and Willems 1994, section 4); directions it
/// sends below the horizon are lost, so it integrates to less than 1 there.
float phong_lobe_pdf(vec3 wo, vec3 wi, float exponent) {
  if (wi.z <= 0.0) return 0.0;
  return power_cosine_pdf(dot(phong_mirror(wo), wi), exponent);
}

/// A direction drawn from cos^n about the mirror direction (may lie below
/// the horizon, where the BRDF is 0).
vec3 phong_lobe_sample(vec3 wo, float exponent, vec2 u) {
  return to_world(sample_power_cosine(u, exponent), phong_mirror(wo));
}

/// The Blinn-Phong lobe (Blinn, "Models of Light Reflection for Computer
/// Synthesized Pictures", SIGGRAPH 1977) with the (n + 8) / (8 pi)
/// normalization (Akenine-Moller, Haines, Hoffman, "Real-Time Rendering",
/// 3rd ed., eq. 7.47): (n + 8) / (8 pi) cos^n(theta_h), h the half vector.
float blinn_phong_lobe(vec3 wo, vec3 wi, float exponent) {
  if (wo.z <= 0.0 || wi.z <= 0.0) return 0.0;
  vec3 wh = normalize(wo + wi);
  return (exponent + 8.0) / (4.0 * (exponent + 1.0)) * power_cosine_pdf(wh.z, exponent);
}

/// The density of blinn_phong_lobe_sample: the half vector's (n + 1) / (2 pi)
/// cos^n(theta_h) times dwh / dwi = 1 / (4 wo . wh) (Walter et al. 2007,
/// eq. 14; pbrt-v3's Blinn distribution).
float blinn_phong_lobe_pdf(vec3 wo, vec3 wi, float exponent) {
  if (wo.z <= 0.0 || wi.z <= 0.0) return 0.0;
  vec3 wh = normalize(wo + wi);
  return power_cosine_pdf(wh.z, exponent) / (4.0 * dot(wo, wh));
}

/// wo reflected about a half vector drawn from cos^n(theta_h) (may lie below
/// the horizon).
vec3 blinn_phong_lobe_sample(vec3 wo, float exponent, vec2 u) {
  vec3 wh = sample_power_cosine(u, exponent);
  return 2.0 * dot(wo, wh) * wh - wo;
}

#endif
