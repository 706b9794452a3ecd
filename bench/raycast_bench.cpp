// raycast_bench.cpp — see raycast_bench.h.
#include "raycast_bench.h"

#include <cstdio>
#include <functional>
#include <memory>

#include "bench_common.h"
#include "cpu/scene_intersect.h"
#include "cpu_raycast.h"
#include "embree_raycast.h"
#include "gpu_raycast.h"
#include "rays.h"

namespace vkray::bench {

namespace {

using json = nlohmann::ordered_json;

json or_null(std::optional<double> value) { return value ? json(*value) : json(nullptr); }

json figures(const Throughput& t, const Throughput* embree) {
  json out;
  out["mrays_per_s"] = t.mrays_per_s;
  out["ms"] = t.ms;
  if (embree && embree->mrays_per_s > 0)
    out["ratio_to_embree"] = t.mrays_per_s / embree->mrays_per_s;
  out["median_mrays_per_s"] = t.median_mrays_per_s;
  if (embree && embree->median_mrays_per_s > 0)
    out["median_ratio_to_embree"] = t.median_mrays_per_s / embree->median_mrays_per_s;
  out["runs_ms"] = t.runs_ms;
  return out;
}

json accel_stats(const AccelStats& s) {
  json out;
  out["build_ms"] = s.build_ms;
  out["sah_cost"] = s.sah_cost;
  out["nodes"] = s.nodes;
  out["depth"] = s.depth;
  out["node_depth"] = s.node_depth;
  out["leaf_sizes"] = s.leaf_sizes;
  return out;
}

/// Mean BVH nodes (TLAS and BLAS) the CPU reference visits per ray, closest hit.
double nodes_visited_per_ray(const SceneBuffers& scene, const std::vector<BenchRay>& rays) {
  uint64_t visited = 0;
  for (const BenchRay& r : rays) {
    cpu::Ray ray{r.origin, r.direction};
    cpu::Hit hit;
    uint32_t v = 0;
    cpu::intersect_scene_counted(scene, {}, ray, r.t_min, r.t_max, 0, false, hit, v);
    visited += v;
  }
  return rays.empty() ? 0 : double(visited) / double(rays.size());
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
  const RaySets ray_sets = bench_ray_sets(buffers, options.threads);
  const RaySet& primary = ray_sets.primary;
  const auto sets = ray_sets.all();

  progress(scene.name + ": Embree build");
  EmbreeTracer embree(scene.scene, options.threads);
  out["embree"] = {{"build_ms", embree.build_ms()}, {"triangles", embree.triangles()}};

  progress(scene.name + ": upload and JIT");
  RaycastKernels kernels(context);
  GpuRaycaster gpu(context, kernels, buffers, primary.rays.size());
  out["lavapipe_setup"] = {{"upload_ms", gpu.upload_ms()},
                           {"pipeline_creation_ms", gpu.creation_ms()},
                           {"first_dispatch_ms_closest_hit", or_null(gpu.first_dispatch_ms(false))},
                           {"first_dispatch_ms_any_hit", or_null(gpu.first_dispatch_ms(true))},
                           {"empty_dispatch_ms", gpu.empty_dispatch_ms()}};

  json rays;
  for (const RaySet* set : sets) {
    progress(scene.name + ": " + set->name + " rays (" + std::to_string(set->rays.size()) + ")");
    size_t n = set->rays.size();
    std::vector<BenchResult> embree_results, gpu_results, cpu_results;
    auto embree_pass = [&] {
      embree_results = embree.trace(set->rays, set->any_hit, options.threads);
      return -1.0;
    };
    auto gpu_pass = [&] { return gpu.trace(set->any_hit); };
    auto cpu_pass = [&] {
      cpu_results = trace_cpu(buffers, set->rays, set->any_hit, options.threads);
      return -1.0;
    };
    // warm-ups: Embree's first queries, lavapipe's first run over these rays
    gpu.upload_rays(set->rays);
    embree_pass();
    gpu_pass();
    std::vector<Throughput> t =
        measure_interleaved(n, options.repetitions, {embree_pass, gpu_pass, cpu_pass});
    const Throughput &e = t[0], &g = t[1], &c = t[2];
    gpu_results = gpu.results();

    json r;
    r["rays"] = n;
    r["mode"] = set->any_hit ? "any_hit" : "closest_hit";
    r["hit_fraction"] = hit_fraction(embree_results);
    r["embree"] = figures(e, nullptr);
    r["lavapipe"] = figures(g, &e);
    r["lavapipe"]["agreement_with_embree"] = agreement(gpu_results, embree_results, set->any_hit);
    r["cpu_reference"] = figures(c, &e);
    r["cpu_reference"]["agreement_with_embree"] =
        agreement(cpu_results, embree_results, set->any_hit);
    r["lavapipe_vs_cpu_reference"] = c.mrays_per_s > 0 ? g.mrays_per_s / c.mrays_per_s : 0;
    if (!set->any_hit) r["bvh_nodes_visited_per_ray"] = nodes_visited_per_ray(buffers, set->rays);
    rays[set->name] = r;
  }
  out["rays"] = rays;
  out["peak_rss_mib_so_far"] = peak_rss_mib();
  return out;
}

json bench_leaf_sizes(gpu::Context& context, RaycastKernels& kernels, const BenchScene& scene,
                      const std::vector<uint32_t>& leaf_sizes, uint32_t reference,
                      const RaycastOptions& options) {
  json out;
  out["scene"] = scene.name;
  out["rays"] = "primary";
  out["device"] = "lavapipe";
  out["reference_leaf_size"] = reference;
  // every tree built and uploaded first, then timed in turn, round by round
  std::vector<std::unique_ptr<GpuRaycaster>> gpus;
  std::vector<AccelStats> stats;
  size_t rays = 0;
  for (uint32_t leaf : leaf_sizes) {
    progress(scene.name + ": BLAS leaf size " + std::to_string(leaf));
    SceneBuffers buffers =
        compile_scene(scene.scene, scene.scene.settings, AccelOptions{.blas_leaf_size = leaf});
    RaySet primary = primary_rays(buffers);
    rays = primary.rays.size();
    gpus.push_back(std::make_unique<GpuRaycaster>(context, kernels, buffers, rays));
    gpus.back()->upload_rays(primary.rays);
    gpus.back()->trace(false); // warm-up
    stats.push_back(buffers.blas_stats);
  }
  std::vector<std::function<double()>> passes;
  for (auto& gpu : gpus) passes.push_back([&gpu] { return gpu->trace(false); });
  std::vector<Throughput> t = measure_interleaved(rays, options.repetitions, passes);

  json sizes = json::array();
  double reference_mrays = 0;
  for (size_t i = 0; i < leaf_sizes.size(); ++i) {
    json s;
    s["blas_leaf_size"] = leaf_sizes[i];
    s["mrays_per_s"] = t[i].mrays_per_s;
    s["ms"] = t[i].ms;
    s["median_mrays_per_s"] = t[i].median_mrays_per_s;
    s["runs_ms"] = t[i].runs_ms;
    s["blas"] = accel_stats(stats[i]);
    // the SAH may stop splitting before the cap binds: say when it did not matter
    for (size_t j = 0; j < i; ++j) {
      if (stats[j].nodes == stats[i].nodes && stats[j].sah_cost == stats[i].sah_cost &&
          stats[j].leaf_sizes == stats[i].leaf_sizes) {
        s["same_tree_as_leaf_size"] = leaf_sizes[j];
        break;
      }
    }
    sizes.push_back(s);
    if (leaf_sizes[i] == reference) reference_mrays = t[i].mrays_per_s;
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
