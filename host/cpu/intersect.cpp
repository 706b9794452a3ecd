// intersect.cpp — see intersect.h; the order of operations follows
// shaders/lib/intersect.glsl line by line.
#include "cpu/intersect.h"

#include <cmath>
#include <utility>

namespace vkray::cpu {

bool intersect_sphere(const Ray& ray, glm::vec4 sphere, float t_min, float t_max, float& t) {
  t = 0;
  glm::vec3 f = ray.origin - glm::vec3(sphere);
  float b = -glm::dot(f, ray.direction);
  glm::vec3 h = f + b * ray.direction; // centre-to-line offset
  float r2 = sphere.w * sphere.w;
  float discriminant = r2 - glm::dot(h, h);
  if (discriminant < 0) return false;
  float q = b + (b >= 0 ? std::sqrt(discriminant) : -std::sqrt(discriminant));
  float c = glm::dot(f, f) - r2;
  float t0 = q != 0 ? c / q : 0;
  float t1 = q;
  if (t0 > t1) std::swap(t0, t1);
  if (t0 > t_min && t0 < t_max) { t = t0; return true; }
  if (t1 > t_min && t1 < t_max) { t = t1; return true; }
  return false;
}

bool intersect_box(const Ray& ray, glm::vec3 box_min, glm::vec3 box_max, float t_min,
                   float t_max, float& t) {
  t = 0;
  glm::vec3 inv_d = 1.0f / ray.direction;
  glm::vec3 t_lo = (box_min - ray.origin) * inv_d;
  glm::vec3 t_hi = (box_max - ray.origin) * inv_d;
  glm::vec3 t_near3 = glm::min(t_lo, t_hi);
  glm::vec3 t_far3 = glm::max(t_lo, t_hi);
  float t_near = std::fmax(std::fmax(t_near3.x, t_near3.y), t_near3.z);
  float t_far = std::fmin(std::fmin(t_far3.x, t_far3.y), t_far3.z);
  if (t_near > t_far) return false;
  if (t_near > t_min && t_near < t_max) { t = t_near; return true; }
  if (t_far > t_min && t_far < t_max) { t = t_far; return true; }
  return false;
}

bool intersect_quad(const Ray& ray, glm::vec3 corner, glm::vec3 edge_u, glm::vec3 edge_v,
                    float t_min, float t_max, float& t) {
  t = 0;
  glm::vec3 n = glm::cross(edge_u, edge_v);
  float denom = glm::dot(n, ray.direction);
  if (std::abs(denom) < 1e-12f) return false;
  float t_plane = glm::dot(n, corner - ray.origin) / denom;
  if (!(t_plane > t_min && t_plane < t_max)) return false;
  glm::vec3 p = ray_at(ray, t_plane) - corner;
  glm::vec3 w = n / glm::dot(n, n);
  float a = glm::dot(w, glm::cross(p, edge_v));
  float b = glm::dot(w, glm::cross(edge_u, p));
  if (a < 0 || a > 1 || b < 0 || b > 1) return false;
  t = t_plane;
  return true;
}

bool intersect_plane(const Ray& ray, glm::vec3 point, glm::vec3 normal, float t_min, float t_max,
                     float& t) {
  t = 0;
  float denom = glm::dot(normal, ray.direction);
  if (std::abs(denom) < 1e-12f) return false;
  float t_plane = glm::dot(normal, point - ray.origin) / denom;
  if (!(t_plane > t_min && t_plane < t_max)) return false;
  t = t_plane;
  return true;
}

bool intersect_triangle(const Ray& ray, glm::vec3 v0, glm::vec3 v1, glm::vec3 v2, float t_min,
                        float t_max, float& t, glm::vec2& barycentrics) {
  t = 0;
  barycentrics = glm::vec2(0);
  glm::vec3 e1 = v1 - v0;
  glm::vec3 e2 = v2 - v0;
  glm::vec3 p = glm::cross(ray.direction, e2);
  float det = glm::dot(e1, p);
  if (std::abs(det) < 1e-12f) return false;
  float inv_det = 1.0f / det;
  glm::vec3 s = ray.origin - v0;
  float u = glm::dot(s, p) * inv_det;
  if (u < 0 || u > 1) return false;
  glm::vec3 q = glm::cross(s, e1);
  float v = glm::dot(ray.direction, q) * inv_det;
  if (v < 0 || u + v > 1) return false;
  float t_hit = glm::dot(e2, q) * inv_det;
  if (!(t_hit > t_min && t_hit < t_max)) return false;
  t = t_hit;
  barycentrics = glm::vec2(u, v);
  return true;
}

bool intersect_triangle(const Ray& ray, glm::vec3 v0, glm::vec3 v1, glm::vec3 v2, float t_min,
                        float t_max, float& t) {
  glm::vec2 barycentrics;
  return intersect_triangle(ray, v0, v1, v2, t_min, t_max, t, barycentrics);
}

glm::vec3 box_normal(glm::vec3 box_min, glm::vec3 box_max, glm::vec3 p) {
  // a flat box (a planar mesh's bounds) is all face: its first flat axis
  glm::vec3 half_extent = 0.5f * (box_max - box_min);
  if (half_extent.x <= 0) return {1, 0, 0};
  if (half_extent.y <= 0) return {0, 1, 0};
  if (half_extent.z <= 0) return {0, 0, 1};
  glm::vec3 centre = 0.5f * (box_min + box_max);
  glm::vec3 local = (p - centre) / half_extent;
  glm::vec3 a = glm::abs(local);
  if (a.x >= a.y && a.x >= a.z) return {glm::sign(local.x), 0, 0};
  if (a.y >= a.z) return {0, glm::sign(local.y), 0};
  return {0, 0, glm::sign(local.z)};
}

} // namespace vkray::cpu
