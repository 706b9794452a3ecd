// debug.comp — debug views, chosen by the SPEC_DEBUG_MODE specialization
// constant: DEBUG_NORMALS shows 0.5 n + 0.5 of the shading normal facing
// the viewer, black for misses; DEBUG_HEATMAP the BVH nodes visited by the
// camera ray on a colour ramp from 0 to globals.heatmap_scale nodes. They write
// no AOVs (the host refuses --aov with them).
// C++ twin: host/cpu/debug.cpp.
#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_samplerless_texture_functions : require
#extension GL_EXT_buffer_reference_uvec2 : require
#extension GL_KHR_shader_subgroup_ballot : require // lib/lane_counters.glsl

// the BVH nodes and triangles through texel buffers (lib/scene_bindings.glsl)
#define VKRAY_NODE_TEXELS 1
#include "shared/scene_layout.h"

layout(constant_id = SPEC_DEBUG_MODE) const uint debug_mode = DEBUG_NORMALS;

#include "lib/aov.glsl"
#include "lib/heatmap.glsl"
#include "lib/surface.glsl"

vec3 integrate(Ray ray, vec2 film_point, uint pixel_index, uint sample_index, inout AovSample aov) {
  Hit hit;
  uint visited;
  bool found = intersect_scene_counted(ray, 0.0, 1e30, 0u, true, hit, visited);
  if (debug_mode == DEBUG_HEATMAP) return heatmap(float(visited) / globals.heatmap_scale);
  if (!found) return vec3(0.0);
  SurfaceHit surface = surface_at(ray, hit);
  face_forward(surface, ray.direction);
  return 0.5 * surface.shading_normal + 0.5;
}

#include "lib/sample_pixel.glsl"
