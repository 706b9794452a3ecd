// raycast_bench.h — ray-casting throughput of one mesh scene: its BVH build,
// then primary, shadow and diffuse-bounce rays traced by the raycast kernel
// on lavapipe, by the CPU reference and by Embree (the baseline), each in
// Mrays/s and as a ratio to Embree's figure of the same run; and the BLAS
// leaf-size comparison.
#pragma once

#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "gpu/context.h"
#include "gpu_raycast.h"
#include "scenes.h"

namespace vkray::bench {

/// How to run the ray-casting benchmarks.
struct RaycastOptions {
  uint32_t threads = 1;     ///< host threads of the CPU reference and Embree
  uint32_t repetitions = 3; ///< timed passes per back end and ray set (see Throughput)
};

/// Every figure of `scene` (its image size is the primary ray grid) as JSON.
/// Its kernels are compiled afresh (a RaycastKernels of its own), so that
/// each scene reports the JIT compile.
nlohmann::ordered_json bench_raycast(gpu::Context& context, const BenchScene& scene,
                                     const RaycastOptions& options);

/// Lavapipe primary-ray throughput of `scene` with each BLAS leaf size
/// (AccelOptions::blas_leaf_size), as Mrays/s and as ratios to the leaf size
/// `reference` (which must be among `leaf_sizes`), with each tree's SAH cost
/// and build time. Kernels come from `kernels`: the trees of one scene
/// usually need the same stack, so they share one compile.
nlohmann::ordered_json bench_leaf_sizes(gpu::Context& context, RaycastKernels& kernels,
                                        const BenchScene& scene,
                                        const std::vector<uint32_t>& leaf_sizes,
                                        uint32_t reference, const RaycastOptions& options);

} // namespace vkray::bench
