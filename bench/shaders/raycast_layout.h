// raycast_layout.h — the ray and result buffers of the ray-casting benchmark
// kernel (bench/shaders/raycast.comp), read as GLSL and as C++ like the
// headers of shaders/shared/.
//
// The kernel binds the scene's buffers at 0 .. BINDING_COUNT - 1
// (gpu::GpuScene::bindings()), its texel buffers as the renderer's kernels do
// (BINDING_BLAS_TEXELS ..), and these two after them. Its push constants
// are the scene's PushConstants block, read as: first_sample = first ray of
// the dispatch, sample_count = rays in the dispatch.
#ifndef VKRAY_BENCH_RAYCAST_LAYOUT_H
#define VKRAY_BENCH_RAYCAST_LAYOUT_H

#include "shared/scene_layout.h"

VKRAY_BEGIN_NAMESPACE

/// BenchRay[] the kernel reads.
VKRAY_CONST uint BINDING_BENCH_RAYS = BINDING_COUNT + TEXEL_BINDING_COUNT;
/// BenchResult[] the kernel writes, one per ray.
VKRAY_CONST uint BINDING_BENCH_RESULTS = BINDING_COUNT + TEXEL_BINDING_COUNT + 1u;
/// The kernel's storage buffers: the scene's and these two.
VKRAY_CONST uint BENCH_BUFFER_COUNT = BINDING_COUNT + 2u;

/// Invocations per workgroup (one ray each): 8 lavapipe subgroups of 8.
VKRAY_CONST uint BENCH_GROUP_SIZE = 64u;

/// Specialization constant: 0 = closest hit (intersect_scene), 1 = any hit
/// (occluded). Its id follows the scene kernels' SPEC_* ids.
VKRAY_CONST uint SPEC_BENCH_ANY_HIT = 31u;

/// A ray: it is traced for t_min < t < t_max.
struct BenchRay {
  vec3 origin;
  float t_min;
  vec3 direction; ///< unit
  float t_max;
};

#ifdef __cplusplus
static_assert(sizeof(BenchRay) == 32 && alignof(BenchRay) == 4);
static_assert(offsetof(BenchRay, origin) == 0);
static_assert(offsetof(BenchRay, t_min) == 12);
static_assert(offsetof(BenchRay, direction) == 16);
static_assert(offsetof(BenchRay, t_max) == 28);
#endif

/// What the kernel found for one ray. Closest hit: t, instance and primitive
/// (in SceneBuffers::triangles order) of the hit, and hit = 1; a miss is all
/// 0. Any hit: hit = 1 when occluded, 0 otherwise; the rest are 0.
struct BenchResult {
  float t;
  uint instance;
  uint primitive;
  uint hit;
};

#ifdef __cplusplus
static_assert(sizeof(BenchResult) == 16 && alignof(BenchResult) == 4);
static_assert(offsetof(BenchResult, t) == 0);
static_assert(offsetof(BenchResult, instance) == 4);
static_assert(offsetof(BenchResult, primitive) == 8);
static_assert(offsetof(BenchResult, hit) == 12);
#endif

VKRAY_END_NAMESPACE

#endif
