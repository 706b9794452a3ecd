// lanes_bench.cpp — see lanes_bench.h.
#include "lanes_bench.h"

#include <cstdio>

#include "bench_common.h"
#include "cpu_raycast.h"
#include "gpu/gpu_renderer.h"
#include "gpu_raycast.h"
#include "rays.h"
#include "render/render_config.h"
#include "io/load_scene.h"

namespace vkray::bench {

namespace {

using json = nlohmann::ordered_json;

/// Steps, lanes and their ratio at one COUNTER_LANES_* slot.
json slot_figures(const std::vector<uint32_t>& c, uint32_t slot, uint32_t subgroup_size) {
  double steps = c[slot], lanes = c[slot + 1];
  json out;
  out["subgroup_steps"] = steps;
  out["lanes"] = lanes;
  out["lanes_per_step"] = steps > 0 ? lanes / steps : 0;
  out["utilization"] = steps > 0 ? lanes / steps / subgroup_size : 0;
  return out;
}

} // namespace

json lane_figures(const std::vector<uint32_t>& c, uint32_t subgroup_size) {
  json out;
  out["subgroup_size"] = subgroup_size;
  out["queries"] = slot_figures(c, COUNTER_LANES_QUERY, subgroup_size);
  out["nodes"] = slot_figures(c, COUNTER_LANES_NODE, subgroup_size);
  out["triangles"] = slot_figures(c, COUNTER_LANES_TRIANGLE, subgroup_size);
  out["shapes"] = slot_figures(c, COUNTER_LANES_SHAPE, subgroup_size);
  out["blas_entries"] = slot_figures(c, COUNTER_LANES_BLAS, subgroup_size);
  if (c[COUNTER_LANES_PATH] > 0) out["path_turns"] = slot_figures(c, COUNTER_LANES_PATH, subgroup_size);
  const double rays = c[COUNTER_LANES_QUERY + 1];
  if (rays > 0) {
    const double nodes = c[COUNTER_LANES_NODE + 1], triangles = c[COUNTER_LANES_TRIANGLE + 1];
    const double shapes = c[COUNTER_LANES_SHAPE + 1], entries = c[COUNTER_LANES_BLAS + 1];
    out["per_ray"] = {{"nodes", nodes / rays},
                      {"triangles", triangles / rays},
                      {"shapes", shapes / rays},
                      {"blas_entries", entries / rays}};
    // what the traversal loads: a node, a triangle; an instance (and its
    // shape or mesh) per shape test and BLAS entry
    const double bytes = nodes * sizeof(BvhNode) + triangles * sizeof(TriangleData) +
                         shapes * (sizeof(InstanceData) + sizeof(ShapeData)) +
                         entries * (sizeof(InstanceData) + sizeof(MeshData));
    out["per_ray"]["bytes_loaded"] = bytes / rays;
    out["bytes_counted"] = "BvhNode " + std::to_string(sizeof(BvhNode)) + " B a node, TriangleData " +
                           std::to_string(sizeof(TriangleData)) + " B a triangle, InstanceData " +
                           std::to_string(sizeof(InstanceData)) + " B + ShapeData " +
                           std::to_string(sizeof(ShapeData)) + " B a shape test, + MeshData " +
                           std::to_string(sizeof(MeshData)) + " B a BLAS entry";
  }
  return out;
}

json bench_lanes_raycast(gpu::Context& context, const BenchScene& scene, uint32_t threads) {
  std::fprintf(stderr, "vkray_bench: %s: lane counts of the ray-cast kernel\n", scene.name.c_str());
  SceneBuffers buffers = compile_scene(scene.scene, scene.scene.settings);
  const RaySets ray_sets = bench_ray_sets(buffers, threads);
  const RaySet& primary = ray_sets.primary;
  const auto sets = ray_sets.all();
  RaycastKernels kernels(context);
  GpuRaycaster gpu(context, kernels, buffers, primary.rays.size(), true, /*lane_counters=*/true);
  const uint32_t subgroup = context.subgroup_size();
  json out;
  out["scene"] = scene.name;
  out["triangles"] = buffers.triangles.size();
  gpu.take_counters(); // the set-up's empty dispatches
  for (const RaySet* set : sets) {
    gpu.upload_rays(set->rays);
    gpu.trace(set->any_hit);
    json r = lane_figures(gpu.take_counters(), subgroup);
    r["rays"] = set->rays.size();
    out[set->name] = r;
  }
  return out;
}

json bench_lanes_path(const std::filesystem::path& path, uint32_t size, uint32_t spp) {
  std::fprintf(stderr, "vkray_bench: %s: lane counts of the path tracer\n", path.string().c_str());
  Scene scene = load_scene(path);
  RenderConfig config = scene_render_config(scene);
  config.settings.width = config.settings.height = size;
  config.settings.integrator = Integrator::path;
  config.lane_counters = true;
  SceneBuffers buffers = compile_scene(scene, config);
  gpu::GpuRenderer gpu(buffers, config, gpu::ContextOptions{.device = "lavapipe"});
  gpu.reset();
  gpu.render_samples(spp);
  json out = lane_figures(gpu.counters(), gpu.context().subgroup_size());
  out["scene"] = path.filename().string();
  out["image"] = {size, size};
  out["spp"] = spp;
  out["max_depth"] = config.settings.max_depth;
  const double samples = double(size) * size * spp;
  out["path_turns_per_sample"] = gpu.counters()[COUNTER_LANES_PATH + 1] / samples;
  out["queries_per_sample"] = gpu.counters()[COUNTER_LANES_QUERY + 1] / samples;
  return out;
}

} // namespace vkray::bench
