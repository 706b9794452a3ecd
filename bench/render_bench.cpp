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

/// One renderer's figures over `repetitions` frames; leaves its last film in `film`.
nlohmann::ordered_json time_frames(Renderer& renderer, bool gpu, uint32_t repetitions,
                                   double setup_ms, Film& film) {
  std::vector<double> runs;
  for (uint32_t i = 0; i < repetitions; ++i) {
    renderer.reset();
    renderer.render_samples(1);
    RenderStats stats = renderer.stats();
    runs.push_back(gpu && stats.kernel_ms ? *stats.kernel_ms : stats.wall_ms);
  }
  film = renderer.film();
  nlohmann::ordered_json out;
  out["frame_ms"] = median(runs);
  out["runs_ms"] = runs;
  out["setup_ms"] = setup_ms;
  return out;
}

/// Fraction of pixels whose resolved colours differ by at most 1e-3 per channel.
double pixels_agreeing(const Film& a, const Film& b) {
  if (a.sums.size() != b.sums.size() || a.sums.empty()) return 0;
  size_t same = 0;
  for (size_t i = 0; i < a.sums.size(); ++i) {
    glm::vec4 x = a.sums[i] / std::max(a.sums[i].w, 1.0f), y = b.sums[i] / std::max(b.sums[i].w, 1.0f);
    glm::vec3 d = glm::abs(glm::vec3(x) - glm::vec3(y));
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

  Film films[2];
  for (bool gpu : {true, false}) {
    nlohmann::ordered_json device;
    for (bool use_bvh : {false, true}) {
      KernelOptions kernel{.shadows = true, .use_bvh = use_bvh};
      Film film;
      nlohmann::ordered_json figures;
      if (gpu) {
        auto setup = Clock::now();
        gpu::GpuRenderer renderer(buffers, Integrator::whitted, kernel, {.device = "lavapipe"});
        double setup_ms = ms_since(setup);
        figures = time_frames(renderer, true, options.repetitions, setup_ms, film);
        films[use_bvh] = film;
      } else {
        cpu::CpuRenderer renderer(buffers, Integrator::whitted, kernel, options.threads);
        figures = time_frames(renderer, false, options.repetitions, 0, film);
        figures.erase("setup_ms");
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
