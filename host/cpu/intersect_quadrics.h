// intersect_quadrics.h — C++ twin of shaders/lib/intersect_quadrics.glsl: ray
// intersection with the disk, cylinder and cone in their canonical object
// spaces (shaders/shared/scene_layout.h SHAPE_*), parameters as packed in
// ShapeData.p0.
//
// Rays arrive in object space with a unit direction. Each function returns
// true when the ray hits at t_min < t < t_max and writes the nearest such t.
// Surfaces are two-sided. Normals and UVs: cpu/shape_surface.h.
#pragma once

#include "core/ray.h"

namespace vkray::cpu {

/// Disk in the plane y = 0 around the origin, disk = (radius, inner radius):
/// an annulus when the inner radius is > 0. Two-sided plane hit, then the
/// radius test.
bool intersect_disk(const Ray& ray, glm::vec4 disk, float t_min, float t_max, float& t);

/// Cylinder around +y, y in [0, height], cylinder = (radius, height, capped as
/// 0 or 1): the side solved in the xz plane as intersect_sphere solves the
/// sphere (Haines et al., Ray Tracing Gems (2019) ch. 7); with capped != 0 the
/// end disks too. The nearest hit wins.
bool intersect_cylinder(const Ray& ray, glm::vec4 cylinder, float t_min, float t_max, float& t);

/// Cone around +y, cone = (base radius r0 at y = 0, height, top radius r1 at
/// y = height, capped as 0 or 1): r1 = 0 is a full cone with its apex at
/// (0, height, 0), r1 > 0 a truncated one; either radius may be the larger.
/// The side quadratic is taken from the ray's point nearest the axis midpoint
/// and solved with q = -(b + sign(b) sqrt(b^2 - a c)) (Numerical Recipes
/// §5.6); with capped != 0 the end disks of nonzero radius count too.
bool intersect_cone(const Ray& ray, glm::vec4 cone, float t_min, float t_max, float& t);

} // namespace vkray::cpu
