// intersect.h — C++ twin of shaders/lib/intersect.glsl: ray/primitive tests.
//
// Each returns true when the ray hits at t_min < t < t_max and writes t.
#pragma once

#include "core/ray.h"

namespace vkray::cpu {

/// Sphere (centre xyz, radius w); Haines et al., Ray Tracing Gems (2019) ch. 7.
bool intersect_sphere(const Ray& ray, glm::vec4 sphere, float t_min, float t_max, float& t);
/// Axis-aligned box by slabs (Kay and Kajiya 1986); from inside, the exit.
bool intersect_box(const Ray& ray, glm::vec3 box_min, glm::vec3 box_max, float t_min,
                   float t_max, float& t);
/// Parallelogram corner + a edge_u + b edge_v, a, b in [0, 1].
bool intersect_quad(const Ray& ray, glm::vec3 corner, glm::vec3 edge_u, glm::vec3 edge_v,
                    float t_min, float t_max, float& t);
/// Infinite plane through `point` with normal `normal` (any length): t = n . (point - o) / n . d
/// (Glassner, "An Introduction to Ray Tracing", 1989, ch. 2); a parallel ray misses.
bool intersect_plane(const Ray& ray, glm::vec3 point, glm::vec3 normal, float t_min, float t_max,
                     float& t);
/// Möller and Trumbore (1997); `barycentrics` are the hit's weights of v1 and v2.
bool intersect_triangle(const Ray& ray, glm::vec3 v0, glm::vec3 v1, glm::vec3 v2, float t_min,
                        float t_max, float& t, glm::vec2& barycentrics);
bool intersect_triangle(const Ray& ray, glm::vec3 v0, glm::vec3 v1, glm::vec3 v2, float t_min,
                        float t_max, float& t);
/// Outward normal of an axis-aligned box at a point on its surface.
glm::vec3 box_normal(glm::vec3 box_min, glm::vec3 box_max, glm::vec3 p);

} // namespace vkray::cpu
