// cpu_raycast.h — the ray sets traced by the CPU reference
// (cpu::intersect_scene / cpu::occluded over SceneBuffers), on host threads.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "render/scene_buffers.h"
#include "rays.h"
#include "shaders/raycast_layout.h"

namespace vkray::bench {

/// Traces every ray of `rays` on `threads` threads (chunks of rays through
/// an atomic counter) and answers as the raycast kernel does (BenchResult).
std::vector<BenchResult> trace_cpu(const SceneBuffers& scene, const std::vector<BenchRay>& rays,
                                   bool any_hit, uint32_t threads, bool use_bvh = true);

/// The benchmark's ray sets of a scene: primary rays, then shadow and
/// diffuse rays from the primary hits the CPU reference finds (its warm-up
/// too), leaving the surface by 1e-4 of the scene's radius (rays.h).
struct RaySets {
  RaySet primary;
  SecondaryRays secondary;
  /// The three in order: primary, shadow, diffuse.
  std::array<const RaySet*, 3> all() const { return {&primary, &secondary.shadow, &secondary.diffuse}; }
};

/// The RaySets of `scene`, the primary hits traced on `threads` threads.
RaySets bench_ray_sets(const SceneBuffers& scene, uint32_t threads);

} // namespace vkray::bench
