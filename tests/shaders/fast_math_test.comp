// fast_math_test.comp — runs shaders/lib/fast_math.glsl on a batch of
// arguments, so that tests/gpu/fast_math_test.cpp can compare GLSL with the
// C++ twin (host/core/fast_math.h) and with the C library. One invocation is
// one query.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "lib/fast_math.glsl"

layout(local_size_x = 64) in;

struct Query {
  vec4 args;  // x, y = atan2's (y, x); z = atan's x; w = asin's and acos's x
};
struct Answer {
  vec4 values;  // fast_atan2, fast_atan, fast_asin, fast_acos
};

layout(std430, set = 0, binding = 0) readonly buffer Queries { Query queries[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Answers { Answer answers[]; };
layout(push_constant) uniform Push { uvec4 count; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= count.x) return;
  vec4 a = queries[i].args;
  answers[i].values = vec4(fast_atan2(a.x, a.y), fast_atan(a.z), fast_asin(a.w), fast_acos(a.w));
}
