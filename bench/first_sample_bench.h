// first_sample_bench.h — what `make render` waits for before its first
// sample: `vkray render scenes/cornell-box.json --spp 1` run as a child
// process with an empty Mesa shader cache (cold: lavapipe JIT-compiles the
// kernel) and then again with that cache (warm), timed from start to exit.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

namespace vkray::bench {

struct FirstSampleOptions {
  std::filesystem::path vkray;    ///< the executable
  std::filesystem::path scene;    ///< scenes/cornell-box.json
  /// scenes/parity/path-env-latlong.json: the path tracer with an HDR
  /// lat-long environment it samples, and textures (a larger kernel)
  std::filesystem::path environment_scene;
  std::filesystem::path work_dir; ///< the shader cache and the image go here (removed after)
  unsigned warm_runs = 2;         ///< the fastest warm run is the headline
};

/// Seconds to the first sample, cold and warm, for the scene's own integrator
/// and for the path tracer, and for the environment scene, as JSON.
nlohmann::ordered_json bench_first_sample(const FirstSampleOptions& options);

} // namespace vkray::bench
