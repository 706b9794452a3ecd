// cornell_bench.h — the path-traced Cornell box (scenes/cornell-box.json, the
// scene of Mitsuba 3's mi.cornell_box()) at 256², 256 spp, max depth 8, on
// lavapipe and on the CPU reference, beside Mitsuba 3 (llvm_ad_rgb) rendering
// mi.cornell_box() at the same resolution, spp and depth in the same run
// (bench/mitsuba_cornell.py, run as a child process; skipped with a note when
// Mitsuba is not installed).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace vkray::bench {

/// What to render and how.
struct CornellBenchOptions {
  std::filesystem::path scene;    ///< scenes/cornell-box.json
  uint32_t size = 256;            ///< width and height in pixels
  uint32_t spp = 256;             ///< samples per pixel of each timed render
  uint32_t repetitions = 2;       ///< timed lavapipe and Mitsuba renders (the fastest is reported)
  uint32_t threads = 0;           ///< CPU reference and Dr.Jit threads
  std::string python;             ///< interpreter of mitsuba_cornell.py; empty: no Mitsuba
  std::filesystem::path mitsuba_script; ///< bench/mitsuba_cornell.py
  std::string mitsuba_variant = "llvm_ad_rgb";
};

/// Renders the Cornell box on lavapipe (setup and a warm-up sample apart,
/// then timed renders of `spp` samples), runs Mitsuba between the lavapipe
/// renders, and renders it once on the CPU reference. Returns seconds,
/// Msamples/s and the ratios of vkray to Mitsuba as JSON; Mitsuba's part is
/// {"skipped": reason} when it could not run.
nlohmann::ordered_json bench_cornell(const CornellBenchOptions& options);

} // namespace vkray::bench
