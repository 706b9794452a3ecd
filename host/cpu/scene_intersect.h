// scene_intersect.h — C++ twin of shaders/lib/scene_intersect.glsl: the
// nearest-hit and shadow queries, brute force behind intersect_scene().
#pragma once

#include "cpu/ray.h"
#include "render/scene_buffers.h"

namespace vkray::cpu {

/// Intersects one shape (by its type tag).
bool intersect_shape(const SceneBuffers& scene, uint32_t index, const Ray& ray, float t_min,
                     float t_max, float& t);
/// The nearest hit with t_min < t < t_max.
bool intersect_scene(const SceneBuffers& scene, const Ray& ray, float t_min, float t_max,
                     Hit& hit);
/// Any hit with t_min < t < t_max (shadow rays): stops at the first.
bool occluded(const SceneBuffers& scene, const Ray& ray, float t_min, float t_max);
/// Unit geometric normal of a shape at point p (not yet facing the ray).
glm::vec3 shape_normal(const SceneBuffers& scene, uint32_t index, glm::vec3 p);

} // namespace vkray::cpu
