// scene_intersect.glsl — the nearest hit and shadow queries over the scene.
//
// Brute force over every shape for now, behind intersect_scene() and
// occluded() so that a BVH traversal can replace the loop. C++ twin:
// host/cpu/scene_intersect.cpp.
#ifndef VKRAY_LIB_SCENE_INTERSECT_GLSL
#define VKRAY_LIB_SCENE_INTERSECT_GLSL

#include "lib/intersect.glsl"
#include "lib/scene_bindings.glsl"

/// Intersects one shape (by its type tag).
bool intersect_shape(uint index, Ray ray, float t_min, float t_max, out float t) {
  ShapeData s = shapes[index];
  switch (s.info.x) {
    case SHAPE_SPHERE: return intersect_sphere(ray, s.p0, t_min, t_max, t);
    case SHAPE_BOX: return intersect_box(ray, s.p0.xyz, s.p1.xyz, t_min, t_max, t);
    case SHAPE_QUAD: return intersect_quad(ray, s.p0.xyz, s.p1.xyz, s.p2.xyz, t_min, t_max, t);
    case SHAPE_TRIANGLE: {
      TriangleData tri = triangles[s.info.z];
      return intersect_triangle(ray, tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, t_min, t_max, t);
    }
  }
  t = 0.0;
  return false;
}

/// The nearest hit with t_min < t < t_max.
bool intersect_scene(Ray ray, float t_min, float t_max, out Hit hit) {
  hit.t = t_max;
  hit.shape = 0u;
  bool found = false;
  uint count = globals.counts.x;
  for (uint i = 0u; i < count; ++i) {
    float t;
    if (intersect_shape(i, ray, t_min, hit.t, t)) {
      hit.t = t;
      hit.shape = i;
      found = true;
    }
  }
  return found;
}

/// Any hit with t_min < t < t_max (shadow rays): stops at the first.
bool occluded(Ray ray, float t_min, float t_max) {
  uint count = globals.counts.x;
  for (uint i = 0u; i < count; ++i) {
    float t;
    if (intersect_shape(i, ray, t_min, t_max, t)) return true;
  }
  return false;
}

/// Unit geometric normal of a shape at point p (not yet facing the ray).
vec3 shape_normal(uint index, vec3 p) {
  ShapeData s = shapes[index];
  switch (s.info.x) {
    case SHAPE_SPHERE: return normalize(p - s.p0.xyz);
    case SHAPE_BOX: return box_normal(s.p0.xyz, s.p1.xyz, p);
    case SHAPE_QUAD: return normalize(cross(s.p1.xyz, s.p2.xyz));
    case SHAPE_TRIANGLE: {
      TriangleData tri = triangles[s.info.z];
      return normalize(cross(tri.v1.xyz - tri.v0.xyz, tri.v2.xyz - tri.v0.xyz));
    }
  }
  return vec3(0.0, 0.0, 1.0);
}

#endif
