// rq_raycast.h — the ray sets traced by bench/shaders/raycast_rq.comp through
// the device's ray queries (GL_EXT_ray_query) over a scene's HwAccel, timed
// by GPU timestamps as GpuRaycaster times the software-BVH kernel, with the
// same rays, results and dispatch sizes, so that the two compare ray for ray.
#pragma once

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "accel_structure.h"
#include "gpu/buffer.h"
#include "gpu/context.h"
#include "gpu/handle.h"
#include "gpu/timer.h"
#include "shaders/raycast_layout.h"

namespace vkray::bench {

/// The ray-query kernel in its closest- and any-hit variants, bound to one
/// scene's TLAS, with ray and result buffers for up to `max_rays` rays.
class RqRaycaster {
public:
  /// Makes both pipelines and gives each a first, empty dispatch (lavapipe's
  /// JIT compile), timed. `accel` must outlive this. Throws RuntimeError.
  RqRaycaster(gpu::Context& context, const HwAccel& accel, size_t max_rays);

  /// Host time of the closest-hit (false) or any-hit (true) kernel's first dispatch.
  double first_dispatch_ms(bool any_hit) const { return first_dispatch_ms_[any_hit]; }
  /// vkCreateComputePipelines time of both kernels.
  double creation_ms() const { return creation_ms_; }

  /// Copies `rays` to the ray buffer (at most max_rays).
  void upload_rays(const std::vector<BenchRay>& rays);
  /// Traces the uploaded rays in batches (timed_ray_batches, as GpuRaycaster);
  /// returns the summed kernel time from GpuTimer in ms.
  double trace(bool any_hit);
  /// The results of the last trace().
  std::vector<BenchResult> results() const;

private:
  void record(VkCommandBuffer cmd, bool any_hit, uint32_t first, uint32_t count) const;

  gpu::Context* context_;
  gpu::Buffer rays_, results_, first_triangles_;
  gpu::Handle<VkShaderModule> module_;
  gpu::Handle<VkDescriptorSetLayout> set_layout_;
  gpu::Handle<VkPipelineLayout> layout_;
  gpu::Handle<VkPipeline> pipelines_[2]; ///< closest hit, any hit
  gpu::Handle<VkDescriptorPool> pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE; ///< freed with pool_
  gpu::GpuTimer timer_;
  size_t ray_count_ = 0;
  double first_dispatch_ms_[2] = {0, 0};
  double creation_ms_ = 0;
};

} // namespace vkray::bench
