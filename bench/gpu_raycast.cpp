// gpu_raycast.cpp — see gpu_raycast.h.
#include "gpu_raycast.h"

#include <algorithm>

#include "bench_common.h"
#include "core/error.h"
#include "gpu/shader_registry.h"
#include "gpu/work_runs.h"

namespace vkray::bench {

namespace {

/// The raycast kernel with the traversal's constants set as the renderer
/// sets them (gpu_renderer.cpp), in closest- or any-hit mode.
gpu::ComputePipelineDesc raycast_desc(uint32_t stack_size, bool use_bvh, bool any_hit,
                                      bool node_texels, bool lane_counters) {
  gpu::ComputePipelineDesc desc;
  desc.name = any_hit ? "raycast_bench (any hit)" : "raycast_bench (closest hit)";
  desc.spirv = shader_spirv("raycast_bench");
  if (desc.spirv.empty()) throw RuntimeError("no embedded SPIR-V for kernel 'raycast_bench'");
  desc.buffer_count = BENCH_BUFFER_COUNT;
  desc.texel_buffer_count = TEXEL_BINDING_COUNT;
  desc.texel_buffer_first = BINDING_BLAS_TEXELS;
  desc.push_constant_size = sizeof(PushConstants);
  desc.specialization = {{SPEC_USE_BVH, use_bvh ? 1u : 0u},
                         {SPEC_STACK_SIZE, stack_size},
                         {SPEC_MESH_BOUNDS, 0u},
                         {SPEC_BENCH_ANY_HIT, any_hit ? 1u : 0u},
                         {SPEC_NODE_TEXELS, node_texels ? 1u : 0u},
                         {SPEC_LANE_COUNTERS, lane_counters ? 1u : 0u}};
  return desc;
}

/// GpuScene, timing its construction into `ms`.
gpu::GpuScene timed_upload(gpu::Context& context, const SceneBuffers& scene, double& ms) {
  auto start = Clock::now();
  gpu::GpuScene uploaded(context, scene);
  ms = ms_since(start);
  return uploaded;
}

} // namespace

RaycastKernels::Kernel& RaycastKernels::get(uint32_t stack_size, bool use_bvh, bool any_hit,
                                            bool node_texels, bool lane_counters) {
  auto key = std::make_tuple(stack_size, use_bvh, any_hit, node_texels, lane_counters);
  auto it = kernels_.find(key);
  if (it != kernels_.end()) return *it->second;
  gpu::ComputePipeline pipeline(
      *context_, raycast_desc(stack_size, use_bvh, any_hit, node_texels, lane_counters));
  double ms = pipeline.creation_ms();
  auto kernel = std::make_unique<Kernel>(Kernel{std::move(pipeline), ms, std::nullopt});
  return *kernels_.emplace(key, std::move(kernel)).first->second;
}

GpuRaycaster::GpuRaycaster(gpu::Context& context, RaycastKernels& kernels,
                           const SceneBuffers& scene, size_t max_rays, bool use_bvh,
                           bool lane_counters)
    : context_(&context), scene_(timed_upload(context, scene, upload_ms_)),
      rays_(context, "bench rays", std::max<size_t>(max_rays, 1) * sizeof(BenchRay)),
      results_(context, "bench results", std::max<size_t>(max_rays, 1) * sizeof(BenchResult)),
      kernels_{nullptr, nullptr}, timer_(context) {
  buffers_ = scene_.bindings();
  buffers_.push_back(&rays_);
  buffers_.push_back(&results_);
  const PushConstants none = no_rays();
  for (bool any_hit : {false, true}) {
    RaycastKernels::Kernel& k =
        kernels.get(scene.stack_size, use_bvh, any_hit, scene_.texel_views_whole(), lane_counters);
    kernels_[any_hit] = &k;
    if (k.first_dispatch_ms) continue;
    creation_ms_ += k.creation_ms;
    gpu::ComputePipeline& pipeline = bound(any_hit);
    auto start = Clock::now();
    context_->submit_and_wait(
        [&](VkCommandBuffer cmd) { pipeline.record_dispatch(cmd, none, 1, 1, 1); });
    k.first_dispatch_ms = first_dispatch_ms_[any_hit] = ms_since(start);
  }
  gpu::ComputePipeline& pipeline = bound(false);
  auto start = Clock::now();
  context_->submit_and_wait(
      [&](VkCommandBuffer cmd) { pipeline.record_dispatch(cmd, none, 1, 1, 1); });
  empty_dispatch_ms_ = ms_since(start);
}

gpu::ComputePipeline& GpuRaycaster::bound(bool any_hit) {
  // the kernels may be shared with other scenes: point them at this one's buffers
  gpu::ComputePipeline& pipeline = kernels_[any_hit]->pipeline;
  pipeline.bind_buffers(buffers_);
  pipeline.bind_texel_buffers(scene_.texel_views());
  return pipeline;
}

void GpuRaycaster::upload_rays(const std::vector<BenchRay>& rays) {
  if (rays.size() * sizeof(BenchRay) > rays_.size())
    throw RuntimeError("GpuRaycaster: " + std::to_string(rays.size()) +
                       " rays exceed the buffers made for " +
                       std::to_string(rays_.size() / sizeof(BenchRay)));
  rays_.upload(rays);
  ray_count_ = rays.size();
}

double timed_ray_batches(gpu::Context& context, gpu::GpuTimer& timer, size_t ray_count,
                         const std::function<void(VkCommandBuffer, uint32_t, uint32_t)>& record) {
  const size_t batch = GpuRaycaster::max_rays_per_dispatch;
  double kernel_ms = 0;
  for (size_t first = 0; first < ray_count; first += batch) {
    auto count = uint32_t(std::min(batch, ray_count - first));
    context.submit_and_wait([&](VkCommandBuffer cmd) {
      timer.begin(cmd);
      record(cmd, uint32_t(first), count);
      timer.end(cmd);
    });
    std::optional<double> ms = timer.elapsed_ms();
    if (!ms) throw RuntimeError(context.device_name() + " gave no timestamps");
    kernel_ms += *ms;
  }
  return kernel_ms;
}

PushConstants no_rays() {
  PushConstants push{};
  push.work_counter = COUNTER_WORK_FIRST;
  return push;
}

double timed_raycast(gpu::Context& context, gpu::GpuTimer& timer, gpu::ComputePipeline& pipeline,
                     const gpu::Buffer& counters, size_t ray_count) {
  return timed_ray_batches(context, timer, ray_count, [&](VkCommandBuffer cmd, uint32_t first,
                                                          uint32_t count) {
    gpu::record_zero_work_counters(cmd, counters, 1);
    PushConstants push = no_rays();
    push.first_sample = first;
    push.sample_count = count;
    pipeline.record_dispatch(cmd, push, gpu::work_run_groups(context, count, BENCH_GROUP_SIZE), 1, 1);
  });
}

double GpuRaycaster::trace(bool any_hit) {
  return timed_raycast(*context_, timer_, bound(any_hit), scene_.counters(), ray_count_);
}

std::vector<uint32_t> GpuRaycaster::take_counters() {
  std::vector<uint32_t> words(COUNTER_COUNT);
  scene_.counters().download(words.data(), words.size() * sizeof(uint32_t), 0);
  scene_.counters().fill_zero();
  return words;
}

std::vector<BenchResult> GpuRaycaster::results() const {
  return results_.download_vector<BenchResult>(ray_count_);
}

} // namespace vkray::bench
