// work_runs.cpp — see work_runs.h.
#include "gpu/work_runs.h"

#include <algorithm>
#include <string>

#include "core/error.h"
#include "shared/scene_layout.h"

namespace vkray::gpu {

uint32_t work_run_groups(const Context& context, uint64_t items, uint32_t group_size) {
  const bool cpu_device = context.properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
  const uint64_t most = cpu_device ? CPU_DEVICE_WORKGROUPS : 65535;
  return uint32_t(std::clamp<uint64_t>((items + group_size - 1) / group_size, 1, most));
}

void record_zero_work_counters(VkCommandBuffer cmd, const Buffer& counters, uint32_t dispatches) {
  if (dispatches > COUNTER_WORK_SLOTS)
    throw RuntimeError(std::to_string(dispatches) + " dispatches in one submit: at most " +
                       std::to_string(COUNTER_WORK_SLOTS) + " have run counters");
  counters.record_fill_zero(cmd, COUNTER_WORK_FIRST * sizeof(uint32_t),
                            dispatches * sizeof(uint32_t));
}

} // namespace vkray::gpu
