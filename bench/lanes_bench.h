// lanes_bench.h — what lavapipe's SIMD lanes actually get (issue 13, "count
// per kernel"): the kernels built with SPEC_LANE_COUNTERS count, per
// subgroup step, the lanes active where the time goes (shaders/lib/
// lane_counters.glsl): the ray-cast kernel over the terrain's primary, shadow
// and diffuse rays, and the path tracer over the Cornell box. From the counts:
// active lanes per vector step (of gl_SubgroupSize), nodes, triangles and
// shapes per ray, and the bytes each ray loads from the BVH and the
// triangles (their sizes in shaders/shared/scene_layout.h).
#pragma once

#include <cstdint>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "gpu/context.h"
#include "scenes.h"

namespace vkray::bench {

/// The counts of a kernel run, as JSON, from the COUNTER_* words.
nlohmann::ordered_json lane_figures(const std::vector<uint32_t>& counters, uint32_t subgroup_size);

/// The ray-cast kernel's lane counts over `scene`'s ray sets.
nlohmann::ordered_json bench_lanes_raycast(gpu::Context& context, const BenchScene& scene,
                                           uint32_t threads);

/// The path tracer's lane counts over the scene at `path` (the Cornell box),
/// `size`² pixels, `spp` samples, on lavapipe.
nlohmann::ordered_json bench_lanes_path(const std::filesystem::path& path, uint32_t size, uint32_t spp);

} // namespace vkray::bench
