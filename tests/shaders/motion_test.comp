// motion_test.comp — runs shaders/lib/motion.glsl on a batch of motions and
// times, so that tests/gpu/motion_test.cpp can compare GLSL with the C++
// twin (host/core/motion.h). One invocation is one query.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "query_push.h"
#include "lib/motion.glsl"

layout(local_size_x = 64) in;

struct Query {
  MotionData motion;
  float time;
  uint unused0;
  uint unused1;
  uint unused2;
};
struct Answer {
  vec4 world_to_object[3];
  vec4 object_to_world[3];
  vec4 rotation;  // motion_slerp at the clamped time
};

layout(std430, set = 0, binding = 0) readonly buffer Queries { Query queries[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Answers { Answer answers[]; };
layout(push_constant) uniform Push { QueryPush push; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= push.query_count) return;
  Query q = queries[i];
  Answer a;
  motion_world_to_object(q.motion, q.time, a.world_to_object[0], a.world_to_object[1],
                         a.world_to_object[2]);
  motion_object_to_world(q.motion, q.time, a.object_to_world[0], a.object_to_world[1],
                         a.object_to_world[2]);
  a.rotation = motion_slerp(q.motion.rotation[0], q.motion.rotation[1],
                            clamp(q.time, 0.0, 1.0));
  answers[i] = a;
}
