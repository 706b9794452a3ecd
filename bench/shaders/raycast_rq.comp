// raycast_rq.comp — the ray-casting benchmark kernel through the device's
// ray queries (GL_EXT_ray_query over VK_KHR_acceleration_structure): one ray
// per invocation, read from BenchRay[] and answered in BenchResult[] exactly
// as raycast.comp answers through vkray's software BVH (scene_intersect.glsl),
// so that the two kernels can be timed and compared on the same ray sets.
// Closest hit: t, instance and primitive; any hit (SPEC_RQ_ANY_HIT): the
// occluded flag, the query ended at the first hit found
// (gl_RayFlagsTerminateOnFirstHitEXT). Every geometry is opaque, so the
// driver's traversal confirms each triangle it hits and rayQueryProceedEXT
// hands no candidate back to the loop. Host side: bench/rq_raycast.cpp.
#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_ray_query : require

#include "raycast_layout.h"
#include "raycast_rq_layout.h"

layout(constant_id = SPEC_RQ_ANY_HIT) const uint any_hit = 0u;

layout(local_size_x = BENCH_GROUP_SIZE, local_size_y = 1, local_size_z = 1) in;

layout(set = 0, binding = BINDING_RQ_TLAS) uniform accelerationStructureEXT tlas;
layout(std430, set = 0, binding = BINDING_RQ_RAYS) readonly buffer RqRays {
  BenchRay rq_rays[];
};
layout(std430, set = 0, binding = BINDING_RQ_RESULTS) writeonly buffer RqResults {
  BenchResult rq_results[];
};
layout(std430, set = 0, binding = BINDING_RQ_FIRST_TRIANGLES) readonly buffer RqFirstTriangles {
  uint rq_first_triangle[];
};
layout(push_constant) uniform RqPush {
  RqPushConstants rq_push;
};

void main() {
  uint local = gl_GlobalInvocationID.x;
  if (local >= rq_push.ray_count) return;
  uint index = rq_push.first_ray + local;
  BenchRay r = rq_rays[index];

  // trace: opaque triangles only; a shadow ray stops at its first hit
  uint flags = gl_RayFlagsOpaqueEXT;
  if (any_hit != 0u) flags |= gl_RayFlagsTerminateOnFirstHitEXT;
  rayQueryEXT query;
  rayQueryInitializeEXT(query, tlas, flags, 0xFFu, r.origin, r.t_min, r.direction, r.t_max);
  while (rayQueryProceedEXT(query)) {
    // no candidate reaches here while every geometry is opaque; a
    // non-opaque triangle (an alpha mask) would be tested here
    if (rayQueryGetIntersectionTypeEXT(query, false) ==
        gl_RayQueryCandidateIntersectionTriangleEXT)
      rayQueryConfirmIntersectionEXT(query);
  }

  // answer as raycast.comp does
  BenchResult result;
  result.t = 0.0;
  result.instance = 0u;
  result.primitive = 0u;
  result.hit = 0u;
  if (rayQueryGetIntersectionTypeEXT(query, true) ==
      gl_RayQueryCommittedIntersectionTriangleEXT) {
    result.hit = 1u;
    if (any_hit == 0u) {
      uint instance = uint(rayQueryGetIntersectionInstanceCustomIndexEXT(query, true));
      result.t = rayQueryGetIntersectionTEXT(query, true);
      result.instance = instance;
      result.primitive =
          rq_first_triangle[instance] + uint(rayQueryGetIntersectionPrimitiveIndexEXT(query, true));
    }
  }
  rq_results[index] = result;
}
