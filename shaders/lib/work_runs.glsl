// work_runs.glsl — persistent subgroups (Aila and Laine, "Understanding the
// Efficiency of Ray Traversal on GPUs", HPG 2009): a dispatch's subgroups
// take its work in runs of gl_SubgroupSize items from an atomic counter
// until none is left, so the work is shared out as the lanes finish it,
// whatever the driver's split of workgroups. lavapipe's is static: each of
// its threads runs a fixed share of a dispatch's workgroups, so a costly
// half of an image kept one core busy while the other waited. The counter
// is a slot of the counters buffer (COUNTER_WORK_FIRST + k, in
// PushConstants.work_counter) that the host zeroes before the dispatch. No
// C++ twin: the CPU renderer hands its threads row segments from a
// std::atomic (CpuRenderer::render_bands; scripts/check_twins.py).
#ifndef VKRAY_LIB_WORK_RUNS_GLSL
#define VKRAY_LIB_WORK_RUNS_GLSL

#include "lib/scene_bindings.glsl"

layout(buffer_reference, std430, buffer_reference_align = 4) buffer WorkCounters {
  uint items[];
};

/// The first item of the next run this subgroup takes, the same in every
/// lane; its lanes take items first + gl_SubgroupInvocationID. Call it in
/// subgroup-uniform control flow; stop once it is past the dispatch's items.
uint take_run() {
  uint run = 0u;
  if (subgroupElect())
    run = atomicAdd(WorkCounters(globals.counters_address).items[push.work_counter], 1u);
  return subgroupBroadcastFirst(run) * gl_SubgroupSize;
}

#endif
