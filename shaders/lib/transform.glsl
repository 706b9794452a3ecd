// transform.glsl — 3x4 affine transforms stored as rows (InstanceData).
// C++ twin: host/core/transform.h.
#ifndef VKRAY_LIB_TRANSFORM_GLSL
#define VKRAY_LIB_TRANSFORM_GLSL

#include "lib/ray.glsl"

vec3 transform_point(vec4 r0, vec4 r1, vec4 r2, vec3 p) {
  vec4 h = vec4(p, 1.0);
  return vec3(dot(r0, h), dot(r1, h), dot(r2, h));
}

vec3 transform_vector(vec4 r0, vec4 r1, vec4 r2, vec3 v) {
  return vec3(dot(r0.xyz, v), dot(r1.xyz, v), dot(r2.xyz, v));
}

/// A normal goes by the inverse transpose: given the rows of the inverse
/// (world to object), n_world = transpose(inverse) * n_object.
vec3 transform_normal(vec4 inv_r0, vec4 inv_r1, vec4 inv_r2, vec3 n) {
  return n.x * inv_r0.xyz + n.y * inv_r1.xyz + n.z * inv_r2.xyz;
}

/// The ray in an instance's object space, direction renormalised; `scale`
/// converts parameters: t_object = t_world * scale.
Ray transform_ray(vec4 r0, vec4 r1, vec4 r2, Ray ray, out float scale) {
  Ray local;
  local.origin = transform_point(r0, r1, r2, ray.origin);
  vec3 d = transform_vector(r0, r1, r2, ray.direction);
  scale = length(d);
  local.direction = d / scale;
  local.time = ray.time;
  return local;
}

#endif
