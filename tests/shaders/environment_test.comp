// environment_test.comp — runs sample_environment, environment_cell and
// environment_pdf of shaders/lib/environment.glsl on a batch of queries, so
// that tests/gpu/environment_test.cpp can compare GLSL with the C++ twin
// (host/cpu/environment.h). Binding 0 is the distribution buffer
// (environment_layout.h), 1 the queries, 2 the answers.
#version 460
#extension GL_GOOGLE_include_directive : require

#define ENV_DISTRIBUTION_BINDING 0
#include "query_push.h"
#include "lib/environment.glsl"

layout(local_size_x = 64) in;

struct Query {
  vec2 u;         // the sample's u
  uint unused0;
  uint unused1;
  vec3 direction; // a unit direction for environment_cell and environment_pdf
  uint unused2;
};
struct Answer {
  vec3 sample_direction;
  float sample_pdf;
  vec2 sample_uv;
  float direction_u;    // environment_u of the query direction
  float direction_asin; // fast_asin of its y
  uvec2 sample_cell;
  uvec2 direction_cell; // environment_cell of the query direction
  float direction_pdf;  // environment_pdf of the query direction
  uint unused0;
  uint unused1;
  uint unused2;
};

layout(std430, set = 0, binding = 1) readonly buffer Queries { Query queries[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Answers { Answer answers[]; };
layout(push_constant) uniform Push { QueryPush push; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= push.query_count) return;
  Query q = queries[i];
  EnvironmentSample s = sample_environment(q.u);
  vec3 d = q.direction;
  Answer a;
  a.sample_direction = s.direction;
  a.sample_pdf = s.pdf;
  a.sample_uv = s.uv;
  a.direction_u = environment_u(d);
  a.direction_asin = fast_asin(d.y);
  a.sample_cell = s.cell;
  a.direction_cell = environment_cell(d);
  a.direction_pdf = environment_pdf(d);
  a.unused0 = 0u;
  a.unused1 = 0u;
  a.unused2 = 0u;
  answers[i] = a;
}
