// first_sample_bench.cpp — see first_sample_bench.h.
#include "first_sample_bench.h"

#include <cstdio>
#include <cstdlib>

#include "bench_common.h"
#include "core/error.h"
#include "mitsuba_child.h"

namespace vkray::bench {

namespace {

/// Wall seconds of one `vkray render ... --spp 1` with `cache` as Mesa's
/// shader cache and `cache`/vkray as vkray's kernel cache (gpu/kernel_cache.h);
/// throws when it fails.
double time_first_sample(const FirstSampleOptions& o, const std::filesystem::path& scene,
                         const std::filesystem::path& cache, const std::string& extra) {
  std::string command = "MESA_SHADER_CACHE_DISABLE=false MESA_SHADER_CACHE_DIR=" +
                        shell_quote(cache.string()) + " VKRAY_KERNEL_CACHE_DIR=" +
                        shell_quote((cache / "vkray").string()) + " " +
                        shell_quote(o.vkray.string()) +
                        " render " + shell_quote(scene.string()) + " --spp 1 " + extra + " -o " +
                        shell_quote((o.work_dir / "first-sample.png").string()) + " 2>/dev/null";
  auto start = Clock::now();
  int status = std::system(command.c_str());
  double seconds = ms_since(start) / 1000;
  if (status != 0) throw RuntimeError(command + " failed with status " + std::to_string(status));
  return seconds;
}

} // namespace

nlohmann::ordered_json bench_first_sample(const FirstSampleOptions& o) {
  using json = nlohmann::ordered_json;
  json out;
  out["command"] = "vkray render " + o.scene.filename().string() + " --spp 1";
  struct Row {
    std::string name;
    std::filesystem::path scene;
    std::string extra;
  };
  for (const auto& [name, scene, extra] :
       {Row{"scene_integrator", o.scene, ""}, Row{"path", o.scene, "--integrator path"},
        Row{"environment_map", o.environment_scene, ""}}) {
    std::filesystem::path cache = o.work_dir / ("mesa-shader-cache-" + name);
    std::filesystem::remove_all(cache);
    std::fprintf(stderr, "vkray_bench: time to the first sample (%s), cold and warm\n",
                 name.c_str());
    json row;
    row["scene"] = scene.filename().string();
    row["cold_s"] = time_first_sample(o, scene, cache, extra);
    std::vector<double> warm;
    for (unsigned i = 0; i < o.warm_runs; ++i) warm.push_back(time_first_sample(o, scene, cache, extra));
    row["warm_s"] = minimum(warm);
    row["warm_runs_s"] = warm;
    out[name] = row;
    std::filesystem::remove_all(cache);
  }
  std::error_code ignored;
  std::filesystem::remove(o.work_dir / "first-sample.png", ignored);
  return out;
}

} // namespace vkray::bench
