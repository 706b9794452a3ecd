// raycast.comp — the ray-casting benchmark kernel: one ray a lane at a time,
// read from BenchRay[] and answered in BenchResult[], through the very
// traversal the integrators use (lib/scene_intersect.glsl): intersect_scene()
// for closest hits, occluded() for shadow rays (SPEC_BENCH_ANY_HIT).
// C++ counterparts: bench/cpu_raycast.cpp (the reference), bench/embree_raycast.cpp.
#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_samplerless_texture_functions : require
#extension GL_EXT_buffer_reference_uvec2 : require
#extension GL_KHR_shader_subgroup_ballot : require // lib/lane_counters.glsl

// the BVH nodes and triangles through texel buffers, as the renderer reads them
#define VKRAY_NODE_TEXELS 1
#include "raycast_layout.h"
#include "shared/scene_layout.h"

#include "lib/scene_intersect.glsl"
#include "lib/work_runs.glsl"

layout(constant_id = SPEC_BENCH_ANY_HIT) const uint any_hit = 0u;

layout(local_size_x = BENCH_GROUP_SIZE, local_size_y = 1, local_size_z = 1) in;

layout(std430, set = 0, binding = BINDING_BENCH_RAYS) readonly buffer BenchRays {
  BenchRay bench_rays[];
};
layout(std430, set = 0, binding = BINDING_BENCH_RESULTS) writeonly buffer BenchResults {
  BenchResult bench_results[];
};

/// Traces ray `index` and writes its result.
void trace_bench_ray(uint index) {
  BenchRay r = bench_rays[index];
  Ray ray;
  ray.origin = r.origin;
  ray.direction = r.direction;

  BenchResult result;
  result.t = 0.0;
  result.instance = 0u;
  result.primitive = 0u;
  result.hit = 0u;
  if (any_hit != 0u) {
    if (occluded(ray, r.t_min, r.t_max, 0u)) result.hit = 1u;
  } else {
    Hit hit;
    if (intersect_scene(ray, r.t_min, r.t_max, 0u, false, hit)) {
      result.t = hit.t;
      result.instance = hit.instance;
      result.primitive = hit.primitive;
      result.hit = 1u;
    }
  }
  bench_results[index] = result;
}

/// The dispatch's rays [first_sample, first_sample + sample_count), one a
/// lane, in runs the subgroups take as the renderer's do (lib/work_runs.glsl).
void main() {
  for (;;) {
    uint first = take_run();
    if (first >= push.sample_count) break;
    uint k = first + gl_SubgroupInvocationID;
    if (k < push.sample_count) trace_bench_ray(push.first_sample + k);
  }
}
