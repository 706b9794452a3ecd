// denoise_bench.h — Intel Open Image Denoise (render/denoise.h) on this
// machine: the time of one denoise as `vkray render --denoise` runs it (the
// RT filter in HDR mode, the albedo and normal prefiltered first: three
// filter executions) and of the radiance alone, at 256², 512² and 1920x1080.
// The network's cost does not depend on what the pixels hold, so the input
// is a noisy grey image with a flat albedo and normal.
#pragma once

#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

namespace vkray::bench {

struct DenoiseBenchOptions {
  std::vector<std::pair<uint32_t, uint32_t>> sizes = {{256, 256}, {512, 512}, {1920, 1080}};
  uint32_t repetitions = 3; ///< timed denoises per size and mode, after one untimed warm-up
};

/// The figures as JSON: the library and device, the device's setup time,
/// and per size the fastest and median seconds and Mpixels/s of each mode;
/// {"skipped": reason} without OIDN.
nlohmann::ordered_json bench_denoise(const DenoiseBenchOptions& options);

} // namespace vkray::bench
