// wide_bench.cpp — see wide_bench.h.
#include "wide_bench.h"

#include <cmath>
#include <cstdio>
#include <functional>

#include "bench_common.h"
#include "core/error.h"
#include "cpu/scene_intersect.h"
#include "cpu_raycast.h"
#include "embree_raycast.h"
#include "gpu_raycast.h"
#include "rays.h"
#include "wide_bvh.h"
#include "wide_raycast.h"

namespace vkray::bench {

namespace {

using json = nlohmann::ordered_json;

void progress(const std::string& line) { std::fprintf(stderr, "vkray_bench: %s\n", line.c_str()); }

/// A wide traversal's hits against the binary one's: the same answer where
/// both hit or both miss and, for closest hits, t within 1e-6 relative;
/// among those, how many name another primitive (ties: a shared edge, hit
/// at the same t up to rounding by two triangles, goes to whichever the
/// traversal order tests first).
json against_binary(const std::vector<BenchResult>& wide, const std::vector<BenchResult>& binary,
                    bool any_hit) {
  size_t same = 0, other_primitive = 0, exact_ties = 0;
  for (size_t i = 0; i < wide.size() && i < binary.size(); ++i) {
    const BenchResult &w = wide[i], &b = binary[i];
    if (w.hit != b.hit) continue;
    if (any_hit || w.hit == 0) {
      ++same;
      continue;
    }
    if (std::abs(w.t - b.t) > 1e-6f * std::abs(b.t)) continue;
    ++same;
    if (w.primitive != b.primitive) {
      ++other_primitive;
      exact_ties += w.t == b.t;
    }
  }
  double n = double(std::max<size_t>(binary.size(), 1));
  json out;
  out["agreement"] = double(same) / n;
  out["rays_disagreeing"] = binary.size() - same;
  if (!any_hit) {
    out["agreeing_on_another_primitive"] = other_primitive;
    out["of_which_at_exactly_the_same_t"] = exact_ties;
  }
  return out;
}

/// The median over the rounds of binary's pass time over `t`'s in the same
/// round: the speed-up least disturbed by load that comes and goes.
double same_round_ratio(const Throughput& t, const Throughput& binary) {
  std::vector<double> ratios;
  for (size_t i = 0; i < t.runs_ms.size() && i < binary.runs_ms.size(); ++i)
    if (t.runs_ms[i] > 0) ratios.push_back(binary.runs_ms[i] / t.runs_ms[i]);
  return median(ratios);
}

json figures(const Throughput& t, const Throughput& embree, const Throughput& binary) {
  json out;
  out["mrays_per_s"] = t.mrays_per_s;
  out["ms"] = t.ms;
  out["ratio_to_binary"] = binary.mrays_per_s > 0 ? t.mrays_per_s / binary.mrays_per_s : 0;
  out["ratio_to_embree"] = embree.mrays_per_s > 0 ? t.mrays_per_s / embree.mrays_per_s : 0;
  out["median_mrays_per_s"] = t.median_mrays_per_s;
  out["median_ratio_to_binary"] =
      binary.median_mrays_per_s > 0 ? t.median_mrays_per_s / binary.median_mrays_per_s : 0;
  out["same_round_ratio_to_binary"] = same_round_ratio(t, binary);
  out["same_round_ratio_to_embree"] = 1 / std::max(same_round_ratio(embree, t), 1e-9);
  out["runs_ms"] = t.runs_ms;
  return out;
}

} // namespace

json bench_wide(gpu::Context& context, const BenchScene& scene, const RaycastOptions& options) {
  progress(scene.name + " (wide BVH): building the BVHs");
  SceneBuffers buffers = compile_scene(scene.scene, scene.scene.settings);
  if (buffers.meshes.size() != 1)
    throw RuntimeError("wide BVH benchmark: scene '" + scene.name + "' is not one mesh");
  // the binary tree the collapses start from (the renderer's BLAS is 4-wide)
  const std::vector<BvhNode> binary_nodes = binary_blas(scene.scene);
  const uint32_t root = 0;

  auto start = Clock::now();
  Bvh4 bvh4 = collapse_bvh4(binary_nodes, root);
  double bvh4_ms = ms_since(start);
  start = Clock::now();
  Bvh8 bvh8 = collapse_bvh8(binary_nodes, root, buffers.triangles);
  double bvh8_ms = ms_since(start);
  start = Clock::now();
  std::vector<Bvh4QuantizedNode> bvh4q = quantize_bvh4(bvh4);
  double bvh4q_ms = ms_since(start);
  std::string bvh4_check = check_bvh4(bvh4, binary_nodes, root, buffers.triangles);
  if (bvh4_check.empty()) bvh4_check = check_bvh4_quantized(bvh4q, bvh4);
  std::string bvh8_check = check_bvh8(bvh8, binary_nodes, root);
  if (!bvh4_check.empty()) throw RuntimeError("wide BVH benchmark: " + bvh4_check);
  if (!bvh8_check.empty()) throw RuntimeError("wide BVH benchmark: " + bvh8_check);

  json out;
  out["scene"] = scene.name;
  out["triangles"] = buffers.triangles.size();
  out["image"] = {buffers.width(), buffers.height()};
  out["trees"] = {
      {"binary", {{"nodes", binary_nodes.size()}, {"depth", buffers.blas_stats.depth},
                  {"bytes", binary_nodes.size() * sizeof(BvhNode)}, {"texels_per_node", 4}}},
      {"bvh4", {{"nodes", bvh4.nodes.size()}, {"depth", bvh4.depth},
                {"bytes", bvh4.nodes.size() * sizeof(Bvh4Node)},
                {"texels_per_node", BVH4_NODE_TEXELS}, {"collapse_ms", bvh4_ms},
                {"invariants", "checked: every triangle once, every box holds its subtree"}}},
      {"bvh4_quantized", {{"nodes", bvh4q.size()}, {"depth", bvh4.depth},
                          {"bytes", bvh4q.size() * sizeof(Bvh4QuantizedNode)},
                          {"texels_per_node", BVH4_QUANTIZED_NODE_TEXELS},
                          {"quantize_ms", bvh4q_ms},
                          {"invariants", "checked: every decoded box holds the BVH4's float box"}}},
      {"bvh8", {{"nodes", bvh8.nodes.size()}, {"depth", bvh8.depth},
                {"bytes", bvh8.nodes.size() * sizeof(Bvh8Node)},
                {"texels_per_node", BVH8_NODE_TEXELS}, {"collapse_ms", bvh8_ms},
                {"invariants", "checked: every triangle once, every decoded box holds its subtree"}}}};

  // the rays of raycast_bench: primary, then shadow and diffuse from the
  // primary hits found by the CPU reference
  const RaySets ray_sets = bench_ray_sets(buffers, options.threads);
  const RaySet& primary = ray_sets.primary;
  const auto sets = ray_sets.all();

  progress(scene.name + " (wide BVH): Embree build, upload and JIT");
  EmbreeTracer embree(scene.scene, options.threads);
  RaycastKernels kernels(context);
  GpuRaycaster binary(context, kernels, buffers, primary.rays.size());
  WideRaycaster wide(context, buffers, bvh4, bvh4q, bvh8, primary.rays.size());
  out["first_dispatch_ms"] = {
      {"binary_closest_hit", binary.first_dispatch_ms(false).value_or(0)},
      {"binary_any_hit", binary.first_dispatch_ms(true).value_or(0)},
      {"bvh4_closest_hit", wide.first_dispatch_ms(WideFormat::bvh4, false)},
      {"bvh4_any_hit", wide.first_dispatch_ms(WideFormat::bvh4, true)},
      {"bvh4_stack_distances_closest_hit",
       wide.first_dispatch_ms(WideFormat::bvh4_stack_distances, false)},
      {"bvh4_quantized_closest_hit", wide.first_dispatch_ms(WideFormat::bvh4_quantized, false)},
      {"bvh4_quantized_any_hit", wide.first_dispatch_ms(WideFormat::bvh4_quantized, true)},
      {"bvh8_closest_hit", wide.first_dispatch_ms(WideFormat::bvh8, false)},
      {"bvh8_any_hit", wide.first_dispatch_ms(WideFormat::bvh8, true)}};

  json rays;
  for (const RaySet* set : sets) {
    progress(scene.name + " (wide BVH): " + set->name + " rays (" +
             std::to_string(set->rays.size()) + ")");
    const bool any = set->any_hit;
    std::vector<BenchResult> embree_results;
    auto embree_pass = [&] {
      embree_results = embree.trace(set->rays, any, options.threads);
      return -1.0;
    };
    auto binary_pass = [&] { return binary.trace(any); };
    auto bvh4_pass = [&] { return wide.trace(WideFormat::bvh4, any); };
    auto bvh4d_pass = [&] { return wide.trace(WideFormat::bvh4_stack_distances, any); };
    auto bvh8_pass = [&] { return wide.trace(WideFormat::bvh8, any); };
    binary.upload_rays(set->rays);
    wide.upload_rays(set->rays);
    // warm-ups, then the rounds, every back end once a round
    // (any hit stops at the first hit: there the stack's distances change nothing)
    auto bvh4q_pass = [&] { return wide.trace(WideFormat::bvh4_quantized, any); };
    auto bvh4i_pass = [&] { return wide.trace(WideFormat::bvh4_inline_leaves, any); };
    std::vector<std::function<double()>> passes{embree_pass, binary_pass, bvh4_pass, bvh8_pass,
                                                bvh4q_pass, bvh4i_pass};
    if (!any) passes.push_back(bvh4d_pass);
    for (auto& pass : passes) pass();
    std::vector<Throughput> t = measure_interleaved(set->rays.size(), options.repetitions, passes);
    std::vector<BenchResult> binary_results = binary.results();
    wide.trace(WideFormat::bvh4, any);
    std::vector<BenchResult> bvh4_results = wide.results(WideFormat::bvh4);
    wide.trace(WideFormat::bvh8, any);
    std::vector<BenchResult> bvh8_results = wide.results(WideFormat::bvh8);
    wide.trace(WideFormat::bvh4_quantized, any);
    std::vector<BenchResult> bvh4q_results = wide.results(WideFormat::bvh4_quantized);
    wide.trace(WideFormat::bvh4_inline_leaves, any);
    std::vector<BenchResult> bvh4i_results = wide.results(WideFormat::bvh4_inline_leaves);
    std::vector<BenchResult> bvh4d_results;
    if (!any) {
      wide.trace(WideFormat::bvh4_stack_distances, any);
      bvh4d_results = wide.results(WideFormat::bvh4_stack_distances);
    }

    json work;
    if (!any) {
      double visited = 0;
      for (const BenchRay& ray : set->rays) {
        cpu::Ray cray{ray.origin, ray.direction};
        cpu::Hit hit;
        uint32_t v = 0;
        cpu::intersect_scene_counted(buffers, {}, cray, ray.t_min, ray.t_max, 0, false, hit, v);
        visited += v;
      }
      work["binary_nodes_per_ray_cpu_reference"] = visited / double(std::max<size_t>(set->rays.size(), 1));
    }
    for (auto [format, name] : {std::pair{WideFormat::bvh4, "bvh4"},
                                {WideFormat::bvh4_quantized, "bvh4_quantized"},
                                {WideFormat::bvh4_inline_leaves, "bvh4_inline_leaves"},
                                {WideFormat::bvh8, "bvh8"}}) {
      auto [nodes, triangles] = wide.work_per_ray(format, any);
      work[name] = {{"nodes_per_ray", nodes}, {"triangles_per_ray", triangles}};
    }

    json r;
    r["rays"] = set->rays.size();
    r["work"] = work;
    r["mode"] = any ? "any_hit" : "closest_hit";
    r["hit_fraction"] = hit_fraction(embree_results);
    r["embree"] = {{"mrays_per_s", t[0].mrays_per_s}, {"ms", t[0].ms},
                   {"median_mrays_per_s", t[0].median_mrays_per_s}, {"runs_ms", t[0].runs_ms}};
    r["binary"] = figures(t[1], t[0], t[1]);
    r["binary"]["agreement_with_embree"] = agreement(binary_results, embree_results, any);
    // each wide variant: its speed, its hits against the binary walk's and Embree's
    const auto variant = [&](const char* name, const auto& timing, const auto& results) {
      r[name] = figures(timing, t[0], t[1]);
      r[name]["against_binary"] = against_binary(results, binary_results, any);
      r[name]["agreement_with_embree"] = agreement(results, embree_results, any);
    };
    variant("bvh4", t[2], bvh4_results);
    variant("bvh8", t[3], bvh8_results);
    variant("bvh4_quantized", t[4], bvh4q_results);
    variant("bvh4_inline_leaves", t[5], bvh4i_results);
    if (!any) {
      r["bvh4_stack_distances"] = figures(t[6], t[0], t[1]);
      r["bvh4_stack_distances"]["against_binary"] = against_binary(bvh4d_results, binary_results, any);
      r["bvh4_stack_distances"]["agreement_with_embree"] =
          agreement(bvh4d_results, embree_results, any);
    }
    rays[set->name] = r;
    progress(scene.name + " (wide BVH): " + set->name + ": binary " +
             std::to_string(t[1].mrays_per_s) + ", BVH4 " + std::to_string(t[2].mrays_per_s) +
             ", BVH8 " + std::to_string(t[3].mrays_per_s) +
             ", BVH4 quantized " + std::to_string(t[4].mrays_per_s) +
             ", BVH4 leaves inline " + std::to_string(t[5].mrays_per_s) +
             (any ? "" : ", BVH4 stack distances " + std::to_string(t[6].mrays_per_s)) + ", Embree " +
             std::to_string(t[0].mrays_per_s) + " Mrays/s");
  }
  out["rays"] = rays;
  out["peak_rss_mib_so_far"] = peak_rss_mib();
  return out;
}

} // namespace vkray::bench
