// gpu_renderer.h — the Vulkan back end behind the Renderer interface.
#pragma once

#include <memory>
#include <vector>

#include "gpu/buffer.h"
#include "gpu/compute_pipeline.h"
#include "gpu/context.h"
#include "gpu/gpu_scene.h"
#include "gpu/timer.h"
#include "render/render_config.h"
#include "render/renderer.h"
#include "render/scene_buffers.h"
#include "scene/scene.h"

namespace vkray::gpu {

/// Uploads SceneBuffers to storage buffers once, then dispatches the
/// integrator's kernel over the image's pixels in bounded submits. The
/// kernel and its specialization constants come from `config` (the one the
/// buffers were compiled with), never from the buffers.
class GpuRenderer final : public Renderer {
public:
  GpuRenderer(const SceneBuffers& scene, const RenderConfig& config, const ContextOptions& options);
  /// The same on an existing Context, shared with others (the viewer's swapchain).
  GpuRenderer(const SceneBuffers& scene, const RenderConfig& config,
              std::shared_ptr<Context> context);

  void render_samples(uint32_t count) override;
  void render_bands(uint32_t count, std::span<const PixelRegion> bands) override;
  void finish_pass(uint32_t count) override { next_sample_ += count; }
  const Film& film() override;
  void reset() override;
  void set_camera(const CameraData& camera) override { scene_.set_camera(camera); }
  void restore(const Film& film, uint32_t next_sample) override;
  std::string device_description() const override { return context_->describe(); }
  RenderStats stats() const override;

  Context& context() { return *context_; }
  /// The kernel's counters since the scene was uploaded (COUNTER_*): the
  /// dropped samples, and with RenderConfig::lane_counters the lane counts.
  std::vector<uint32_t> counters();

  /// Most pixel samples one submit may trace: a bound on each submit's time,
  /// for progress reports and a real GPU's watchdog.
  static constexpr uint64_t max_samples_per_submit = uint64_t(1) << 22;

private:
  std::shared_ptr<Context> context_; // first: destroyed last
  uint32_t width_, height_;
  PixelRegion region_; ///< the pixels traced (--region)
  bool aovs_; ///< the kernel accumulates the AOV film
  GpuScene scene_;
  ComputePipeline pipeline_;
  GpuTimer timer_;
  Film film_;
  bool film_stale_ = false;
  uint32_t next_sample_ = 0;
  RenderStats stats_;
};

} // namespace vkray::gpu
