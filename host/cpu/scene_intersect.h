// scene_intersect.h — C++ twin of shaders/lib/scene_intersect.glsl: the
// nearest-hit and shadow queries over the two-level BVH (or brute force).
#pragma once

#include "core/ray.h"
#include "render/scene_buffers.h"

namespace vkray::cpu {

/// The specialization constants of the traversal.
struct TraversalOptions {
  bool use_bvh = true;      ///< SPEC_USE_BVH
  bool mesh_bounds = false; ///< SPEC_MESH_BOUNDS
};

/// One analytic shape in its object space (by its type tag).
bool intersect_shape(const SceneBuffers& scene, uint32_t index, const Ray& ray, float t_min,
                     float t_max, float& t);
/// The world-to-object rows of instance i at `time`: the stored rows, or for
/// a moving instance its motion at that time (core/motion.h).
void instance_world_to_object(const SceneBuffers& scene, uint32_t i, float time, vec4& r0, vec4& r1,
                              vec4& r2);
/// The object-to-world rows of instance i at `time` (for tangents).
void instance_object_to_world(const SceneBuffers& scene, uint32_t i, float time, vec4& r0, vec4& r1,
                              vec4& r2);
/// The nearest hit with t_min < t < t_max, counting BVH nodes visited;
/// `alpha_key` is the ray's coverage key (cpu/alpha_mask.h, blend); a
/// `camera_ray` does not see the back faces of single-sided materials.
bool intersect_scene_counted(const SceneBuffers& scene, const TraversalOptions& options,
                             const Ray& ray, float t_min, float t_max, uint32_t alpha_key, bool camera_ray,
                             Hit& hit, uint32_t& visited);
/// The nearest hit with t_min < t < t_max.
bool intersect_scene(const SceneBuffers& scene, const TraversalOptions& options, const Ray& ray,
                     float t_min, float t_max, uint32_t alpha_key, bool camera_ray, Hit& hit);
/// The nearest hit with t_min < t < t_max, or with `any_hit` the first
/// found (a shadow ray); path.cpp traces both kinds of ray through it, as
/// path.comp does.
bool trace_scene(const SceneBuffers& scene, const TraversalOptions& options, const Ray& ray,
                 float t_min, float t_max, bool any_hit, uint32_t alpha_key, bool camera_ray, Hit& hit);
/// Any hit with t_min < t < t_max (shadow rays): stops at the first.
bool occluded(const SceneBuffers& scene, const TraversalOptions& options, const Ray& ray,
              float t_min, float t_max, uint32_t alpha_key);

} // namespace vkray::cpu
