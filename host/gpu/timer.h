// timer.h — GpuTimer: device time between two points of a command buffer.
//
//   gpu::GpuTimer timer(ctx);
//   ctx.submit_and_wait([&](VkCommandBuffer cmd) {
//     timer.begin(cmd);
//     pipeline.record_dispatch(cmd, push, gx, gy, 1);
//     timer.end(cmd);
//   });
//   if (auto ms = timer.elapsed_ms()) spdlog::info("kernel: {:.2f} ms", *ms);
//
// Two timestamp queries in a query pool of the timer's own. Where the queue
// cannot write timestamps (timestampValidBits == 0), begin/end record nothing
// and elapsed_ms() is empty.
#pragma once

#include <optional>

#include <vulkan/vulkan.h>

#include "gpu/context.h"
#include "gpu/handle.h"

namespace vkray::gpu {

/// Measures device time between begin() and end() in one command buffer.
/// Move-only; must not outlive its Context.
class GpuTimer {
public:
  /// A timer with its query pool (none when the queue has no timestamps).
  explicit GpuTimer(Context& ctx);

  /// Movable.
  GpuTimer(GpuTimer&&) noexcept = default;
  GpuTimer& operator=(GpuTimer&&) noexcept = default;
  /// Not copyable.
  GpuTimer(const GpuTimer&) = delete;
  GpuTimer& operator=(const GpuTimer&) = delete;
  /// Frees the query pool.
  ~GpuTimer() = default;

  /// True when the queue writes timestamps, so elapsed_ms() can answer.
  bool supported() const { return static_cast<bool>(pool_); }
  /// Records: reset the queries, then the start timestamp (after all earlier commands).
  void begin(VkCommandBuffer cmd);
  /// Records the end timestamp (when all earlier commands have finished).
  void end(VkCommandBuffer cmd);
  /// Milliseconds between begin and end, once the command buffer has run
  /// (after submit_and_wait). Empty when timestamps are unsupported, when
  /// begin/end were not both recorded, or the results are not available yet.
  std::optional<double> elapsed_ms() const;

private:
  Context* ctx_ = nullptr;
  Handle<VkQueryPool> pool_;
  bool begun_ = false;
  bool ended_ = false;
};

} // namespace vkray::gpu
