// cornell_bench.cpp — see cornell_bench.h.
#include "cornell_bench.h"

#include <cstdio>
#include <memory>
#include <sys/wait.h>

#include "bench_common.h"
#include "core/error.h"
#include "cpu/cpu_renderer.h"
#include "gpu/gpu_renderer.h"
#include "io/load_scene.h"
#include "render/scene_buffers.h"

namespace vkray::bench {

namespace {

/// The mean linear RGB of a film's resolved image.
std::vector<double> mean_rgb(const Film& film) {
  Image image = film.resolve();
  double sum[3] = {0, 0, 0};
  for (const glm::vec4& p : image.pixels)
    for (int c = 0; c < 3; ++c) sum[c] += p[c];
  double n = std::max<size_t>(1, image.pixels.size());
  return {sum[0] / n, sum[1] / n, sum[2] / n};
}

/// Seconds of one render of `spp` samples from scratch (host wall time; the
/// GPU's kernel time from timestamps goes to `kernel_s` when known).
double time_render(Renderer& renderer, uint32_t spp, double* kernel_s) {
  renderer.reset();
  auto start = Clock::now();
  renderer.render_samples(spp);
  (void)renderer.film(); // the GPU renderer reads the film back: part of a render
  double seconds = ms_since(start) / 1000;
  RenderStats stats = renderer.stats();
  if (kernel_s && stats.kernel_ms) *kernel_s = *stats.kernel_ms / 1000;
  return seconds;
}

/// `text` in single quotes for /bin/sh.
std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// Runs bench/mitsuba_cornell.py and returns the JSON object it prints, or
/// {"skipped": reason}.
nlohmann::ordered_json run_mitsuba(const CornellBenchOptions& o) {
  using json = nlohmann::ordered_json;
  if (o.python.empty()) return json{{"skipped", "--no-mitsuba"}};
  std::string command = shell_quote(o.python) + " " + shell_quote(o.mitsuba_script.string()) +
                        " --variant " + o.mitsuba_variant + " --size " + std::to_string(o.size) +
                        " --spp " + std::to_string(o.spp) + " --max-depth 8 --threads " +
                        std::to_string(o.threads) + " --repetitions " +
                        std::to_string(o.repetitions);
  std::fprintf(stderr, "vkray_bench: %s\n", command.c_str());
  std::FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return json{{"skipped", "cannot start " + o.python}};
  std::string output, last_line;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  int status = pclose(pipe);
  for (size_t end = output.size(); end > 0;) {
    size_t begin = output.rfind('\n', end - 1);
    begin = begin == std::string::npos ? 0 : begin + 1;
    if (begin < end && output.find_first_not_of(" \r\n", begin) < end) {
      last_line = output.substr(begin, end - begin);
      break;
    }
    end = begin > 0 ? begin - 1 : 0;
  }
  if (status != 0 || last_line.empty())
    return json{{"skipped", command + " exited with status " +
                                std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1)}};
  json result = json::parse(last_line, nullptr, false);
  if (result.is_discarded())
    return json{{"skipped", "unreadable output of " + command + ": " + last_line.substr(0, 200)}};
  return result;
}

} // namespace

nlohmann::ordered_json bench_cornell(const CornellBenchOptions& o) {
  using json = nlohmann::ordered_json;
  Scene scene = load_scene(o.scene);
  RenderConfig config = scene_render_config(scene);
  RenderSettings& settings = config.settings;
  settings.width = settings.height = o.size;
  settings.spp = o.spp;
  settings.integrator = Integrator::path;
  SceneBuffers buffers = compile_scene(scene, config);
  const double samples = double(o.size) * o.size * o.spp;

  json out;
  out["scene"] = o.scene.string();
  out["image"] = {o.size, o.size};
  out["spp"] = o.spp;
  out["max_depth"] = settings.max_depth;
  out["integrator"] = "path";

  // lavapipe: setup (context, upload, pipeline) and a one-sample warm-up (the
  // JIT compile) apart from the timed renders; Mitsuba runs between them
  std::fprintf(stderr, "vkray_bench: Cornell box %ux%u, %u spp, on lavapipe\n", o.size, o.size, o.spp);
  auto setup = Clock::now();
  gpu::GpuRenderer gpu(buffers, config, gpu::ContextOptions{.device = "lavapipe"});
  double setup_ms = ms_since(setup);
  auto warm = Clock::now();
  gpu.render_samples(1);
  (void)gpu.film();
  double first_sample_ms = ms_since(warm);
  std::vector<double> gpu_runs, kernel_runs;
  auto gpu_render = [&] {
    double kernel_s = 0;
    gpu_runs.push_back(time_render(gpu, o.spp, &kernel_s));
    kernel_runs.push_back(kernel_s);
  };
  for (uint32_t i = 0; i < (o.repetitions + 1) / 2; ++i) gpu_render();
  json mitsuba = run_mitsuba(o);
  for (uint32_t i = (o.repetitions + 1) / 2; i < o.repetitions; ++i) gpu_render();
  const std::vector<double> gpu_mean = mean_rgb(gpu.film());

  std::fprintf(stderr, "vkray_bench: Cornell box on the CPU reference\n");
  cpu::CpuRenderer cpu(buffers, config, o.threads);
  double cpu_s = time_render(cpu, o.spp, nullptr);

  double gpu_s = minimum(gpu_runs);
  json lavapipe;
  lavapipe["setup_ms"] = setup_ms;
  lavapipe["first_sample_ms"] = first_sample_ms;
  lavapipe["render_s"] = gpu_s;
  lavapipe["median_render_s"] = median(gpu_runs);
  lavapipe["runs_s"] = gpu_runs;
  lavapipe["kernel_s"] = minimum(kernel_runs);
  lavapipe["msamples_per_s"] = gpu_s > 0 ? samples / gpu_s / 1e6 : 0;
  lavapipe["mean_rgb"] = gpu_mean;
  out["lavapipe"] = lavapipe;
  json reference;
  reference["render_s"] = cpu_s;
  reference["msamples_per_s"] = cpu_s > 0 ? samples / cpu_s / 1e6 : 0;
  reference["threads"] = o.threads;
  reference["mean_rgb"] = mean_rgb(cpu.film());
  out["cpu_reference"] = reference;
  out["mitsuba"] = mitsuba;
  if (mitsuba.contains("msamples_per_s")) {
    double m = mitsuba["msamples_per_s"];
    out["lavapipe_over_mitsuba"] = m > 0 ? double(lavapipe["msamples_per_s"]) / m : 0;
    out["cpu_reference_over_mitsuba"] = m > 0 ? double(reference["msamples_per_s"]) / m : 0;
    out["target_lavapipe_over_mitsuba"] = 2.0;
  }
  return out;
}

} // namespace vkray::bench
