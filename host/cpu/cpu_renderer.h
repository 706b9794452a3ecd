// cpu_renderer.h — the C++ reference tracer behind the Renderer interface.
#pragma once

#include <memory>

#include "cpu/integrators.h"
#include "render/render_config.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace vkray::cpu {

/// Traces SceneBuffers exactly as the GPU kernels do, on host threads, with
/// the integrator and switches of `config` (the one the buffers were
/// compiled with).
class CpuRenderer final : public Renderer {
public:
  /// `threads` = 0 uses every hardware thread.
  CpuRenderer(SceneBuffers scene, const RenderConfig& config, uint32_t threads = 0);

  void render_samples(uint32_t count) override;
  void render_bands(uint32_t count, std::span<const PixelRegion> bands) override;
  void finish_pass(uint32_t count) override { next_sample_ += count; }
  const Film& film() override { return film_; }
  void reset() override;
  void set_camera(const CameraData& camera) override { scene_.globals.camera = camera; }
  void restore(const Film& film, uint32_t next_sample) override;
  std::string device_description() const override;
  RenderStats stats() const override { return stats_; }

private:
  SceneBuffers scene_;
  Integrator integrator_;
  KernelOptions options_;
  uint32_t threads_;
  PixelRegion region_; ///< the pixels traced (--region)
  Film film_;
  uint32_t next_sample_ = 0;
  RenderStats stats_;
};

} // namespace vkray::cpu
