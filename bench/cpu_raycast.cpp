// cpu_raycast.cpp — see cpu_raycast.h.
#include "cpu_raycast.h"


#include "bench_common.h"
#include "cpu/scene_intersect.h"

namespace vkray::bench {

std::vector<BenchResult> trace_cpu(const SceneBuffers& scene, const std::vector<BenchRay>& rays,
                                   bool any_hit, uint32_t threads, bool use_bvh) {
  std::vector<BenchResult> results(rays.size());
  const cpu::TraversalOptions options{.use_bvh = use_bvh, .mesh_bounds = false};
  parallel_chunks(threads, rays.size(), 256, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      const BenchRay& r = rays[i];
      cpu::Ray ray{r.origin, r.direction};
      BenchResult& out = results[i];
      out = BenchResult{0, 0, 0, 0};
      if (any_hit) {
        if (cpu::occluded(scene, options, ray, r.t_min, r.t_max, 0)) out.hit = 1;
      } else {
        cpu::Hit hit;
        if (cpu::intersect_scene(scene, options, ray, r.t_min, r.t_max, 0, false, hit))
          out = BenchResult{hit.t, hit.instance, hit.primitive, 1};
      }
    }
  });
  return results;
}

RaySets bench_ray_sets(const SceneBuffers& scene, uint32_t threads) {
  RaySets sets;
  sets.primary = primary_rays(scene);
  std::vector<BenchResult> hits = trace_cpu(scene, sets.primary.rays, false, threads);
  sets.secondary = secondary_rays(scene, sets.primary, hits, 1e-4f * scene_radius(scene));
  return sets;
}

} // namespace vkray::bench
