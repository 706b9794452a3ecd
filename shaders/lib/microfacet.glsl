// microfacet.glsl — the isotropic GGX (Trowbridge-Reitz) microfacet
// distribution: normal distribution D, Smith masking G, and sampling of the
// visible normals. Used by the conductor, the rough dielectric and the
// metallic-roughness BSDFs (lib/bsdf.glsl, lib/rough_dielectric.glsl).
//
// Directions are in the local shading frame, z = the macro normal. D and
// Lambda are written in x^2 + y^2 rather than 1 - z^2 or tan(theta), so a
// small alpha keeps its precision and no trigonometry is needed. C++ twin:
// host/cpu/microfacet.cpp (same names, same order of operations).
#ifndef VKRAY_LIB_MICROFACET_GLSL
#define VKRAY_LIB_MICROFACET_GLSL

#include "lib/constants.glsl"

/// GGX normal distribution (Walter, Marschner, Li, Torrance, "Microfacet
/// Models for Refraction through Rough Surfaces", EGSR 2007, eq. 33):
/// alpha^2 / (pi cos^4 (alpha^2 + tan^2)^2) = alpha^2 / (pi (x^2 + y^2 +
/// alpha^2 z^2)^2) for the unit microfacet normal wm; 0 below the horizon.
float ggx_d(vec3 wm, float alpha) {
  if (wm.z <= 0.0) return 0.0;
  float a2 = alpha * alpha;
  float t = wm.x * wm.x + wm.y * wm.y + a2 * wm.z * wm.z;
  return a2 / (PI * t * t);
}

/// Smith's Lambda for GGX (Walter et al. 2007, eq. 34; Heitz,
/// "Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs",
/// JCGT 3(2), 2014, eq. 72): (sqrt(1 + alpha^2 tan^2) - 1) / 2, written as
/// a / (2 (sqrt(1 + a) + 1)) with a = alpha^2 tan^2 to avoid cancellation.
/// Even in w.z, so it serves both sides of a dielectric.
float ggx_lambda(vec3 w, float alpha) {
  float z2 = w.z * w.z;
  if (z2 == 0.0) return FLOAT_MAX;
  float a = alpha * alpha * (w.x * w.x + w.y * w.y) / z2;
  return a / (2.0 * (sqrt(1.0 + a) + 1.0));
}

/// Smith's masking of one direction, 1 / (1 + Lambda).
float ggx_g1(vec3 w, float alpha) {
  return 1.0 / (1.0 + ggx_lambda(w, alpha));
}

/// Height-correlated Smith masking-shadowing (Heitz 2014, eq. 99):
/// 1 / (1 + Lambda(wo) + Lambda(wi)).
float ggx_g(vec3 wo, vec3 wi, float alpha) {
  return 1.0 / (1.0 + ggx_lambda(wo, alpha) + ggx_lambda(wi, alpha));
}

/// A microfacet normal visible from wo (wo.z > 0), drawn with density
/// ggx_visible_normal_pdf (Heitz, "Sampling the GGX Distribution of Visible
/// Normals", JCGT 7(4), 2018, listing 1): stretch wo to the hemisphere
/// configuration, sample the projected half disk, unstretch.
vec3 ggx_sample_visible_normal(vec3 wo, float alpha, vec2 u) {
  // section 3.2: transform the view direction to the hemisphere configuration
  vec3 vh = normalize(vec3(alpha * wo.x, alpha * wo.y, wo.z));
  // section 4.1: orthonormal basis (with special case if cross product is zero)
  float lensq = vh.x * vh.x + vh.y * vh.y;
  vec3 t1 = lensq > 0.0 ? vec3(-vh.y, vh.x, 0.0) * inversesqrt(lensq) : vec3(1.0, 0.0, 0.0);
  vec3 t2 = cross(vh, t1);
  // section 4.2: parameterization of the projected area
  float r = sqrt(u.x);
  float phi = TWO_PI * u.y;
  float p1 = r * cos(phi);
  float p2 = r * sin(phi);
  float s = 0.5 * (1.0 + vh.z);
  p2 = (1.0 - s) * sqrt(max(0.0, 1.0 - p1 * p1)) + s * p2;
  // section 4.3: reprojection onto the hemisphere
  vec3 nh = p1 * t1 + p2 * t2 + sqrt(max(0.0, 1.0 - p1 * p1 - p2 * p2)) * vh;
  // section 3.4: transform the normal back to the ellipsoid configuration
  return normalize(vec3(alpha * nh.x, alpha * nh.y, max(0.0, nh.z)));
}

/// Density of ggx_sample_visible_normal per steradian of wm (Heitz 2018,
/// eq. 3): G1(wo) max(0, wo . wm) D(wm) / wo.z.
float ggx_visible_normal_pdf(vec3 wo, vec3 wm, float alpha) {
  return ggx_g1(wo, alpha) * max(0.0, dot(wo, wm)) * ggx_d(wm, alpha) / wo.z;
}

/// wo mirrored about the unit wm: 2 (wo . wm) wm - wo.
vec3 reflect_about(vec3 wo, vec3 wm) {
  return 2.0 * dot(wo, wm) * wm - wo;
}

/// The pdf of wi = reflect_about(wo, wm) for a visible normal wm (Walter et
/// al. 2007, eq. 14: dwm / dwi = 1 / (4 |wi . wm|)), wo and wi above the
/// horizon: G1(wo) D(wm) / (4 wo.z), wm the half vector.
float ggx_reflection_pdf(vec3 wo, vec3 wi, float alpha) {
  if (wo.z <= 0.0 || wi.z <= 0.0) return 0.0;
  vec3 wm = normalize(wo + wi);
  return ggx_g1(wo, alpha) * ggx_d(wm, alpha) / (4.0 * wo.z);
}

/// The Torrance-Sparrow reflection term without Fresnel (Walter et al. 2007,
/// eq. 20): D(wm) G(wo, wi) / (4 wo.z wi.z); 0 unless both lie above.
float ggx_reflection(vec3 wo, vec3 wi, float alpha) {
  if (wo.z <= 0.0 || wi.z <= 0.0) return 0.0;
  vec3 wm = normalize(wo + wi);
  return ggx_d(wm, alpha) * ggx_g(wo, wi, alpha) / (4.0 * wo.z * wi.z);
}

#endif
