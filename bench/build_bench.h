// build_bench.h — the BLAS build of one mesh scene against Embree's
// RTC_BUILD_QUALITY_MEDIUM build of the same triangles, round by round in
// turn, so that outside load slows both alike; ratios of the same round.
#pragma once

#include <cstdint>

#include <nlohmann/json.hpp>

#include "scenes.h"

namespace vkray::bench {

/// How to run the build benchmark.
struct BuildBenchOptions {
  uint32_t threads = 1;     ///< builder threads of vkray and of Embree
  uint32_t repetitions = 5; ///< timed rounds, after one untimed warm-up round
};

/// Per round: compile_scene's BLAS build time (AccelStats::build_ms:
/// bvh::build_triangle_bvh, the triangles put in leaf order, the GPU layout,
/// the statistics),
/// bvh::build_bvh alone over the triangles' bounds, and Embree's
/// rtcCommitScene; the fastest and the median of each, their ratios to
/// Embree's, the SAH cost of the tree and the load average around the run.
nlohmann::ordered_json bench_build(const BenchScene& scene, const BuildBenchOptions& options);

} // namespace vkray::bench
