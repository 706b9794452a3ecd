// wide_raycast.h — the ray sets traced through the wide BVHs of wide_bvh.h
// by bench/shaders/raycast_wide.comp on a Vulkan device (lavapipe in the
// benchmark), timed by GPU timestamps, as GpuRaycaster traces the binary one.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <vector>

#include "gpu/buffer.h"
#include "gpu/compute_pipeline.h"
#include "gpu/context.h"
#include "gpu/gpu_scene.h"
#include "gpu/handle.h"
#include "gpu/timer.h"
#include "render/scene_buffers.h"
#include "shaders/raycast_layout.h"
#include "wide_bvh.h"

namespace vkray::bench {

/// The kernel's variants: the node format (SPEC_WIDE_WIDTH) and, for BVH4,
/// whether the stack keeps entry distances (SPEC_WIDE_STACK_DISTANCES).
/// and whether its boxes are quantized (SPEC_WIDE_QUANTIZED).
enum class WideFormat {
  bvh4 = 0,
  bvh4_stack_distances = 1,
  bvh8 = 2,
  bvh4_quantized = 3,
  bvh4_inline_leaves = 4 ///< SPEC_WIDE_INLINE_LEAVES
};
inline constexpr size_t wide_format_count = 5;

/// One single-mesh scene uploaded with its two wide trees, ray and result
/// buffers for up to `max_rays` rays, and the kernel in its four variants
/// (WideFormat x closest/any hit), each JIT-compiled by a first empty dispatch.
class WideRaycaster {
public:
  /// Throws RuntimeError when the scene is not one mesh instance or a tree
  /// has more texels than the device's maxTexelBufferElements.
  WideRaycaster(gpu::Context& context, const SceneBuffers& scene, const Bvh4& bvh4,
                const std::vector<Bvh4QuantizedNode>& bvh4_quantized, const Bvh8& bvh8,
                size_t max_rays);

  /// Host time of a kernel's first dispatch (its JIT compile and a submit).
  double first_dispatch_ms(WideFormat format, bool any_hit) const {
    return first_dispatch_ms_[size_t(format)][any_hit];
  }
  /// Copies `rays` to the ray buffer (at most max_rays).
  void upload_rays(const std::vector<BenchRay>& rays);
  /// Traces the uploaded rays in dispatches of at most
  /// GpuRaycaster::max_rays_per_dispatch; returns the summed kernel time in ms.
  double trace(WideFormat format, bool any_hit);
  /// Mean wide nodes loaded (the TLAS root included) and triangles tested
  /// per ray of the uploaded rays, by a counting variant of the kernel
  /// (SPEC_WIDE_COUNT, made on first use, not timed).
  std::pair<double, double> work_per_ray(WideFormat format, bool any_hit);
  /// The results of the last trace(), which was of `format`, primitives as
  /// indices of SceneBuffers::triangles (the BVH8's leaf order mapped back).
  std::vector<BenchResult> results(WideFormat format) const;

private:
  gpu::ComputePipeline& bound(WideFormat format, bool any_hit, bool count = false);
  double dispatch(gpu::ComputePipeline& pipeline);

  gpu::Context* context_;
  gpu::GpuScene scene_;
  gpu::Buffer bvh4_nodes_, bvh4_quantized_nodes_, bvh8_nodes_, bvh8_triangles_;
  gpu::Handle<VkBufferView> bvh4_view_, bvh4_quantized_view_, bvh8_view_, bvh8_triangles_view_;
  std::vector<uint32_t> bvh8_order_;
  gpu::Buffer rays_, results_;
  std::vector<const gpu::Buffer*> buffers_;
  std::vector<gpu::ComputePipeline> pipelines_; ///< [format * 2 + any_hit]
  std::map<std::pair<WideFormat, bool>, gpu::ComputePipeline> counting_;
  uint32_t stacks_[2];                          ///< stack entries, BVH4 and BVH8
  gpu::GpuTimer timer_;
  size_t ray_count_ = 0;
  std::array<std::array<double, 2>, wide_format_count> first_dispatch_ms_{};
};

} // namespace vkray::bench
