// build_bench.cpp — see build_bench.h.
#include "build_bench.h"

#include <cstdio>
#include <cstdlib>

#include "bench_common.h"
#include "bvh/build.h"
#include "embree_raycast.h"
#include "render/scene_buffers.h"

namespace vkray::bench {

namespace {

using json = nlohmann::ordered_json;

/// The 1-minute load average (getloadavg), or -1 when unknown.
double load_average() {
  double load[1] = {-1};
  return getloadavg(load, 1) == 1 ? load[0] : -1;
}

/// The bounds of every triangle of every mesh of `scene`, in one list.
std::vector<bvh::Bounds3> triangle_bounds(const Scene& scene) {
  std::vector<bvh::Bounds3> bounds;
  for (const Mesh& mesh : scene.meshes) {
    for (const glm::uvec3& t : mesh.triangles) {
      bvh::Bounds3 b;
      for (int k = 0; k < 3; ++k) b.grow(mesh.positions[t[k]]);
      bounds.push_back(b);
    }
  }
  return bounds;
}

json timing(const std::vector<double>& runs_ms, const std::vector<double>& embree_ms) {
  json out;
  out["ms"] = minimum(runs_ms);
  out["median_ms"] = median(runs_ms);
  out["ratio_to_embree"] = minimum(runs_ms) / minimum(embree_ms);
  std::vector<double> ratios;
  for (size_t i = 0; i < runs_ms.size(); ++i) ratios.push_back(runs_ms[i] / embree_ms[i]);
  out["median_ratio_to_embree_same_round"] = median(ratios);
  out["runs_ms"] = runs_ms;
  return out;
}

} // namespace

json bench_build(const BenchScene& scene, const BuildBenchOptions& options) {
  std::fprintf(stderr, "vkray_bench: %s: BLAS builds against Embree's\n", scene.name.c_str());
  const std::vector<bvh::Bounds3> bounds = triangle_bounds(scene.scene);
  const AccelOptions accel{.threads = options.threads};
  std::vector<double> compile_ms, builder_ms, embree_ms;
  double sah = 0;
  const double load_before = load_average();
  for (uint32_t round = 0; round <= options.repetitions; ++round) {
    SceneBuffers buffers = compile_scene(scene.scene, scene.scene.settings, accel);
    auto start = Clock::now();
    bvh::Bvh tree = bvh::build_bvh(bounds, {.max_leaf_size = accel.blas_leaf_size,
                                            .threads = options.threads});
    double tree_ms = ms_since(start);
    EmbreeTracer embree(scene.scene, options.threads);
    if (round == 0) continue; // the warm-up round
    compile_ms.push_back(buffers.blas_stats.build_ms);
    builder_ms.push_back(tree_ms);
    embree_ms.push_back(embree.build_ms());
    sah = buffers.blas_stats.sah_cost;
  }
  json out;
  out["scene"] = scene.name;
  out["triangles"] = bounds.size();
  out["threads"] = options.threads;
  out["blas_sah_cost"] = sah;
  out["load_average_before"] = load_before;
  out["load_average_after"] = load_average();
  out["compile_scene_blas"] = timing(compile_ms, embree_ms);
  out["build_bvh"] = timing(builder_ms, embree_ms);
  out["embree"] = {{"ms", minimum(embree_ms)},
                   {"median_ms", median(embree_ms)},
                   {"runs_ms", embree_ms}};
  return out;
}

} // namespace vkray::bench
