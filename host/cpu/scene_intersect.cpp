// scene_intersect.cpp — see scene_intersect.h.
#include "cpu/scene_intersect.h"

#include "cpu/intersect.h"

namespace vkray::cpu {

bool intersect_shape(const SceneBuffers& scene, uint32_t index, const Ray& ray, float t_min,
                     float t_max, float& t) {
  const ShapeData& s = scene.shapes[index];
  switch (s.info.x) {
  case SHAPE_SPHERE: return intersect_sphere(ray, s.p0, t_min, t_max, t);
  case SHAPE_BOX: return intersect_box(ray, s.p0, s.p1, t_min, t_max, t);
  case SHAPE_QUAD: return intersect_quad(ray, s.p0, s.p1, s.p2, t_min, t_max, t);
  case SHAPE_TRIANGLE: {
    const TriangleData& tri = scene.triangles[s.info.z];
    return intersect_triangle(ray, tri.v0, tri.v1, tri.v2, t_min, t_max, t);
  }
  }
  t = 0;
  return false;
}

bool intersect_scene(const SceneBuffers& scene, const Ray& ray, float t_min, float t_max,
                     Hit& hit) {
  hit.t = t_max;
  hit.shape = 0;
  bool found = false;
  uint32_t count = scene.globals.counts.x;
  for (uint32_t i = 0; i < count; ++i) {
    float t;
    if (intersect_shape(scene, i, ray, t_min, hit.t, t)) {
      hit.t = t;
      hit.shape = i;
      found = true;
    }
  }
  return found;
}

bool occluded(const SceneBuffers& scene, const Ray& ray, float t_min, float t_max) {
  uint32_t count = scene.globals.counts.x;
  for (uint32_t i = 0; i < count; ++i) {
    float t;
    if (intersect_shape(scene, i, ray, t_min, t_max, t)) return true;
  }
  return false;
}

glm::vec3 shape_normal(const SceneBuffers& scene, uint32_t index, glm::vec3 p) {
  const ShapeData& s = scene.shapes[index];
  switch (s.info.x) {
  case SHAPE_SPHERE: return glm::normalize(p - glm::vec3(s.p0));
  case SHAPE_BOX: return box_normal(s.p0, s.p1, p);
  case SHAPE_QUAD: return glm::normalize(glm::cross(glm::vec3(s.p1), glm::vec3(s.p2)));
  case SHAPE_TRIANGLE: {
    const TriangleData& tri = scene.triangles[s.info.z];
    return glm::normalize(glm::cross(glm::vec3(tri.v1 - tri.v0), glm::vec3(tri.v2 - tri.v0)));
  }
  }
  return {0, 0, 1};
}

} // namespace vkray::cpu
