// intersect_quadrics.glsl — ray intersection with the disk, cylinder and cone
// in their canonical object spaces (shaders/shared/scene_layout.h SHAPE_*),
// their parameters exactly as packed in ShapeData.p0.
//
// Rays arrive in object space with a unit direction. Each function returns
// true when the ray hits the shape at t_min < t < t_max and writes the
// nearest such t; a hit at t <= t_min (behind the origin, or the surface a
// secondary ray leaves) is no hit. Surfaces are two-sided: from inside a
// cylinder or cone the hit is where the ray leaves. Normals and UVs:
// shaders/lib/shape_surface.glsl. C++ twin: host/cpu/intersect_quadrics.cpp
// (same names, same order of operations, so both pick the same hit).
#ifndef VKRAY_LIB_INTERSECT_QUADRICS_GLSL
#define VKRAY_LIB_INTERSECT_QUADRICS_GLSL

#include "lib/ray.glsl"

// ---- Disk --------------------------------------------------------------------

/// Disk in the plane y = 0 around the origin, disk = (radius, inner radius):
/// an annulus when the inner radius is > 0. A two-sided plane hit, then the
/// radius test on the squared distance from the axis (as intersect_quad).
bool intersect_disk(Ray ray, vec4 disk, float t_min, float t_max, out float t) {
  t = 0.0;
  if (abs(ray.direction.y) < 1e-12) return false;
  float t_plane = -ray.origin.y / ray.direction.y;
  if (!(t_plane > t_min && t_plane < t_max)) return false;
  vec3 p = ray_at(ray, t_plane);
  float r2 = p.x * p.x + p.z * p.z;
  if (r2 > disk.x * disk.x || r2 < disk.y * disk.y) return false;
  t = t_plane;
  return true;
}

// ---- Helpers shared by the cylinder and the cone -------------------------------

/// Keeps the side root t = t_shift + x when it lies in (t_min, t_best) and its
/// point, at height oy + x dy, is within [0, height].
void quadric_keep_side_root(float x, float t_shift, float oy, float dy, float height, float t_min,
                            inout float t_best, inout bool hit) {
  float t_root = t_shift + x;
  float y = oy + x * dy;
  if (t_root > t_min && t_root < t_best && y >= 0.0 && y <= height) {
    t_best = t_root;
    hit = true;
  }
}

/// Keeps the hit with the disk of `radius` in the plane y = y_cap when it lies
/// in (t_min, t_best). An equal t keeps the side (the cap test is strict).
void quadric_keep_cap(Ray ray, float y_cap, float radius, float t_min, inout float t_best,
                      inout bool hit) {
  Ray shifted = Ray(ray.origin - vec3(0.0, y_cap, 0.0), ray.direction, ray.time);
  float t_cap;
  if (intersect_disk(shifted, vec4(radius, 0.0, 0.0, 0.0), t_min, t_best, t_cap)) {
    t_best = t_cap;
    hit = true;
  }
}

// ---- Cylinder ------------------------------------------------------------------

/// Cylinder around +y, y in [0, height], cylinder = (radius, height, capped):
/// the side x^2 + z^2 = radius^2 is solved in the xz plane as intersect_sphere
/// solves the sphere (Haines et al., "Precision Improvements for Ray/Sphere
/// Intersection", Ray Tracing Gems (2019), ch. 7): the discriminant from the
/// distance of the axis to the ray's line, the smaller root through c / q.
/// A root counts where 0 <= y <= height. With capped != 0 the disks at y = 0
/// and y = height count too. The nearest in (t_min, t_max) wins.
bool intersect_cylinder(Ray ray, vec4 cylinder, float t_min, float t_max, out float t) {
  t = 0.0;
  float radius = cylinder.x;
  float height = cylinder.y;
  float t_best = t_max;
  bool hit = false;
  // side: |f + t d|^2 = radius^2 in the xz plane, a t^2 - 2 b t + c = 0
  vec2 f = ray.origin.xz;
  vec2 d = ray.direction.xz;
  float a = dot(d, d);
  if (a > 1e-12) {
    float b = -dot(f, d);
    vec2 h = f + (b / a) * d;  // axis-to-line offset
    float r2 = radius * radius;
    float discriminant = a * (r2 - dot(h, h));
    if (discriminant >= 0.0) {
      float q = b + (b >= 0.0 ? sqrt(discriminant) : -sqrt(discriminant));
      float c = dot(f, f) - r2;
      float t0 = q != 0.0 ? c / q : 0.0;
      float t1 = q / a;
      quadric_keep_side_root(t0, 0.0, ray.origin.y, ray.direction.y, height, t_min, t_best, hit);
      quadric_keep_side_root(t1, 0.0, ray.origin.y, ray.direction.y, height, t_min, t_best, hit);
    }
  }
  // caps
  if (cylinder.z != 0.0) {
    quadric_keep_cap(ray, 0.0, radius, t_min, t_best, hit);
    quadric_keep_cap(ray, height, radius, t_min, t_best, hit);
  }
  if (hit) t = t_best;
  return hit;
}

// ---- Cone ------------------------------------------------------------------------

/// Cone around +y, cone = (base radius r0 at y = 0, height, top radius r1 at
/// y = height, capped): r1 = 0 is a full cone with its apex at (0, height, 0),
/// r1 > 0 a truncated one; either radius may be the larger. The side
/// x^2 + z^2 = (r0 + k y)^2, k = (r1 - r0) / height, is a quadratic
/// a x^2 + 2 b x + c = 0 in x = t - t_shift, taken from the ray's point
/// nearest the axis midpoint (0, height / 2, 0) so that its coefficients are
/// of the cone's size whatever the ray's origin (the idea of Haines et al.
/// 2019); its roots are q / a and c / q with q = -(b + sign(b) sqrt(b^2 - a c))
/// (Press et al., "Numerical Recipes", 3rd ed. (2007), §5.6), which also gives
/// the single root of a ray parallel to the slant (a = 0). Only 0 <= y <= height
/// counts, where r0 + k y >= 0, so the mirrored nappe never does. With capped
/// != 0 the end disks of nonzero radius count too. The nearest wins.
bool intersect_cone(Ray ray, vec4 cone, float t_min, float t_max, out float t) {
  t = 0.0;
  float r0 = cone.x;
  float height = cone.y;
  float r1 = cone.z;
  float t_best = t_max;
  bool hit = false;
  // side, from the ray's point o nearest the axis midpoint
  float k = (r1 - r0) / height;
  vec3 d = ray.direction;
  float t_shift = dot(vec3(0.0, 0.5 * height, 0.0) - ray.origin, d);
  vec3 o = ray_at(ray, t_shift);
  float radius_o = r0 + k * o.y;  // the cone's radius at the height of o
  float kd = k * d.y;
  float a = d.x * d.x + d.z * d.z - kd * kd;
  float b = o.x * d.x + o.z * d.z - radius_o * kd;
  float c = o.x * o.x + o.z * o.z - radius_o * radius_o;
  float discriminant = b * b - a * c;
  if (discriminant >= 0.0) {
    float q = -(b + (b >= 0.0 ? sqrt(discriminant) : -sqrt(discriminant)));
    if (a != 0.0) quadric_keep_side_root(q / a, t_shift, o.y, d.y, height, t_min, t_best, hit);
    if (q != 0.0) quadric_keep_side_root(c / q, t_shift, o.y, d.y, height, t_min, t_best, hit);
  }
  // caps where the radius is nonzero
  if (cone.w != 0.0) {
    if (r0 > 0.0) quadric_keep_cap(ray, 0.0, r0, t_min, t_best, hit);
    if (r1 > 0.0) quadric_keep_cap(ray, height, r1, t_min, t_best, hit);
  }
  if (hit) t = t_best;
  return hit;
}

#endif
