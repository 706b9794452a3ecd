// bsdf_test.comp — runs bsdf_eval, bsdf_pdf and bsdf_sample of
// shaders/lib/bsdf.glsl on a batch of (config, wo, wi, u), so that
// tests/gpu/bsdf_test.cpp can compare GLSL with the C++ twin
// (host/cpu/bsdf.h). One invocation is one query.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "lib/bsdf.glsl"

layout(local_size_x = 64) in;

struct Query {
  vec4 albedo;   // w = exponent
  vec4 specular; // w = alpha
  vec4 eta;      // w = ior
  vec4 k;        // w = metallic
  vec4 wo;       // w = sigma
  vec4 wi;       // w = u_lobe
  vec4 u;        // xy = u
  uvec4 type;    // x = BSDF_*
};
struct Answer {
  vec4 eval_pdf;     // xyz = bsdf_eval, w = bsdf_pdf
  vec4 sample_wi;    // xyz = wi, w = pdf
  vec4 sample_weight; // xyz = weight, w = delta
  vec4 flags;        // x = bsdf_is_delta, y = bsdf_has_transmission
};

layout(std430, set = 0, binding = 0) readonly buffer Queries { Query queries[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Answers { Answer answers[]; };
layout(push_constant) uniform Push { uvec4 count; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= count.x) return;
  Query q = queries[i];
  Bsdf b;
  b.type = q.type.x;
  b.albedo = q.albedo.xyz;
  b.specular = q.specular.xyz;
  b.exponent = q.albedo.w;
  b.alpha = q.specular.w;
  b.ior = q.eta.w;
  b.eta = q.eta.xyz;
  b.k = q.k.xyz;
  b.metallic = q.k.w;
  b.sigma = q.wo.w;
  vec3 wo = q.wo.xyz;
  vec3 wi = q.wi.xyz;
  BsdfSample s = bsdf_sample(b, wo, q.wi.w, q.u.xy);
  Answer a;
  a.eval_pdf = vec4(bsdf_eval(b, wo, wi), bsdf_pdf(b, wo, wi));
  a.sample_wi = vec4(s.wi, s.pdf);
  a.sample_weight = vec4(s.weight, s.delta ? 1.0 : 0.0);
  a.flags = vec4(bsdf_is_delta(b) ? 1.0 : 0.0, bsdf_has_transmission(b) ? 1.0 : 0.0, 0.0, 0.0);
  answers[i] = a;
}
