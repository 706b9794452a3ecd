// intersect.glsl — ray/primitive intersection, one function per shape.
//
// Each returns true when the ray hits the primitive at t_min < t < t_max and
// writes t. C++ twin: host/cpu/intersect.cpp (same names, same order of
// operations, so both pick the same hit).
#ifndef VKRAY_LIB_INTERSECT_GLSL
#define VKRAY_LIB_INTERSECT_GLSL

#include "lib/ray.glsl"

/// Sphere (centre xyz, radius w). The quadratic is solved as in Haines et al.,
/// "Precision Improvements for Ray/Sphere Intersection", Ray Tracing Gems
/// (2019), ch. 7: the discriminant from the distance of the centre to the ray
/// line, and the smaller root through c / q to avoid cancellation.
bool intersect_sphere(Ray ray, vec4 sphere, float t_min, float t_max, out float t) {
  t = 0.0;
  vec3 f = ray.origin - sphere.xyz;
  float b = -dot(f, ray.direction);
  vec3 h = f + b * ray.direction;  // centre-to-line offset
  float r2 = sphere.w * sphere.w;
  float discriminant = r2 - dot(h, h);
  if (discriminant < 0.0) return false;
  float q = b + (b >= 0.0 ? sqrt(discriminant) : -sqrt(discriminant));
  float c = dot(f, f) - r2;
  float t0 = q != 0.0 ? c / q : 0.0;
  float t1 = q;
  if (t0 > t1) { float s = t0; t0 = t1; t1 = s; }
  if (t0 > t_min && t0 < t_max) { t = t0; return true; }
  if (t1 > t_min && t1 < t_max) { t = t1; return true; }
  return false;
}

/// Axis-aligned box, by slabs (Kay and Kajiya, "Ray Tracing Complex Scenes",
/// SIGGRAPH 1986). From inside, the hit is where the ray leaves.
bool intersect_box(Ray ray, vec3 box_min, vec3 box_max, float t_min, float t_max, out float t) {
  t = 0.0;
  vec3 inv_d = 1.0 / ray.direction;
  vec3 t_lo = (box_min - ray.origin) * inv_d;
  vec3 t_hi = (box_max - ray.origin) * inv_d;
  vec3 t_near3 = min(t_lo, t_hi);
  vec3 t_far3 = max(t_lo, t_hi);
  float t_near = max(max(t_near3.x, t_near3.y), t_near3.z);
  float t_far = min(min(t_far3.x, t_far3.y), t_far3.z);
  if (t_near > t_far) return false;
  if (t_near > t_min && t_near < t_max) { t = t_near; return true; }
  if (t_far > t_min && t_far < t_max) { t = t_far; return true; }
  return false;
}

/// Parallelogram corner + a edge_u + b edge_v, a, b in [0, 1]. Plane hit,
/// then (a, b) through w = n / |n|^2 (Shirley, "Ray Tracing: The Next Week").
bool intersect_quad(Ray ray, vec3 corner, vec3 edge_u, vec3 edge_v, float t_min, float t_max,
                    out float t) {
  t = 0.0;
  vec3 n = cross(edge_u, edge_v);
  float denom = dot(n, ray.direction);
  if (abs(denom) < 1e-12) return false;
  float t_plane = dot(n, corner - ray.origin) / denom;
  if (!(t_plane > t_min && t_plane < t_max)) return false;
  vec3 p = ray_at(ray, t_plane) - corner;
  vec3 w = n / dot(n, n);
  float a = dot(w, cross(p, edge_v));
  float b = dot(w, cross(edge_u, p));
  if (a < 0.0 || a > 1.0 || b < 0.0 || b > 1.0) return false;
  t = t_plane;
  return true;
}

/// Infinite plane through `point` with normal `normal` (any length): the
/// ray-plane solution t = n . (point - o) / n . d (Glassner, "An Introduction
/// to Ray Tracing", 1989, ch. 2); a ray parallel to it misses.
bool intersect_plane(Ray ray, vec3 point, vec3 normal, float t_min, float t_max, out float t) {
  t = 0.0;
  float denom = dot(normal, ray.direction);
  if (abs(denom) < 1e-12) return false;
  float t_plane = dot(normal, point - ray.origin) / denom;
  if (!(t_plane > t_min && t_plane < t_max)) return false;
  t = t_plane;
  return true;
}

/// Triangle, Möller and Trumbore, "Fast, Minimum Storage Ray/Triangle
/// Intersection", JGT 2(1), 1997. A hit at t <= t_min (behind) is no hit.
/// `barycentrics` are the hit's (u, v): its weights of v1 and v2.
bool intersect_triangle(Ray ray, vec3 v0, vec3 v1, vec3 v2, float t_min, float t_max,
                        out float t, out vec2 barycentrics) {
  t = 0.0;
  barycentrics = vec2(0.0);
  vec3 e1 = v1 - v0;
  vec3 e2 = v2 - v0;
  vec3 p = cross(ray.direction, e2);
  float det = dot(e1, p);
  if (abs(det) < 1e-12) return false;
  float inv_det = 1.0 / det;
  vec3 s = ray.origin - v0;
  float u = dot(s, p) * inv_det;
  if (u < 0.0 || u > 1.0) return false;
  vec3 q = cross(s, e1);
  float v = dot(ray.direction, q) * inv_det;
  if (v < 0.0 || u + v > 1.0) return false;
  float t_hit = dot(e2, q) * inv_det;
  if (!(t_hit > t_min && t_hit < t_max)) return false;
  t = t_hit;
  barycentrics = vec2(u, v);
  return true;
}

bool intersect_triangle(Ray ray, vec3 v0, vec3 v1, vec3 v2, float t_min, float t_max,
                        out float t) {
  vec2 barycentrics;
  return intersect_triangle(ray, v0, v1, v2, t_min, t_max, t, barycentrics);
}

/// Outward normal of an axis-aligned box at a point on its surface: the axis
/// along which the point lies farthest out, relative to the half extent. A
/// flat box (the bounds of a planar mesh) is all face: +axis of its first
/// flat axis, which the integrators turn towards the ray.
vec3 box_normal(vec3 box_min, vec3 box_max, vec3 p) {
  vec3 half_extent = 0.5 * (box_max - box_min);
  if (half_extent.x <= 0.0) return vec3(1.0, 0.0, 0.0);
  if (half_extent.y <= 0.0) return vec3(0.0, 1.0, 0.0);
  if (half_extent.z <= 0.0) return vec3(0.0, 0.0, 1.0);
  vec3 centre = 0.5 * (box_min + box_max);
  vec3 local = (p - centre) / half_extent;
  vec3 a = abs(local);
  if (a.x >= a.y && a.x >= a.z) return vec3(sign(local.x), 0.0, 0.0);
  if (a.y >= a.z) return vec3(0.0, sign(local.y), 0.0);
  return vec3(0.0, 0.0, sign(local.z));
}

#endif
