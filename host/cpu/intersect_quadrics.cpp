// intersect_quadrics.cpp — see intersect_quadrics.h; the order of operations
// follows shaders/lib/intersect_quadrics.glsl line by line.
#include "cpu/intersect_quadrics.h"

#include <cmath>

namespace vkray::cpu {

// ---- Disk --------------------------------------------------------------------

bool intersect_disk(const Ray& ray, glm::vec4 disk, float t_min, float t_max, float& t) {
  t = 0;
  if (std::abs(ray.direction.y) < 1e-12f) return false;
  float t_plane = -ray.origin.y / ray.direction.y;
  if (!(t_plane > t_min && t_plane < t_max)) return false;
  glm::vec3 p = ray_at(ray, t_plane);
  float r2 = p.x * p.x + p.z * p.z;
  if (r2 > disk.x * disk.x || r2 < disk.y * disk.y) return false;
  t = t_plane;
  return true;
}

// ---- Helpers shared by the cylinder and the cone -------------------------------

namespace {

/// Keeps the side root t = t_shift + x when it lies in (t_min, t_best) and its
/// point, at height oy + x dy, is within [0, height].
void quadric_keep_side_root(float x, float t_shift, float oy, float dy, float height, float t_min,
                            float& t_best, bool& hit) {
  float t_root = t_shift + x;
  float y = oy + x * dy;
  if (t_root > t_min && t_root < t_best && y >= 0 && y <= height) {
    t_best = t_root;
    hit = true;
  }
}

/// Keeps the hit with the disk of `radius` in the plane y = y_cap when it lies
/// in (t_min, t_best). An equal t keeps the side (the cap test is strict).
void quadric_keep_cap(const Ray& ray, float y_cap, float radius, float t_min, float& t_best,
                      bool& hit) {
  Ray shifted{ray.origin - glm::vec3(0, y_cap, 0), ray.direction, ray.time};
  float t_cap;
  if (intersect_disk(shifted, glm::vec4(radius, 0, 0, 0), t_min, t_best, t_cap)) {
    t_best = t_cap;
    hit = true;
  }
}

} // namespace

// ---- Cylinder ------------------------------------------------------------------

bool intersect_cylinder(const Ray& ray, glm::vec4 cylinder, float t_min, float t_max, float& t) {
  t = 0;
  float radius = cylinder.x;
  float height = cylinder.y;
  float t_best = t_max;
  bool hit = false;
  // side: |f + t d|^2 = radius^2 in the xz plane, a t^2 - 2 b t + c = 0
  glm::vec2 f(ray.origin.x, ray.origin.z);
  glm::vec2 d(ray.direction.x, ray.direction.z);
  float a = glm::dot(d, d);
  if (a > 1e-12f) {
    float b = -glm::dot(f, d);
    glm::vec2 h = f + (b / a) * d; // axis-to-line offset
    float r2 = radius * radius;
    float discriminant = a * (r2 - glm::dot(h, h));
    if (discriminant >= 0) {
      float q = b + (b >= 0 ? std::sqrt(discriminant) : -std::sqrt(discriminant));
      float c = glm::dot(f, f) - r2;
      float t0 = q != 0 ? c / q : 0;
      float t1 = q / a;
      quadric_keep_side_root(t0, 0, ray.origin.y, ray.direction.y, height, t_min, t_best, hit);
      quadric_keep_side_root(t1, 0, ray.origin.y, ray.direction.y, height, t_min, t_best, hit);
    }
  }
  // caps
  if (cylinder.z != 0) {
    quadric_keep_cap(ray, 0, radius, t_min, t_best, hit);
    quadric_keep_cap(ray, height, radius, t_min, t_best, hit);
  }
  if (hit) t = t_best;
  return hit;
}

// ---- Cone ------------------------------------------------------------------------

bool intersect_cone(const Ray& ray, glm::vec4 cone, float t_min, float t_max, float& t) {
  t = 0;
  float r0 = cone.x;
  float height = cone.y;
  float r1 = cone.z;
  float t_best = t_max;
  bool hit = false;
  // side, from the ray's point o nearest the axis midpoint
  float k = (r1 - r0) / height;
  glm::vec3 d = ray.direction;
  float t_shift = glm::dot(glm::vec3(0, 0.5f * height, 0) - ray.origin, d);
  glm::vec3 o = ray_at(ray, t_shift);
  float radius_o = r0 + k * o.y; // the cone's radius at the height of o
  float kd = k * d.y;
  float a = d.x * d.x + d.z * d.z - kd * kd;
  float b = o.x * d.x + o.z * d.z - radius_o * kd;
  float c = o.x * o.x + o.z * o.z - radius_o * radius_o;
  float discriminant = b * b - a * c;
  if (discriminant >= 0) {
    float q = -(b + (b >= 0 ? std::sqrt(discriminant) : -std::sqrt(discriminant)));
    if (a != 0) quadric_keep_side_root(q / a, t_shift, o.y, d.y, height, t_min, t_best, hit);
    if (q != 0) quadric_keep_side_root(c / q, t_shift, o.y, d.y, height, t_min, t_best, hit);
  }
  // caps where the radius is nonzero
  if (cone.w != 0) {
    if (r0 > 0) quadric_keep_cap(ray, 0, r0, t_min, t_best, hit);
    if (r1 > 0) quadric_keep_cap(ray, height, r1, t_min, t_best, hit);
  }
  if (hit) t = t_best;
  return hit;
}

} // namespace vkray::cpu
