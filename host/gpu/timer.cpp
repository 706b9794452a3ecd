// timer.cpp — timestamp queries.
#include "gpu/timer.h"

#include <cstdint>

#include "gpu/vk_check.h"

namespace vkray::gpu {

GpuTimer::GpuTimer(Context& ctx) : ctx_(&ctx) {
  if (ctx.timestamp_valid_bits() == 0 || ctx.properties().limits.timestampPeriod <= 0.0f) return;
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = 2;
  VkQueryPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateQueryPool(ctx.device(), &info, nullptr, &pool));
  pool_ = Handle<VkQueryPool>(ctx.device(), pool);
}

void GpuTimer::begin(VkCommandBuffer cmd) {
  if (!pool_) return;
  vkCmdResetQueryPool(cmd, pool_.get(), 0, 2);
  vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, pool_.get(), 0);
  begun_ = true;
  ended_ = false;
}

void GpuTimer::end(VkCommandBuffer cmd) {
  if (!pool_ || !begun_) return;
  vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, pool_.get(), 1);
  ended_ = true;
}

std::optional<double> GpuTimer::elapsed_ms() const {
  if (!pool_ || !ended_) return std::nullopt;
  // Per query: the timestamp, then its availability (non-zero once written).
  uint64_t results[4] = {};
  const VkResult result = vkGetQueryPoolResults(
      ctx_->device(), pool_.get(), 0, 2, sizeof results, results, 2 * sizeof(uint64_t),
      VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WITH_AVAILABILITY_BIT);
  if (result == VK_NOT_READY || results[1] == 0 || results[3] == 0) return std::nullopt;
  VK_CHECK(result);
  const uint32_t bits = ctx_->timestamp_valid_bits();
  const uint64_t mask = bits >= 64 ? ~uint64_t{0} : (uint64_t{1} << bits) - 1;
  const uint64_t ticks = (results[2] - results[0]) & mask; // modular: survives one wrap-around
  return static_cast<double>(ticks) * ctx_->properties().limits.timestampPeriod * 1e-6;
}

} // namespace vkray::gpu
