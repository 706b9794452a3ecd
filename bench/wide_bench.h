// wide_bench.h — `vkray_bench --only wide`: wide BVH nodes for lavapipe's
// 8-wide SIMD (issue 13). The scene's binary BLAS collapsed into a BVH4 and
// a compressed BVH8 (wide_bvh.h), traced by bench/shaders/raycast_wide.comp,
// against the binary traversal (bench/shaders/raycast.comp) and Embree, in
// alternation, on the primary, shadow and diffuse ray sets of raycast_bench.
#pragma once

#include <nlohmann/json.hpp>

#include "gpu/context.h"
#include "raycast_bench.h"
#include "scenes.h"

namespace vkray::bench {

/// Every figure of `scene` (a single mesh) as JSON: the collapses (time,
/// nodes, depth, invariants checked), and per ray set the Mrays/s of Embree,
/// the binary kernel, BVH4 and BVH8, each wide one's agreement with the
/// binary kernel's hits and with Embree's.
nlohmann::ordered_json bench_wide(gpu::Context& context, const BenchScene& scene,
                                  const RaycastOptions& options);

} // namespace vkray::bench
