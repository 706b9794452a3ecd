// raycast_rq_layout.h — the bindings and push constants of the ray-query
// benchmark kernel (bench/shaders/raycast_rq.comp), read as GLSL and as C++
// like the headers of shaders/shared/. Its rays and results are the
// BenchRay[] / BenchResult[] of raycast_layout.h, so that it answers the very
// ray sets the software-BVH kernel (raycast.comp) answers, in the same form.
#ifndef VKRAY_BENCH_RAYCAST_RQ_LAYOUT_H
#define VKRAY_BENCH_RAYCAST_RQ_LAYOUT_H

#include "shared/glsl_cpp.h"

VKRAY_BEGIN_NAMESPACE

/// The top-level acceleration structure (accelerationStructureEXT).
VKRAY_CONST uint BINDING_RQ_TLAS = 0u;
/// BenchRay[] the kernel reads.
VKRAY_CONST uint BINDING_RQ_RAYS = 1u;
/// BenchResult[] the kernel writes, one per ray.
VKRAY_CONST uint BINDING_RQ_RESULTS = 2u;
/// uint[] by TLAS instance custom index (= the vkray instance): the first
/// triangle of its mesh in SceneBuffers::triangles, so that a hit's
/// primitive is numbered as the software BVH numbers it.
VKRAY_CONST uint BINDING_RQ_FIRST_TRIANGLES = 3u;
/// Bindings of the kernel's descriptor set.
VKRAY_CONST uint RQ_BINDING_COUNT = 4u;

/// Specialization constant: 0 = closest hit, 1 = any hit
/// (gl_RayFlagsTerminateOnFirstHitEXT), as SPEC_BENCH_ANY_HIT.
VKRAY_CONST uint SPEC_RQ_ANY_HIT = 0u;

/// The push constants: the dispatch traces rays first_ray .. first_ray + ray_count - 1.
struct RqPushConstants {
  uint first_ray;
  uint ray_count;
};

#ifdef __cplusplus
static_assert(sizeof(RqPushConstants) == 8 && alignof(RqPushConstants) == 4);
static_assert(offsetof(RqPushConstants, first_ray) == 0);
static_assert(offsetof(RqPushConstants, ray_count) == 4);
#endif

VKRAY_END_NAMESPACE

#endif
