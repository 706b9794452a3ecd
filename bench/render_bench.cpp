// render_bench.cpp — see render_bench.h.
#include "render_bench.h"

#include <cmath>
#include <memory>

#include "bench_common.h"
#include "cpu/cpu_renderer.h"
#include "gpu/gpu_renderer.h"
#include "render/scene_buffers.h"

namespace vkray::bench {

namespace {

/// Milliseconds of one frame (one sample per pixel) of `renderer`, from
/// scratch: kernel time from timestamps on the GPU, else wall time.
double time_frame(Renderer& renderer) {
  renderer.reset();
  renderer.render_samples(1);
  RenderStats stats = renderer.stats();
  return stats.kernel_ms ? *stats.kernel_ms : stats.wall_ms;
}

/// The figures of one renderer's frames.
nlohmann::ordered_json frame_figures(const std::vector<double>& runs) {
  nlohmann::ordered_json out;
  out["frame_ms"] = minimum(runs); // the fastest frame: see Throughput
  out["median_frame_ms"] = median(runs);
  out["runs_ms"] = runs;
  return out;
}

/// Fraction of pixels whose resolved colours differ by at most 1e-3 per channel.
double pixels_agreeing(const Film& a, const Film& b) {
  if (a.sums.size() != b.sums.size() || a.sums.empty()) return 0;
  size_t same = 0;
  for (size_t i = 0; i < a.sums.size(); ++i) {
    glm::vec3 x = glm::vec3(a.sums[i]) / std::max(a.sums[i].w, 1.0f);
    glm::vec3 y = glm::vec3(b.sums[i]) / std::max(b.sums[i].w, 1.0f);
    glm::vec3 d = glm::abs(x - y);
    same += std::max(d.x, std::max(d.y, d.z)) <= 1e-3f;
  }
  return double(same) / double(a.sums.size());
}

} // namespace

nlohmann::ordered_json bench_render(const BenchScene& scene, const RenderBenchOptions& options) {
  auto start = Clock::now();
  SceneBuffers buffers = compile_scene(scene.scene, scene.scene.settings);
  double compile_ms = ms_since(start);

  nlohmann::ordered_json out;
  out["scene"] = scene.name;
  out["source"] = scene.source;
  out["shapes"] = scene.scene.shapes.size();
  out["image"] = {scene.scene.settings.width, scene.scene.settings.height};
  out["integrator"] = "whitted";
  out["lights"] = scene.scene.lights.size();
  out["compile_scene_ms"] = compile_ms;

  // per device: both renderers made first, then their frames in turn, so
  // that a burst of outside load slows both alike
  Film films[2];
  for (bool gpu : {true, false}) {
    std::unique_ptr<Renderer> renderers[2];
    double setup_ms[2] = {0, 0};
    for (bool use_bvh : {false, true}) {
      RenderConfig config = scene_render_config(scene.scene);
      config.settings.integrator = Integrator::whitted;
      config.use_bvh = use_bvh;
      auto setup = Clock::now();
      if (gpu)
        renderers[use_bvh] = std::make_unique<gpu::GpuRenderer>(
            buffers, config, gpu::ContextOptions{.device = "lavapipe"});
      else
        renderers[use_bvh] = std::make_unique<cpu::CpuRenderer>(buffers, config, options.threads);
      setup_ms[use_bvh] = ms_since(setup);
    }
    std::vector<double> runs[2];
    for (uint32_t i = 0; i < options.repetitions; ++i)
      for (bool use_bvh : {false, true}) runs[use_bvh].push_back(time_frame(*renderers[use_bvh]));

    nlohmann::ordered_json device;
    for (bool use_bvh : {false, true}) {
      nlohmann::ordered_json figures = frame_figures(runs[use_bvh]);
      if (gpu) {
        figures["setup_ms"] = setup_ms[use_bvh];
        films[use_bvh] = renderers[use_bvh]->film();
      }
      device[use_bvh ? "bvh" : "brute_force"] = figures;
    }
    double brute = device["brute_force"]["frame_ms"], bvh = device["bvh"]["frame_ms"];
    device["bvh_speedup"] = bvh > 0 ? brute / bvh : 0;
    out[gpu ? "lavapipe" : "cpu_reference"] = device;
  }
  out["lavapipe_brute_force_vs_bvh_pixels_agreeing"] = pixels_agreeing(films[0], films[1]);
  return out;
}

} // namespace vkray::bench
