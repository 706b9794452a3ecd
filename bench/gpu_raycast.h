// gpu_raycast.h — the ray sets traced by bench/shaders/raycast.comp on a
// Vulkan device (lavapipe in the benchmark), timed by GPU timestamps.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <tuple>
#include <vector>

#include "gpu/buffer.h"
#include "gpu/compute_pipeline.h"
#include "gpu/context.h"
#include "gpu/gpu_scene.h"
#include "gpu/timer.h"
#include "render/scene_buffers.h"
#include "shaders/raycast_layout.h"

namespace vkray::bench {

/// The raycast kernel's pipelines, one per set of specialization constants
/// (SPEC_USE_BVH, SPEC_STACK_SIZE, SPEC_BENCH_ANY_HIT), made on first use
/// and kept, so that scenes needing the same constants share one JIT compile.
class RaycastKernels {
public:
  /// Pipelines on `context`, which must outlive this.
  explicit RaycastKernels(gpu::Context& context) : context_(&context) {}

  /// A pipeline and what its making cost.
  struct Kernel {
    gpu::ComputePipeline pipeline;
    double creation_ms = 0;                    ///< vkCreateComputePipelines
    std::optional<double> first_dispatch_ms;   ///< set by the first GpuRaycaster that runs it
  };
  /// The pipeline for these constants, made now if it is new; `lane_counters`:
  /// SPEC_LANE_COUNTERS (shaders/lib/lane_counters.glsl).
  Kernel& get(uint32_t stack_size, bool use_bvh, bool any_hit, bool node_texels,
              bool lane_counters = false);

private:
  gpu::Context* context_;
  std::map<std::tuple<uint32_t, bool, bool, bool, bool>, std::unique_ptr<Kernel>> kernels_;
};

/// Traces `ray_count` rays in batches of at most GpuRaycaster::max_rays_per_dispatch,
/// one submit each, `record` recording the batch [first, first + count) between
/// the timer's stamps; returns the summed kernel time in ms. Throws RuntimeError
/// when the device gives no timestamps.
double timed_ray_batches(gpu::Context& context, gpu::GpuTimer& timer, size_t ray_count,
                         const std::function<void(VkCommandBuffer, uint32_t, uint32_t)>& record);

/// timed_ray_batches of a kernel that reads BenchRay[first, first + count)
/// from its push constants (first_sample, sample_count), BENCH_GROUP_SIZE a
/// group, its subgroups taking runs of rays from the first run counter of
/// `counters` (lib/work_runs.glsl), which each batch zeroes first.
double timed_raycast(gpu::Context& context, gpu::GpuTimer& timer, gpu::ComputePipeline& pipeline,
                     const gpu::Buffer& counters, size_t ray_count);

/// Push constants of a dispatch of no rays (a kernel's first, compiling dispatch).
PushConstants no_rays();

/// One scene uploaded (gpu::GpuScene), with ray and result buffers for up to
/// `max_rays` rays, traced by the kernels of a RaycastKernels.
class GpuRaycaster {
public:
  /// Most rays one dispatch (and one submit) traces: bounds each submit's
  /// time, as a real GPU's watchdog wants.
  static constexpr uint32_t max_rays_per_dispatch = 1u << 18;

  /// Uploads `scene` and makes (or finds) its closest- and any-hit kernels.
  /// A kernel that never ran gets a first, empty dispatch here: that is when
  /// lavapipe compiles it with LLVM, timed as first_dispatch_ms(). Throws
  /// RuntimeError.
  GpuRaycaster(gpu::Context& context, RaycastKernels& kernels, const SceneBuffers& scene,
               size_t max_rays, bool use_bvh = true, bool lane_counters = false);

  /// Host time of the closest-hit (false) or any-hit (true) kernel's first
  /// dispatch (the JIT compile plus a submit), when it happened here; empty
  /// when an earlier GpuRaycaster had already run that kernel.
  std::optional<double> first_dispatch_ms(bool any_hit) const {
    return first_dispatch_ms_[any_hit];
  }
  /// Host time of one more empty dispatch: the submit alone.
  double empty_dispatch_ms() const { return empty_dispatch_ms_; }
  /// vkCreateComputePipelines time of the kernels made here.
  double creation_ms() const { return creation_ms_; }
  /// Host time of the upload of the scene (GpuScene).
  double upload_ms() const { return upload_ms_; }

  /// Copies `rays` to the ray buffer (at most max_rays).
  void upload_rays(const std::vector<BenchRay>& rays);
  /// Traces the uploaded rays in dispatches of at most max_rays_per_dispatch,
  /// one submit each; returns the summed kernel time from GpuTimer in ms.
  double trace(bool any_hit);
  /// The results of the last trace().
  std::vector<BenchResult> results() const;
  /// The scene's counters (COUNTER_*; the lane counts with lane_counters),
  /// zeroed after reading.
  std::vector<uint32_t> take_counters();

private:
  gpu::ComputePipeline& bound(bool any_hit);

  gpu::Context* context_;
  double upload_ms_ = 0;
  gpu::GpuScene scene_;
  gpu::Buffer rays_, results_;
  std::vector<const gpu::Buffer*> buffers_; ///< the kernel's bindings, in order
  RaycastKernels::Kernel* kernels_[2];      ///< closest hit, any hit
  gpu::GpuTimer timer_;
  size_t ray_count_ = 0;
  std::optional<double> first_dispatch_ms_[2];
  double empty_dispatch_ms_ = 0;
  double creation_ms_ = 0;
};

} // namespace vkray::bench
