// bsdf.glsl — STUB (Lambert only) until the BSDF module lands; the interface
// the path tracer calls. C++ twin: host/cpu/bsdf.cpp.
#ifndef VKRAY_LIB_BSDF_GLSL
#define VKRAY_LIB_BSDF_GLSL

#include "lib/constants.glsl"
#include "lib/sampling.glsl"

struct Bsdf {
  uint type;
  vec3 albedo;
  vec3 specular;
  float exponent;
  float alpha;
  float ior;
  vec3 eta;
  vec3 k;
  float metallic;
  float sigma;
};

struct BsdfSample {
  vec3 wi;
  vec3 weight;
  float pdf;
  bool delta;
};

vec3 bsdf_eval(Bsdf b, vec3 wo, vec3 wi) {
  if (wo.z * wi.z <= 0.0) return vec3(0.0);
  return b.albedo / PI;
}

float bsdf_pdf(Bsdf b, vec3 wo, vec3 wi) {
  if (wo.z * wi.z <= 0.0) return 0.0;
  return cosine_hemisphere_pdf(abs(wi.z));
}

BsdfSample bsdf_sample(Bsdf b, vec3 wo, float u_lobe, vec2 u) {
  BsdfSample s;
  s.wi = sample_cosine_hemisphere(u);
  if (wo.z < 0.0) s.wi.z = -s.wi.z;
  s.pdf = cosine_hemisphere_pdf(abs(s.wi.z));
  s.weight = s.pdf > 0.0 ? b.albedo : vec3(0.0);
  s.delta = false;
  return s;
}

bool bsdf_is_delta(Bsdf b) { return false; }

#endif
