// work_runs.h — the host's half of persistent subgroups (shaders/lib/
// work_runs.glsl): how many workgroups a dispatch launches, and zeroing the
// run counters its subgroups take work from.
#pragma once

#include <cstdint>

#include <vulkan/vulkan.h>

#include "gpu/buffer.h"
#include "gpu/context.h"

namespace vkray::gpu {

/// The workgroups of `group_size` invocations a dispatch of `items` work
/// items launches: one invocation an item, and on a CPU device (lavapipe) at
/// most CPU_DEVICE_WORKGROUPS, since its threads run their share of the
/// workgroups one after the other and the first of each takes runs until
/// none is left. At least 1, at most 65,535 (the least
/// maxComputeWorkGroupCount[0] Vulkan allows); the runs cover the rest.
uint32_t work_run_groups(const Context& context, uint64_t items, uint32_t group_size);

/// Records zeroing the run counters of `dispatches` dispatches
/// (COUNTER_WORK_FIRST onwards of the counters buffer), ordered after the
/// work before and before the work after. At most COUNTER_WORK_SLOTS.
void record_zero_work_counters(VkCommandBuffer cmd, const Buffer& counters, uint32_t dispatches);

} // namespace vkray::gpu
