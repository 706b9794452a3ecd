// gpu_raycast.h — the ray sets traced by bench/shaders/raycast.comp on a
// Vulkan device (lavapipe in the benchmark), timed by GPU timestamps.
#pragma once

#include <cstdint>
#include <vector>

#include "gpu/buffer.h"
#include "gpu/compute_pipeline.h"
#include "gpu/context.h"
#include "gpu/gpu_scene.h"
#include "gpu/timer.h"
#include "render/scene_buffers.h"
#include "shaders/raycast_layout.h"

namespace vkray::bench {

/// The scene uploaded once (gpu::GpuScene), the kernel in its two modes, and
/// ray and result buffers for up to `max_rays` rays.
class GpuRaycaster {
public:
  /// Most rays one dispatch (and one submit) traces: bounds each submit's
  /// time, as a real GPU's watchdog wants.
  static constexpr uint32_t max_rays_per_dispatch = 1u << 18;

  /// Uploads `scene`, builds both pipelines and runs a first, empty
  /// dispatch of each: that is where lavapipe compiles the kernel with LLVM,
  /// timed as first_dispatch_ms(). Throws RuntimeError.
  GpuRaycaster(gpu::Context& context, const SceneBuffers& scene, size_t max_rays,
               bool use_bvh = true);

  /// Host time of the first dispatch of the closest-hit (false) or any-hit
  /// (true) pipeline: the JIT compile, plus a submit.
  double first_dispatch_ms(bool any_hit) const { return first_dispatch_ms_[any_hit]; }
  /// Host time of a second, equally empty dispatch: the submit alone.
  double empty_dispatch_ms() const { return empty_dispatch_ms_; }
  /// vkCreateComputePipelines time of both pipelines.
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

private:
  gpu::ComputePipeline& pipeline(bool any_hit) { return any_hit ? any_hit_ : closest_; }

  gpu::Context* context_;
  double upload_ms_ = 0;
  gpu::GpuScene scene_;
  gpu::Buffer rays_, results_;
  gpu::ComputePipeline closest_, any_hit_;
  gpu::GpuTimer timer_;
  size_t ray_count_ = 0;
  double first_dispatch_ms_[2] = {0, 0};
  double empty_dispatch_ms_ = 0;
  double creation_ms_ = 0;
};

} // namespace vkray::bench
