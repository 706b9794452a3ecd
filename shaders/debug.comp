// debug.comp — debug views, chosen by the SPEC_DEBUG_MODE specialization
// constant: DEBUG_NORMALS shows 0.5 n + 0.5 of the geometric normal facing
// the viewer, black for misses. C++ twin: host/cpu/debug.cpp.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/scene_layout.h"

layout(constant_id = SPEC_DEBUG_MODE) const uint debug_mode = DEBUG_NORMALS;

#include "lib/scene_intersect.glsl"

vec3 integrate(Ray ray, uint pixel_index, uint sample_index) {
  Hit hit;
  if (!intersect_scene(ray, 0.0, 1e30, hit)) return vec3(0.0);
  vec3 n = shape_normal(hit.shape, ray_at(ray, hit.t));
  if (dot(n, ray.direction) > 0.0) n = -n;
  return 0.5 * n + 0.5;
}

#include "lib/sample_pixel.glsl"
