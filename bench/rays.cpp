// rays.cpp — see rays.h.
#include "rays.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "cpu/camera.h"
#include "cpu/rng.h"
#include "core/transform.h"

namespace vkray::bench {

namespace {

BenchRay make_ray(glm::vec3 origin, glm::vec3 direction, float t_min, float t_max) {
  return {origin, t_min, direction, t_max};
}

/// Shirley and Chiu's concentric map of [0, 1)^2 to the unit disk.
glm::vec2 concentric_disk(glm::vec2 u) {
  glm::vec2 o = 2.0f * u - 1.0f;
  if (o.x == 0 && o.y == 0) return {0, 0};
  constexpr float quarter_pi = std::numbers::pi_v<float> / 4;
  float r, theta;
  if (std::abs(o.x) > std::abs(o.y)) {
    r = o.x;
    theta = quarter_pi * (o.y / o.x);
  } else {
    r = o.y;
    theta = 2 * quarter_pi - quarter_pi * (o.x / o.y);
  }
  return r * glm::vec2(std::cos(theta), std::sin(theta));
}

/// A cosine-distributed direction about unit `n` (Malley's method).
glm::vec3 cosine_direction(glm::vec3 n, glm::vec2 u) {
  glm::vec2 d = concentric_disk(u);
  float z = std::sqrt(std::max(0.0f, 1 - d.x * d.x - d.y * d.y));
  // Duff et al.'s branchless orthonormal basis
  float sign = std::copysign(1.0f, n.z);
  float a = -1 / (sign + n.z), b = n.x * n.y * a;
  glm::vec3 t(1 + sign * n.x * n.x * a, sign * b, -sign * n.x);
  glm::vec3 bt(b, sign + n.y * n.y * a, -n.y);
  return glm::normalize(d.x * t + d.y * bt + z * n);
}

/// The world-space unit face normal of a hit (of an analytic shape: none,
/// since the benchmark meshes are all triangles; then the reversed ray).
glm::vec3 face_normal(const SceneBuffers& scene, const BenchResult& hit, glm::vec3 direction) {
  const InstanceData& inst = scene.instances[hit.instance];
  if (inst.type != INSTANCE_MESH) return -direction;
  const TriangleData& tri = scene.triangles[hit.primitive];
  const vec4* w = inst.object_to_world;
  glm::vec3 v0 = cpu::transform_point(w[0], w[1], w[2], glm::vec3(tri.v0));
  glm::vec3 v1 = cpu::transform_point(w[0], w[1], w[2], glm::vec3(tri.v1));
  glm::vec3 v2 = cpu::transform_point(w[0], w[1], w[2], glm::vec3(tri.v2));
  glm::vec3 n = glm::cross(v1 - v0, v2 - v0);
  float length = glm::length(n);
  return length > 0 ? n / length : -direction;
}

} // namespace

RaySet primary_rays(const SceneBuffers& scene) {
  RaySet set{"primary", false, {}};
  const uint32_t width = scene.width(), height = scene.height(), tile = 8;
  set.rays.reserve(size_t(width) * height);
  for (uint32_t ty = 0; ty < height; ty += tile) {
    for (uint32_t tx = 0; tx < width; tx += tile) {
      for (uint32_t y = ty; y < std::min(height, ty + tile); ++y) {
        for (uint32_t x = tx; x < std::min(width, tx + tile); ++x) {
          glm::vec2 film((float(x) + 0.5f) / float(width), (float(y) + 0.5f) / float(height));
          cpu::Ray ray{glm::vec3(scene.globals.camera.origin), cpu::camera_direction(scene.globals.camera, film)};
          set.rays.push_back(make_ray(ray.origin, ray.direction, 0.0f, 1e30f));
        }
      }
    }
  }
  return set;
}

SecondaryRays secondary_rays(const SceneBuffers& scene, const RaySet& primary,
                             const std::vector<BenchResult>& hits, float epsilon,
                             uint32_t seed) {
  SecondaryRays out{{"shadow", true, {}}, {"diffuse", false, {}}};
  glm::vec3 light = scene.lights.empty() ? glm::vec3(0, 1e3f, 0)
                                         : glm::vec3(scene.lights[0].position);
  for (size_t i = 0; i < hits.size(); ++i) {
    if (hits[i].hit == 0) continue;
    glm::vec3 origin = primary.rays[i].origin, direction = primary.rays[i].direction;
    float t = hits[i].t;
    glm::vec3 n = face_normal(scene, hits[i], direction);
    if (glm::dot(n, direction) > 0) n = -n;
    glm::vec3 p = origin + t * direction + epsilon * n;

    glm::vec3 to_light = light - p;
    float distance = glm::length(to_light);
    glm::vec3 l = to_light / distance;
    if (glm::dot(n, l) > 0) out.shadow.rays.push_back(make_ray(p, l, 0.0f, distance));

    auto index = uint32_t(i);
    glm::vec2 u(cpu::rng(index, 0, 0, seed), cpu::rng(index, 0, 1, seed));
    out.diffuse.rays.push_back(make_ray(p, cosine_direction(n, u), 0.0f, 1e30f));
  }
  return out;
}

float scene_radius(const SceneBuffers& scene) {
  if (scene.tlas.empty()) return 1;
  const BvhNode& root = scene.tlas[0];
  glm::vec3 lo(root.left_min), hi(root.left_max);
  // a lone-leaf root's right child is a placeholder at FLT_MAX (bvh/gpu_layout.h)
  if (root.right_min.x < std::numeric_limits<float>::max()) {
    lo = glm::min(lo, glm::vec3(root.right_min));
    hi = glm::max(hi, glm::vec3(root.right_max));
  }
  return 0.5f * glm::length(hi - lo);
}

double hit_fraction(const std::vector<BenchResult>& results) {
  if (results.empty()) return 0;
  size_t hits = 0;
  for (const BenchResult& r : results) hits += r.hit != 0;
  return double(hits) / double(results.size());
}

double agreement(const std::vector<BenchResult>& a, const std::vector<BenchResult>& b,
                 bool any_hit) {
  if (a.size() != b.size() || a.empty()) return 0;
  size_t same = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].hit != b[i].hit) continue;
    if (any_hit || a[i].hit == 0) {
      ++same;
      continue;
    }
    float ta = a[i].t, tb = b[i].t;
    same += std::abs(ta - tb) <= 1e-3f * std::max(1.0f, std::abs(tb));
  }
  return double(same) / double(a.size());
}

} // namespace vkray::bench
