// render_bench.h — whole renders (the Whitted integrator) with brute force
// (RenderConfig::use_bvh = false: every primitive tested) against the BVH,
// on lavapipe (gpu::GpuRenderer) and on the CPU reference (cpu::CpuRenderer).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>

#include "scenes.h"

namespace vkray::bench {

/// How to run the comparison.
struct RenderBenchOptions {
  uint32_t repetitions = 3; ///< timed frames per configuration (the fastest is reported)
  uint32_t threads = 0;     ///< CPU reference threads
};

/// Renders `scene` (one sample per pixel) four ways — {lavapipe, cpu} x
/// {brute force, BVH}, the two of a device in turn, frame by frame — and
/// returns the figures as JSON: milliseconds of the
/// fastest and the median frame (lavapipe: kernel time from GPU timestamps;
/// cpu: wall time), the setup time (lavapipe: context, pipeline creation,
/// upload and the JIT-compiling first dispatch), the speed-up of the BVH
/// (fastest frames), and the fraction of pixels where the two lavapipe
/// images agree within 1e-3.
nlohmann::ordered_json bench_render(const BenchScene& scene, const RenderBenchOptions& options);

} // namespace vkray::bench
