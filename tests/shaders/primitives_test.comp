// primitives_test.comp — runs every analytic primitive (intersection, then
// normal and UV at the hit) on a batch of queries, so that
// tests/gpu/primitives_test.cpp can compare GLSL with the C++ twins.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "lib/intersect_quadrics.glsl"
#include "lib/intersect_torus.glsl"
#include "lib/shape_surface.glsl"

layout(local_size_x = 64) in;

struct Query {
  vec4 origin;     // xyz, w = t_min
  vec4 direction;  // xyz unit, w = t_max
  uvec4 info;      // x = SHAPE_*
  vec4 p0;
  vec4 p1;
  vec4 p2;
};
struct Answer {
  vec4 hit;     // x = 1 when hit, y = t
  vec4 normal;  // xyz, w = u
  vec4 uv;      // x = v
};

layout(std430, set = 0, binding = 0) readonly buffer Queries { Query queries[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Answers { Answer answers[]; };
layout(push_constant) uniform Push { uvec4 count; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= count.x) return;
  Query q = queries[i];
  Ray ray = Ray(q.origin.xyz, q.direction.xyz, 0.0);
  float t_min = q.origin.w, t_max = q.direction.w;
  float t = 0.0;
  bool hit = false;
  uint type = q.info.x;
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
  answers[i].hit = vec4(hit ? 1.0 : 0.0, t, 0.0, 0.0);
  answers[i].normal = vec4(normal, uv.x);
  answers[i].uv = vec4(uv.y, 0.0, 0.0, 0.0);
}
