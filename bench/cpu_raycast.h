// cpu_raycast.h — the ray sets traced by the CPU reference
// (cpu::intersect_scene / cpu::occluded over SceneBuffers), on host threads.
#pragma once

#include <cstdint>
#include <vector>

#include "render/scene_buffers.h"
#include "shaders/raycast_layout.h"

namespace vkray::bench {

/// Traces every ray of `rays` on `threads` threads (chunks of rays through
/// an atomic counter) and answers as the raycast kernel does (BenchResult).
std::vector<BenchResult> trace_cpu(const SceneBuffers& scene, const std::vector<BenchRay>& rays,
                                   bool any_hit, uint32_t threads, bool use_bvh = true);

} // namespace vkray::bench
