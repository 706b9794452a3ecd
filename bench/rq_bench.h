// rq_bench.h — issue 13's lever "hardware ray queries where the device has
// them" measured on a scene of triangle meshes: the device's acceleration
// structures (accel_structure.h) and ray queries (rq_raycast.h) against
// vkray's software BVH kernel (gpu_raycast.h) and Embree, on the very ray sets
// of the ray-casting benchmark, timed in alternation; the builds against
// compile_scene's BLAS build and Embree's, round by round.
#pragma once

#include <cstdint>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "gpu/context.h"
#include "scenes.h"

namespace vkray::bench {

/// How to run the ray-query benchmark.
struct RayQueryOptions {
  uint32_t threads = 1;      ///< host threads of the CPU reference and Embree
  uint32_t repetitions = 5;  ///< timed rounds of the ray sets, after one warm-up pass
  uint32_t build_rounds = 3; ///< timed rounds of the three builds, after one warm-up round
};

/// Every figure of `scene` (triangle meshes only; its image size is the
/// primary ray grid) as JSON: the builds, each kernel's JIT, and per ray set
/// (primary, shadow, diffuse) Mrays/s of the ray-query kernel, the software
/// BVH kernel and Embree with their ratios, and the ray-query kernel's
/// agreement with the software BVH (same hit flag; closest hits: t within a
/// relative 1e-4 and the same instance and primitive). A one-mesh scene is
/// also traced through structures built over two other triangle orders (the
/// mesh's own, and lavapipe_median_order's), with the SAH cost of each tree
/// lavapipe builds (lavapipe_median_split_sah_cost). `context` must have
/// been made with ContextOptions::ray_query; throws RuntimeError where the
/// device lacks it, InputError for a scene with analytic shapes or motion.
nlohmann::ordered_json bench_ray_query(gpu::Context& context, const BenchScene& scene,
                                       const RayQueryOptions& options);

/// The scene file at `path` (the Cornell box) for bench_ray_query: its quads
/// turned into two-triangle meshes (same corners, same transform), its image
/// `size` x `size`, and a point light at `light` (the ray sets' shadow rays
/// go to the scene's first light). Throws InputError for a shape other than
/// a quad or a mesh.
BenchScene triangulated_scene(const std::string& name, const std::filesystem::path& path,
                              uint32_t size, glm::vec3 light);

} // namespace vkray::bench
