// bsdf_test.comp — runs bsdf_eval, bsdf_pdf and bsdf_sample of
// shaders/lib/bsdf.glsl on a batch of (config, wo, wi, u), so that
// tests/gpu/bsdf_test.cpp can compare GLSL with the C++ twin
// (host/cpu/bsdf.h). One invocation is one query.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "query_push.h"
#include "lib/bsdf.glsl"

layout(local_size_x = 64) in;

struct Query {
  vec3 albedo;
  float exponent;
  vec3 specular;
  float alpha;
  vec3 eta;
  float ior;
  vec3 k;
  float metallic;
  vec3 wo;
  float sigma;
  vec3 wi;
  float u_lobe;
  vec2 u;
  uint type;     // BSDF_*
  uint unused0;
};
struct Answer {
  vec3 eval;            // bsdf_eval
  float pdf;            // bsdf_pdf
  vec3 sample_wi;       // bsdf_sample
  float sample_pdf;
  vec3 sample_weight;
  float sample_delta;   // 1 for a delta sample
  float is_delta;       // bsdf_is_delta
  float has_transmission; // bsdf_has_transmission
  float unused0;
  float unused1;
};

layout(std430, set = 0, binding = 0) readonly buffer Queries { Query queries[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Answers { Answer answers[]; };
layout(push_constant) uniform Push { QueryPush push; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= push.query_count) return;
  Query q = queries[i];
  Bsdf b;
  b.type = q.type;
  b.albedo = q.albedo;
  b.specular = q.specular;
  b.exponent = q.exponent;
  b.alpha = q.alpha;
  b.ior = q.ior;
  b.eta = q.eta;
  b.k = q.k;
  b.metallic = q.metallic;
  b.sigma = q.sigma;
  BsdfSample s = bsdf_sample(b, q.wo, q.u_lobe, q.u);
  Answer a;
  a.eval = bsdf_eval(b, q.wo, q.wi);
  a.pdf = bsdf_pdf(b, q.wo, q.wi);
  a.sample_wi = s.wi;
  a.sample_pdf = s.pdf;
  a.sample_weight = s.weight;
  a.sample_delta = s.delta ? 1.0 : 0.0;
  a.is_delta = bsdf_is_delta(b) ? 1.0 : 0.0;
  a.has_transmission = bsdf_has_transmission(b) ? 1.0 : 0.0;
  a.unused0 = 0.0;
  a.unused1 = 0.0;
  answers[i] = a;
}
