// environment_test.comp — runs sample_environment, environment_cell and
// environment_pdf of shaders/lib/environment.glsl on a batch of queries, so
// that tests/gpu/environment_test.cpp can compare GLSL with the C++ twin
// (host/cpu/environment.h). Binding 0 is the distribution buffer
// (environment_layout.h), 1 the queries, 2 the answers.
#version 460
#extension GL_GOOGLE_include_directive : require

#define ENV_DISTRIBUTION_BINDING 0
#include "lib/environment.glsl"

layout(local_size_x = 64) in;

struct Query {
  vec4 u;         // xy = the sample's u
  vec4 direction; // xyz = a unit direction for environment_cell and environment_pdf
};
struct Answer {
  vec4 sample_direction; // xyz = direction, w = pdf
  vec4 sample_uv;        // xy = uv, zw = environment_u and fast_asin of the direction
  uvec4 cells;           // xy = the sample's cell, zw = environment_cell of the query direction
  vec4 pdf;              // x = environment_pdf of the query direction
};

layout(std430, set = 0, binding = 1) readonly buffer Queries { Query queries[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Answers { Answer answers[]; };
layout(push_constant) uniform Push { uvec4 count; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= count.x) return;
  Query q = queries[i];
  EnvironmentSample s = sample_environment(q.u.xy);
  vec3 d = q.direction.xyz;
  Answer a;
  a.sample_direction = vec4(s.direction, s.pdf);
  a.sample_uv = vec4(s.uv, environment_u(d), fast_asin(d.y));
  a.cells = uvec4(s.cell, environment_cell(d));
  a.pdf = vec4(environment_pdf(d), 0.0, 0.0, 0.0);
  answers[i] = a;
}
