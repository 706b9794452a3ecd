// renderer.h — the one interface the CLI, the viewer and the tests drive.
//
// Implemented by gpu::GpuRenderer (Vulkan) and cpu::CpuRenderer (the C++
// reference). Virtual calls here are per batch of samples, never per ray.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "render/film.h"
#include "shared/scene_layout.h"
#include "render/render_config.h"

namespace vkray {

/// What a renderer measured so far.
struct RenderStats {
  uint64_t samples = 0;              ///< pixel samples traced since reset()
  double wall_ms = 0;                ///< host time in render_samples()
  std::optional<double> kernel_ms;   ///< GPU time from timestamp queries, when known
  double setup_ms = 0;               ///< pipeline creation and upload
  uint32_t validation_messages = 0;  ///< Vulkan validation layer messages (with --validate)
  uint64_t nonfinite_samples = 0;    ///< samples dropped as NaN or infinite (path tracer)
};

class Renderer {
public:
  virtual ~Renderer() = default;
  /// Adds `count` samples to every pixel; samples are numbered on from the
  /// last call, so N now and M later equal N + M at once.
  virtual void render_samples(uint32_t count) = 0;
  /// A pass cut into pieces (a sample per pixel takes too long for one
  /// batch: app/pass_pieces.h): adds the samples next .. next + count - 1 to
  /// the pixels of `bands` (disjoint rectangles inside the render's region)
  /// only, the sample counter left as it is; finish_pass(count) moves it on
  /// once every piece is done. The pieces of a pass give the same film as
  /// render_samples(count), bit for bit.
  virtual void render_bands(uint32_t count, std::span<const PixelRegion> bands) = 0;
  virtual void finish_pass(uint32_t count) = 0;
  /// The accumulated film (the GPU renderer reads it back).
  virtual const Film& film() = 0;
  /// Clears the film and the sample counter.
  virtual void reset() = 0;
  /// Renders from `camera` (compile_camera() of the new view, its focus
  /// resolved) from the next render_samples() on: for the viewer, which then
  /// calls reset() to restart accumulation.
  virtual void set_camera(const CameraData& camera) = 0;
  /// Replaces the film with `film` (of this renderer's size, with AOV sums
  /// when it keeps them) and numbers the next samples from `next_sample`:
  /// what --resume (a checkpoint's sums) and --samples FIRST COUNT (an empty
  /// film) start from. Adding samples to it then gives the same float sums,
  /// bit for bit, as one render that reached it (the kernels add each sample
  /// onto the pixel's running sum in sample order).
  virtual void restore(const Film& film, uint32_t next_sample) = 0;
  /// One line naming the device, e.g. "llvmpipe (LLVM 15.0.6) [Vulkan 1.4]".
  virtual std::string device_description() const = 0;
  virtual RenderStats stats() const = 0;
};

} // namespace vkray
