// primitives_test.comp — runs every analytic primitive (intersection, then
// normal and UV at the hit) on a batch of queries, so that
// tests/gpu/primitives_test.cpp can compare GLSL with the C++ twins.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "query_push.h"
#include "lib/intersect_quadrics.glsl"
#include "lib/intersect_torus.glsl"
#include "lib/shape_surface.glsl"

layout(local_size_x = 64) in;

struct Query {
  vec3 origin;
  float t_min;
  vec3 direction; // unit
  float t_max;
  uint type;      // SHAPE_*
  uint unused0;
  uint unused1;
  uint unused2;
  vec4 p0;        // the shape's parameters, as ShapeData's
  vec4 p1;
  vec4 p2;
};
struct Answer {
  float hit;      // 1 when hit
  float t;
  vec2 uv;
  vec3 normal;
  float unused0;
};

layout(std430, set = 0, binding = 0) readonly buffer Queries { Query queries[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Answers { Answer answers[]; };
layout(push_constant) uniform Push { QueryPush push; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= push.query_count) return;
  Query q = queries[i];
  Ray ray = Ray(q.origin, q.direction, 0.0);
  float t_min = q.t_min, t_max = q.t_max;
  float t = 0.0;
  bool hit = false;
  uint type = q.type;
  if (type == SHAPE_DISK) hit = intersect_disk(ray, q.p0, t_min, t_max, t);
  else if (type == SHAPE_CYLINDER) hit = intersect_cylinder(ray, q.p0, t_min, t_max, t);
  else if (type == SHAPE_CONE) hit = intersect_cone(ray, q.p0, t_min, t_max, t);
  else if (type == SHAPE_TORUS) hit = intersect_torus(ray, q.p0, t_min, t_max, t);
  else if (type == SHAPE_SPHERE) hit = intersect_sphere(ray, q.p0, t_min, t_max, t);
  else if (type == SHAPE_BOX) hit = intersect_box(ray, q.p0.xyz, q.p1.xyz, t_min, t_max, t);
  else if (type == SHAPE_QUAD) hit = intersect_quad(ray, q.p0.xyz, q.p1.xyz, q.p2.xyz, t_min, t_max, t);
  else if (type == SHAPE_PLANE) hit = intersect_plane(ray, q.p0.xyz, q.p1.xyz, t_min, t_max, t);
  vec3 normal = vec3(0.0);
  vec2 uv = vec2(0.0);
  if (hit) shape_surface(type, q.p0, q.p1, q.p2, ray_at(ray, t), normal, uv);
  Answer a;
  a.hit = hit ? 1.0 : 0.0;
  a.t = t;
  a.uv = uv;
  a.normal = normal;
  a.unused0 = 0.0;
  answers[i] = a;
}
