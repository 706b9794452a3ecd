// rough_dielectric.glsl — the GGX dielectric of Walter, Marschner, Li,
// Torrance, "Microfacet Models for Refraction through Rough Surfaces", EGSR
// 2007, in pbrt-v4's form (DielectricBxDF): reflection and transmission
// through microfacets, chosen by Fresnel, with the generalized half vector.
//
// wo lies above the horizon (wo.z > 0; lib/bsdf.glsl mirrors a wo from
// inside), eta = n_transmitted / n_incident across the interface as seen
// from wo. Transmitted radiance is scaled by 1 / eta^2 (pbrt-v4's
// TransportMode::Radiance), so refraction is not reciprocal. C++ twin:
// host/cpu/rough_dielectric.cpp (same names, same order of operations).
#ifndef VKRAY_LIB_ROUGH_DIELECTRIC_GLSL
#define VKRAY_LIB_ROUGH_DIELECTRIC_GLSL

#include "lib/fresnel.glsl"
#include "lib/microfacet.glsl"

/// The generalized half vector of wo and wi (Walter et al. 2007, eq. 16):
/// normalize(wo + etap wi), etap = 1 for reflection and eta for
/// transmission, turned to z >= 0; vec3(0) where it is undefined or faces
/// away from either direction (a back-facing microfacet).
vec3 rough_dielectric_half_vector(vec3 wo, vec3 wi, float eta) {
  float etap = wi.z > 0.0 ? 1.0 : eta;
  vec3 wm = wo + etap * wi;
  if (wi.z == 0.0 || dot(wm, wm) == 0.0) return vec3(0.0);
  wm = normalize(wm);
  if (wm.z < 0.0) wm = -wm;
  if (dot(wm, wi) * wi.z < 0.0 || dot(wm, wo) < 0.0) return vec3(0.0);
  return wm;
}

/// The BSDF (no cosine): D G F / (4 |wo.z wi.z|) for reflection (eq. 20) and
/// D G (1 - F) |wi.wm wo.wm| / (|wo.z wi.z| (wi.wm + wo.wm / eta)^2 eta^2)
/// for transmission (eq. 21, radiance scaled by 1 / eta^2).
float rough_dielectric_eval(vec3 wo, vec3 wi, float alpha, float eta) {
  vec3 wm = rough_dielectric_half_vector(wo, wi, eta);
  if (wm.z == 0.0) return 0.0;
  float cos_o = wo.z;
  float cos_i = wi.z;
  float f = fresnel_dielectric(dot(wo, wm), eta);
  float dg = ggx_d(wm, alpha) * ggx_g(wo, wi, alpha);
  if (cos_i > 0.0) return dg * f / (4.0 * cos_o * cos_i);
  float wi_m = dot(wi, wm);
  float wo_m = dot(wo, wm);
  float denom = wi_m + wo_m / eta;
  denom = denom * denom * cos_i * cos_o;
  return dg * (1.0 - f) * abs(wi_m * wo_m / denom) / (eta * eta);
}

/// The density of rough_dielectric_sample: the visible normal's density
/// times F (reflection) or 1 - F (transmission) times dwm / dwi, which is
/// 1 / (4 wo.wm) (eq. 14) or |wi.wm| / (wi.wm + wo.wm / eta)^2 (eq. 17).
float rough_dielectric_pdf(vec3 wo, vec3 wi, float alpha, float eta) {
  vec3 wm = rough_dielectric_half_vector(wo, wi, eta);
  if (wm.z == 0.0) return 0.0;
  float wo_m = dot(wo, wm);
  float f = fresnel_dielectric(wo_m, eta);
  float pdf_wm = ggx_visible_normal_pdf(wo, wm, alpha);
  if (wi.z > 0.0) return pdf_wm / (4.0 * wo_m) * f;
  float wi_m = dot(wi, wm);
  float denom = wi_m + wo_m / eta;
  return pdf_wm * abs(wi_m) / (denom * denom) * (1.0 - f);
}

/// A direction drawn with density rough_dielectric_pdf: a visible normal
/// (Heitz 2018), then reflection with probability F (u_lobe < F) or
/// refraction. vec3(0) where the reflection falls below the horizon.
vec3 rough_dielectric_sample(vec3 wo, float alpha, float eta, float u_lobe, vec2 u) {
  vec3 wm = ggx_sample_visible_normal(wo, alpha, u);
  float wo_m = dot(wo, wm);
  float f = fresnel_dielectric(wo_m, eta);
  if (u_lobe < f) {
    vec3 wi = reflect_about(wo, wm);
    return wi.z > 0.0 ? wi : vec3(0.0);
  }
  vec3 wi;
  if (!refract_direction(-wo, wm, 1.0 / eta, wi) || wi.z >= 0.0) return vec3(0.0);
  return wi;
}

#endif
