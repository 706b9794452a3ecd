// lane_counters.glsl — an instrument of the benchmark (issue 13): how many of
// a subgroup's lanes are active where the kernels spend their time. With
// SPEC_LANE_COUNTERS = 1, each call of count_lanes(slot) adds, once per
// subgroup that reaches it, 1 to counters[slot] (the subgroup's steps there)
// and its active lanes (subgroupBallot(true), the lanes that take this
// branch) to counters[slot + 1]; the ratio is the mean number of lanes doing
// useful work per vector step, out of gl_SubgroupSize (8 on lavapipe with
// 256-bit vectors), and the lanes' sum counts the events themselves (nodes
// visited, triangles tested). The counters are the GpuScene's counters
// buffer (BINDING_COUNTERS), reached by SceneGlobals.counters_address. With
// 0 (every render) the calls compile to nothing. No C++ twin: the CPU
// reference has no lanes (scripts/check_twins.py).
#ifndef VKRAY_LIB_LANE_COUNTERS_GLSL
#define VKRAY_LIB_LANE_COUNTERS_GLSL

#include "lib/scene_bindings.glsl"

layout(constant_id = SPEC_LANE_COUNTERS) const uint lane_counters = 0u;

layout(buffer_reference, std430, buffer_reference_align = 4) buffer LaneCounters {
  uint items[];
};

/// Adds this subgroup's step and its active lanes at `slot` (COUNTER_LANES_*).
void count_lanes(uint slot) {
  if (lane_counters == 0u) return;
  uint lanes = subgroupBallotBitCount(subgroupBallot(true));
  if (subgroupElect()) {
    LaneCounters counters = LaneCounters(globals.counters_address);
    atomicAdd(counters.items[slot], 1u);
    atomicAdd(counters.items[slot + 1u], lanes);
  }
}

#endif
