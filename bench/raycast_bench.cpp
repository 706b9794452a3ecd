// raycast_bench.cpp — see raycast_bench.h.
#include "raycast_bench.h"

#include <cstdio>

#include "bench_common.h"
#include "cpu_raycast.h"
#include "embree_raycast.h"
#include "gpu_raycast.h"
#include "rays.h"

namespace vkray::bench {

namespace {

using json = nlohmann::ordered_json;

/// Times `repetitions` passes of `pass` (which returns its own time in ms,
/// or a negative number to be timed by the host clock), after `warmups`
/// untimed ones.
template <typename Pass>
Throughput measure(size_t rays, uint32_t warmups, uint32_t repetitions, Pass pass) {
  for (uint32_t i = 0; i < warmups; ++i) pass();
  std::vector<double> runs;
  for (uint32_t i = 0; i < repetitions; ++i) {
    auto start = Clock::now();
    double ms = pass();
    runs.push_back(ms >= 0 ? ms : ms_since(start));
  }
  return throughput(rays, std::move(runs));
}

json figures(const Throughput& t, double embree_mrays) {
  json out;
  out["mrays_per_s"] = t.mrays_per_s;
  out["ms"] = t.ms;
  if (embree_mrays > 0) out["ratio_to_embree"] = t.mrays_per_s / embree_mrays;
  out["runs_ms"] = t.runs_ms;
  return out;
}

json accel_stats(const AccelStats& s) {
  json out;
  out["build_ms"] = s.build_ms;
  out["sah_cost"] = s.sah_cost;
  out["nodes"] = s.nodes;
  out["depth"] = s.depth;
  out["leaf_sizes"] = s.leaf_sizes;
  return out;
}

void progress(const std::string& line) { std::fprintf(stderr, "vkray_bench: %s\n", line.c_str()); }

} // namespace

json bench_raycast(gpu::Context& context, const BenchScene& scene, const RaycastOptions& options) {
  progress(scene.name + ": building the BVHs");
  SceneBuffers buffers = compile_scene(scene.scene, scene.scene.settings);
  json out;
  out["scene"] = scene.name;
  out["source"] = scene.source;
  out["triangles"] = buffers.triangles.size();
  out["image"] = {buffers.width(), buffers.height()};
  out["bvh"] = {{"blas", accel_stats(buffers.blas_stats)},
                {"tlas", accel_stats(buffers.tlas_stats)},
                {"blas_leaf_size", AccelOptions{}.blas_leaf_size},
                {"stack_size", buffers.stack_size}};

  // the rays: primary, then shadow and diffuse from the primary hits (found
  // by the CPU reference, which is also its warm-up)
  RaySet primary = primary_rays(buffers);
  std::vector<BenchResult> primary_hits = trace_cpu(buffers, primary.rays, false, options.threads);
  float epsilon = 1e-4f * scene_radius(buffers);
  SecondaryRays secondary = secondary_rays(buffers, primary, primary_hits, epsilon);
  const RaySet* sets[] = {&primary, &secondary.shadow, &secondary.diffuse};

  progress(scene.name + ": Embree build");
  EmbreeTracer embree(scene.scene, options.threads);
  out["embree"] = {{"build_ms", embree.build_ms()}, {"triangles", embree.triangles()}};

  progress(scene.name + ": upload and JIT");
  GpuRaycaster gpu(context, buffers, primary.rays.size());
  out["lavapipe_setup"] = {{"upload_ms", gpu.upload_ms()},
                           {"pipeline_creation_ms", gpu.creation_ms()},
                           {"first_dispatch_ms_closest_hit", gpu.first_dispatch_ms(false)},
                           {"first_dispatch_ms_any_hit", gpu.first_dispatch_ms(true)},
                           {"empty_dispatch_ms", gpu.empty_dispatch_ms()}};

  json rays;
  for (const RaySet* set : sets) {
    progress(scene.name + ": " + set->name + " rays (" + std::to_string(set->rays.size()) + ")");
    size_t n = set->rays.size();
    std::vector<BenchResult> embree_results, gpu_results, cpu_results;
    Throughput e = measure(n, 1, options.repetitions, [&] {
      embree_results = embree.trace(set->rays, set->any_hit, options.threads);
      return -1.0;
    });
    gpu.upload_rays(set->rays);
    Throughput g = measure(n, 1, options.repetitions, [&] { return gpu.trace(set->any_hit); });
    gpu_results = gpu.results();
    Throughput c = measure(n, 0, options.repetitions, [&] {
      cpu_results = trace_cpu(buffers, set->rays, set->any_hit, options.threads);
      return -1.0;
    });

    json r;
    r["rays"] = n;
    r["mode"] = set->any_hit ? "any_hit" : "closest_hit";
    r["hit_fraction"] = hit_fraction(embree_results);
    r["embree"] = figures(e, 0);
    r["lavapipe"] = figures(g, e.mrays_per_s);
    r["lavapipe"]["agreement_with_embree"] = agreement(gpu_results, embree_results, set->any_hit);
    r["cpu_reference"] = figures(c, e.mrays_per_s);
    r["cpu_reference"]["agreement_with_embree"] =
        agreement(cpu_results, embree_results, set->any_hit);
    r["lavapipe_vs_cpu_reference"] = c.mrays_per_s > 0 ? g.mrays_per_s / c.mrays_per_s : 0;
    rays[set->name] = r;
  }
  out["rays"] = rays;
  out["peak_rss_mib_so_far"] = peak_rss_mib();
  return out;
}

json bench_leaf_sizes(gpu::Context& context, const BenchScene& scene,
                      const std::vector<uint32_t>& leaf_sizes, uint32_t reference,
                      const RaycastOptions& options) {
  json out;
  out["scene"] = scene.name;
  out["rays"] = "primary";
  out["device"] = "lavapipe";
  out["reference_leaf_size"] = reference;
  json sizes = json::array();
  double reference_mrays = 0;
  for (uint32_t leaf : leaf_sizes) {
    progress(scene.name + ": BLAS leaf size " + std::to_string(leaf));
    SceneBuffers buffers =
        compile_scene(scene.scene, scene.scene.settings, AccelOptions{.blas_leaf_size = leaf});
    RaySet primary = primary_rays(buffers);
    Throughput g;
    {
      GpuRaycaster gpu(context, buffers, primary.rays.size());
      gpu.upload_rays(primary.rays);
      g = measure(primary.rays.size(), 1, options.repetitions, [&] { return gpu.trace(false); });
    }
    json s;
    s["blas_leaf_size"] = leaf;
    s["mrays_per_s"] = g.mrays_per_s;
    s["ms"] = g.ms;
    s["runs_ms"] = g.runs_ms;
    s["blas"] = accel_stats(buffers.blas_stats);
    sizes.push_back(s);
    if (leaf == reference) reference_mrays = g.mrays_per_s;
  }
  uint32_t fastest = 0;
  double best = -1;
  for (json& s : sizes) {
    double mrays = s["mrays_per_s"];
    s["ratio_to_reference"] = reference_mrays > 0 ? mrays / reference_mrays : 0;
    if (mrays > best) {
      best = mrays;
      fastest = s["blas_leaf_size"];
    }
  }
  out["sizes"] = sizes;
  out["fastest_leaf_size"] = fastest;
  return out;
}

} // namespace vkray::bench
