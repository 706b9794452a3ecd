// gpu_raycast.cpp — see gpu_raycast.h.
#include "gpu_raycast.h"

#include <algorithm>

#include "bench_common.h"
#include "core/error.h"
#include "gpu/shader_registry.h"

namespace vkray::bench {

namespace {

/// The raycast kernel with the traversal's constants set as the renderer
/// sets them (gpu_renderer.cpp), in closest- or any-hit mode.
gpu::ComputePipelineDesc raycast_desc(const SceneBuffers& scene, bool use_bvh, bool any_hit) {
  gpu::ComputePipelineDesc desc;
  desc.name = any_hit ? "raycast_bench (any hit)" : "raycast_bench (closest hit)";
  desc.spirv = shader_spirv("raycast_bench");
  if (desc.spirv.empty()) throw RuntimeError("no embedded SPIR-V for kernel 'raycast_bench'");
  desc.buffer_count = BENCH_BINDING_COUNT;
  desc.push_constant_size = sizeof(PushConstants);
  desc.specialization = {{SPEC_USE_BVH, use_bvh ? 1u : 0u},
                         {SPEC_STACK_SIZE, scene.stack_size},
                         {SPEC_MESH_BOUNDS, 0u},
                         {SPEC_BENCH_ANY_HIT, any_hit ? 1u : 0u}};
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

GpuRaycaster::GpuRaycaster(gpu::Context& context, const SceneBuffers& scene, size_t max_rays,
                           bool use_bvh)
    : context_(&context), scene_(timed_upload(context, scene, upload_ms_)),
      rays_(context, "bench rays", std::max<size_t>(max_rays, 1) * sizeof(BenchRay)),
      results_(context, "bench results", std::max<size_t>(max_rays, 1) * sizeof(BenchResult)),
      closest_(context, raycast_desc(scene, use_bvh, false)),
      any_hit_(context, raycast_desc(scene, use_bvh, true)), timer_(context) {
  creation_ms_ = closest_.creation_ms() + any_hit_.creation_ms();
  std::vector<const gpu::Buffer*> buffers = scene_.bindings();
  buffers.push_back(&rays_);
  buffers.push_back(&results_);
  const PushConstants none{uvec4(0, 0, 0, 0), uvec4(0, 0, 0, 0)}; // zero rays
  for (bool any_hit : {false, true}) {
    pipeline(any_hit).bind_buffers(buffers);
    auto start = Clock::now();
    context_->submit_and_wait(
        [&](VkCommandBuffer cmd) { pipeline(any_hit).record_dispatch(cmd, none, 1, 1, 1); });
    first_dispatch_ms_[any_hit] = ms_since(start);
  }
  auto start = Clock::now();
  context_->submit_and_wait(
      [&](VkCommandBuffer cmd) { pipeline(false).record_dispatch(cmd, none, 1, 1, 1); });
  empty_dispatch_ms_ = ms_since(start);
}

void GpuRaycaster::upload_rays(const std::vector<BenchRay>& rays) {
  if (rays.size() * sizeof(BenchRay) > rays_.size())
    throw RuntimeError("GpuRaycaster: " + std::to_string(rays.size()) +
                       " rays exceed the buffers made for " +
                       std::to_string(rays_.size() / sizeof(BenchRay)));
  rays_.upload(rays);
  ray_count_ = rays.size();
}

double GpuRaycaster::trace(bool any_hit) {
  double kernel_ms = 0;
  for (size_t first = 0; first < ray_count_; first += max_rays_per_dispatch) {
    auto count = uint32_t(std::min<size_t>(max_rays_per_dispatch, ray_count_ - first));
    PushConstants push{uvec4(uint32_t(first), count, 0, 0), uvec4(0, 0, 0, 0)};
    uint32_t groups = (count + BENCH_GROUP_SIZE - 1) / BENCH_GROUP_SIZE;
    context_->submit_and_wait([&](VkCommandBuffer cmd) {
      timer_.begin(cmd);
      pipeline(any_hit).record_dispatch(cmd, push, groups, 1, 1);
      timer_.end(cmd);
    });
    std::optional<double> ms = timer_.elapsed_ms();
    if (!ms) throw RuntimeError(context_->device_name() + " gave no timestamps");
    kernel_ms += *ms;
  }
  return kernel_ms;
}

std::vector<BenchResult> GpuRaycaster::results() const {
  return results_.download_vector<BenchResult>(ray_count_);
}

} // namespace vkray::bench
