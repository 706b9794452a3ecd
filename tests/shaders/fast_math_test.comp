// fast_math_test.comp — runs shaders/lib/fast_math.glsl on a batch of
// arguments, so that tests/gpu/fast_math_test.cpp can compare GLSL with the
// C++ twin (host/core/fast_math.h) and with the C library. One invocation is
// one query.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "query_push.h"
#include "lib/fast_math.glsl"

layout(local_size_x = 64) in;

struct Query {
  float atan2_y; // atan2's (y, x)
  float atan2_x;
  float atan_x;
  float asin_x;  // asin's and acos's x
};
struct Answer {
  float atan2;
  float atan;
  float asin;
  float acos;
};

layout(std430, set = 0, binding = 0) readonly buffer Queries { Query queries[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Answers { Answer answers[]; };
layout(push_constant) uniform Push { QueryPush push; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= push.query_count) return;
  Query q = queries[i];
  Answer a;
  a.atan2 = fast_atan2(q.atan2_y, q.atan2_x);
  a.atan = fast_atan(q.atan_x);
  a.asin = fast_asin(q.asin_x);
  a.acos = fast_acos(q.asin_x);
  answers[i] = a;
}
