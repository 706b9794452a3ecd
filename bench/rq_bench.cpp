// rq_bench.cpp — see rq_bench.h.
#include "rq_bench.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "accel_structure.h"
#include "bench_common.h"
#include "core/error.h"
#include "cpu_raycast.h"
#include "embree_raycast.h"
#include "gpu_raycast.h"
#include "io/load_scene.h"
#include "rays.h"
#include "render/scene_buffers.h"
#include "rq_raycast.h"

namespace vkray::bench {

namespace {

using json = nlohmann::ordered_json;

void progress(const std::string& line) {
  std::fprintf(stderr, "vkray_bench: ray query: %s\n", line.c_str());
}

/// The 1-minute load average (getloadavg), or -1 when unknown.
double load_average() {
  double load[1] = {-1};
  return getloadavg(load, 1) == 1 ? load[0] : -1;
}

json figures(const Throughput& t) {
  return {{"mrays_per_s", t.mrays_per_s},
          {"ms", t.ms},
          {"median_mrays_per_s", t.median_mrays_per_s},
          {"runs_ms", t.runs_ms}};
}

/// The fastest, the median and every round of `runs_ms`.
json timings(const std::vector<double>& runs_ms) {
  return {{"ms", minimum(runs_ms)}, {"median_ms", median(runs_ms)}, {"runs_ms", runs_ms}};
}

/// The median over rounds of a[i] / b[i].
double median_ratio(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> ratios;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i)
    if (b[i] > 0) ratios.push_back(a[i] / b[i]);
  return median(ratios);
}

/// How the ray-query results `rq` agree with the software BVH's `sw`.
/// With `primitives` false the primitive indices are not compared (the
/// structure was built over another triangle order).
json agreement_with_software(const std::vector<BenchResult>& rq,
                             const std::vector<BenchResult>& sw, bool any_hit,
                             bool primitives = true) {
  size_t same = 0, same_t = 0, rq_only = 0, sw_only = 0;
  for (size_t i = 0; i < rq.size() && i < sw.size(); ++i) {
    if (rq[i].hit != sw[i].hit) {
      ++(rq[i].hit ? rq_only : sw_only);
      continue;
    }
    if (any_hit || rq[i].hit == 0) {
      ++same, ++same_t;
      continue;
    }
    bool t_close = std::abs(rq[i].t - sw[i].t) <= 1e-4f * std::max(1.0f, std::abs(sw[i].t));
    same_t += t_close;
    same += t_close && rq[i].instance == sw[i].instance && rq[i].primitive == sw[i].primitive;
  }
  double n = rq.empty() || rq.size() != sw.size() ? 0 : double(rq.size());
  auto fraction = [n](size_t k) { return n > 0 ? double(k) / n : 0.0; };
  json out;
  if (primitives || any_hit) out["same_hit_t_and_primitive"] = fraction(same);
  if (!any_hit) out["same_hit_and_t"] = fraction(same_t);
  out["hit_flag_differs"] = fraction(rq_only + sw_only);
  out["ray_query_hits_software_misses"] = fraction(rq_only);
  out["software_hits_ray_query_misses"] = fraction(sw_only);
  out["criterion"] = any_hit       ? "the same occluded flag"
                     : primitives ? "the same hit flag; hits: t within a relative 1e-4, the same "
                                    "instance and primitive (SceneBuffers::triangles order)"
                                  : "the same hit flag; hits: t within a relative 1e-4";
  return out;
}

/// Every mesh's triangles in the order of the scene's mesh (not the software
/// BVH's leaf order), meshes in SceneBuffers::meshes order.
std::vector<TriangleData> mesh_order_triangles(const Scene& scene) {
  std::vector<TriangleData> out;
  auto v4 = [](glm::vec3 p) { return vec4(p, 1.0f); };
  for (const Mesh& mesh : scene.meshes)
    for (const glm::uvec3& t : mesh.triangles)
      out.push_back({v4(mesh.positions[t.x]), v4(mesh.positions[t.y]), v4(mesh.positions[t.z])});
  return out;
}

/// The one-mesh scene's triangles in another order, its structure and kernel.
struct OrderVariant {
  std::string name;                    ///< "mesh_order", "median_order"
  std::vector<TriangleData> triangles; ///< the build input
  std::vector<uint32_t> order;         ///< triangles[i] = SceneBuffers::triangles[order[i]]; empty: unknown
  std::unique_ptr<HwAccel> accel;
  std::unique_ptr<RqRaycaster> rq;
  std::vector<double> ms;              ///< this ray set's rounds
};

/// The builds of the device's structures, compile_scene's BLAS and Embree's,
/// one of each per round in turn, after one warm-up round.
json bench_builds(gpu::Context& context, const BenchScene& scene, const RayQueryOptions& options) {
  std::vector<double> hw_blas, hw_blas_cpu, hw_tlas, compile_blas, compile_tlas, embree_ms;
  HwAccelStats last;
  const double load_before = load_average();
  for (uint32_t round = 0; round <= options.build_rounds; ++round) {
    progress(scene.name + ": build round " + std::to_string(round) +
             (round == 0 ? " (warm-up)" : ""));
    SceneBuffers buffers = compile_scene(scene.scene, scene.scene.settings,
                                         AccelOptions{.threads = options.threads});
    double embree_build;
    {
      EmbreeTracer embree(scene.scene, options.threads);
      embree_build = embree.build_ms();
    }
    HwAccel accel(context, buffers);
    if (round == 0) continue;
    last = accel.stats();
    hw_blas.push_back(last.blas_ms);
    hw_blas_cpu.push_back(last.blas_cpu_ms);
    hw_tlas.push_back(last.tlas_ms);
    compile_blas.push_back(buffers.blas_stats.build_ms);
    compile_tlas.push_back(buffers.tlas_stats.build_ms);
    embree_ms.push_back(embree_build);
  }
  json out;
  out["rounds"] = options.build_rounds;
  out["load_average_before"] = load_before;
  out["load_average_after"] = load_average();
  out["blas_count"] = last.blas_count;
  out["triangles"] = last.triangles;
  out["instances"] = last.instances;
  out["hw_blas"] = timings(hw_blas);
  out["hw_blas"]["cpu_ms_of_process"] = hw_blas_cpu;
  out["hw_blas"]["ratio_to_compile_scene"] = minimum(hw_blas) / minimum(compile_blas);
  out["hw_blas"]["ratio_to_embree"] = minimum(hw_blas) / minimum(embree_ms);
  out["hw_blas"]["median_ratio_to_compile_scene_same_round"] =
      median_ratio(hw_blas, compile_blas);
  out["hw_blas"]["median_ratio_to_embree_same_round"] = median_ratio(hw_blas, embree_ms);
  out["hw_tlas"] = timings(hw_tlas);
  out["hw_input_upload_ms"] = last.input_ms;
  out["compile_scene_blas"] = timings(compile_blas);
  out["compile_scene_tlas"] = timings(compile_tlas);
  out["embree"] = timings(embree_ms);
  out["hw_blas_bytes"] = last.blas_bytes;
  out["hw_blas_compacted_bytes"] = last.blas_compacted_bytes;
  out["hw_blas_scratch_bytes"] = last.blas_scratch_bytes;
  out["hw_tlas_bytes"] = last.tlas_bytes;
  return out;
}

} // namespace

json bench_ray_query(gpu::Context& context, const BenchScene& scene,
                     const RayQueryOptions& options) {
  json out;
  out["scene"] = scene.name;
  out["source"] = scene.source;
  out["builds"] = bench_builds(context, scene, options);

  progress(scene.name + ": compile_scene, rays, Embree");
  SceneBuffers buffers = compile_scene(scene.scene, scene.scene.settings,
                                       AccelOptions{.threads = options.threads});
  out["triangles"] = buffers.triangles.size();
  out["image"] = {buffers.width(), buffers.height()};
  out["software_bvh_bytes"] = buffers.blas.size() * sizeof(Bvh4Node) +
                              buffers.tlas.size() * sizeof(BvhNode) +
                              buffers.triangles.size() * sizeof(TriangleData);
  const RaySets ray_sets = bench_ray_sets(buffers, options.threads);
  const RaySet& primary = ray_sets.primary;
  const auto sets = ray_sets.all();
  EmbreeTracer embree(scene.scene, options.threads);

  progress(scene.name + ": device structures, upload and JIT");
  HwAccel accel(context, buffers);
  RqRaycaster rq(context, accel, primary.rays.size());
  // lavapipe's builder (Mesa 25.0) does not sort: its tree follows the order
  // of its input, so a one-mesh scene is also traced through structures built
  // over the mesh's own triangle order and over lavapipe_median_order's
  out["tree"] = {{"software_blas_sah_cost", buffers.blas_stats.sah_cost}};
  std::vector<OrderVariant> variants;
  if (buffers.meshes.size() == 1) {
    out["tree"]["lavapipe_model_sah_cost_leaf_order"] =
        lavapipe_median_split_sah_cost(buffers.triangles);
    variants.push_back({"mesh_order", mesh_order_triangles(scene.scene), {}});
    auto order_start = Clock::now();
    OrderVariant median{"median_order", {}, lavapipe_median_order(buffers.triangles)};
    out["tree"]["lavapipe_median_order_ms"] = ms_since(order_start);
    for (uint32_t i : median.order) median.triangles.push_back(buffers.triangles[i]);
    variants.push_back(std::move(median));
    for (OrderVariant& v : variants) {
      out["tree"]["lavapipe_model_sah_cost_" + v.name] = lavapipe_median_split_sah_cost(v.triangles);
      v.accel = std::make_unique<HwAccel>(context, buffers, v.triangles);
      v.rq = std::make_unique<RqRaycaster>(context, *v.accel, primary.rays.size());
    }
  }
  RaycastKernels kernels(context);
  GpuRaycaster sw(context, kernels, buffers, primary.rays.size());
  auto or_null = [](std::optional<double> v) { return v ? json(*v) : json(nullptr); };
  out["setup"] = {{"ray_query_pipeline_creation_ms", rq.creation_ms()},
                  {"ray_query_first_dispatch_ms_closest_hit", rq.first_dispatch_ms(false)},
                  {"ray_query_first_dispatch_ms_any_hit", rq.first_dispatch_ms(true)},
                  {"software_pipeline_creation_ms", sw.creation_ms()},
                  {"software_first_dispatch_ms_closest_hit", or_null(sw.first_dispatch_ms(false))},
                  {"software_first_dispatch_ms_any_hit", or_null(sw.first_dispatch_ms(true))}};

  json rays;
  const double load_before = load_average();
  for (const RaySet* set : sets) {
    progress(scene.name + ": " + set->name + " rays (" + std::to_string(set->rays.size()) + ")");
    const size_t n = set->rays.size();
    sw.upload_rays(set->rays);
    rq.upload_rays(set->rays);
    for (OrderVariant& v : variants) v.rq->upload_rays(set->rays), v.ms.clear();
    std::vector<BenchResult> embree_results;
    auto embree_pass = [&] {
      auto start = Clock::now();
      embree_results = embree.trace(set->rays, set->any_hit, options.threads);
      return ms_since(start);
    };
    // warm-ups, then each kernel and Embree in turn, round by round
    sw.trace(set->any_hit);
    rq.trace(set->any_hit);
    for (OrderVariant& v : variants) v.rq->trace(set->any_hit);
    embree_pass();
    std::vector<double> sw_ms, rq_ms, embree_ms;
    for (uint32_t r = 0; r < options.repetitions; ++r) {
      sw_ms.push_back(sw.trace(set->any_hit));
      rq_ms.push_back(rq.trace(set->any_hit));
      for (OrderVariant& v : variants) v.ms.push_back(v.rq->trace(set->any_hit));
      embree_ms.push_back(embree_pass());
    }
    const Throughput s = throughput(n, sw_ms), q = throughput(n, rq_ms),
                     e = throughput(n, embree_ms);
    std::vector<BenchResult> sw_results = sw.results(), rq_results = rq.results();

    json r;
    r["rays"] = n;
    r["mode"] = set->any_hit ? "any_hit" : "closest_hit";
    r["hit_fraction"] = hit_fraction(sw_results);
    r["ray_query"] = figures(q);
    r["software_bvh"] = figures(s);
    r["embree"] = figures(e);
    r["ray_query_over_software"] = s.ms / q.ms;
    r["ray_query_over_software_median_same_round"] = median_ratio(sw_ms, rq_ms);
    r["ray_query_ratio_to_embree"] = e.ms / q.ms;
    r["software_ratio_to_embree"] = e.ms / s.ms;
    r["ray_query_agreement_with_software"] =
        agreement_with_software(rq_results, sw_results, set->any_hit);
    r["ray_query_agreement_with_embree"] = agreement(rq_results, embree_results, set->any_hit);
    r["software_agreement_with_embree"] = agreement(sw_results, embree_results, set->any_hit);
    for (OrderVariant& v : variants) {
      const Throughput m = throughput(n, v.ms);
      std::vector<BenchResult> results = v.rq->results();
      // one mesh (first triangle 0): a permuted build's primitive i is order[i]
      if (!v.order.empty())
        for (BenchResult& h : results)
          if (h.hit != 0 && !set->any_hit) h.primitive = v.order[h.primitive];
      json& f = r["ray_query_" + v.name] = figures(m);
      f["over_software"] = s.ms / m.ms;
      f["over_software_median_same_round"] = median_ratio(sw_ms, v.ms);
      f["agreement_with_software"] =
          agreement_with_software(results, sw_results, set->any_hit, !v.order.empty());
    }
    rays[set->name] = r;
  }
  out["load_average_before_rays"] = load_before;
  out["load_average_after_rays"] = load_average();
  out["rays"] = rays;
  out["peak_rss_mib_so_far"] = peak_rss_mib();
  return out;
}

BenchScene triangulated_scene(const std::string& name, const std::filesystem::path& path,
                              uint32_t size, glm::vec3 light) {
  BenchScene out{name, path.string() + " (quads as two triangles each)", load_scene(path)};
  Scene& scene = out.scene;
  for (size_t i = 0; i < scene.shapes.size(); ++i) {
    Shape& shape = scene.shapes[i];
    if (shape.type == ShapeType::mesh) continue;
    if (shape.type != ShapeType::quad)
      throw InputError(path.string() + ": shapes[" + std::to_string(i) +
                       "] is neither a quad nor a mesh; the ray-query benchmark takes triangles");
    Mesh quad;
    quad.name = path.filename().string() + ": shapes[" + std::to_string(i) + "]";
    quad.positions = {shape.corner, shape.corner + shape.edge_u,
                      shape.corner + shape.edge_u + shape.edge_v, shape.corner + shape.edge_v};
    quad.triangles = {{0, 1, 2}, {0, 2, 3}};
    scene.meshes.push_back(std::move(quad));
    shape.type = ShapeType::mesh;
    shape.mesh = int32_t(scene.meshes.size() - 1);
  }
  scene.settings.width = scene.settings.height = size;
  Light point;
  point.type = LightType::point;
  point.position = light;
  scene.lights.insert(scene.lights.begin(), point);
  return out;
}

} // namespace vkray::bench
