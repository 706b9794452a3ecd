// surface.glsl — what a hit point looks like: position, normals, uv,
// material. C++ twin: host/cpu/surface.cpp.
#ifndef VKRAY_LIB_SURFACE_GLSL
#define VKRAY_LIB_SURFACE_GLSL

#include "lib/scene_intersect.glsl"
#include "lib/shape_surface.glsl"

/// The surface at a hit, in world space.
struct SurfaceHit {
  vec3 position;
  vec3 normal;          ///< unit geometric normal, outward (not yet facing the ray)
  vec3 shading_normal;  ///< unit; interpolated vertex normals on smooth meshes
  vec2 uv;
  uint material;
};

/// Barycentric coordinates (of v1, v2) of point p in triangle (v0, v1, v2).
vec2 triangle_barycentrics(vec3 p, vec3 v0, vec3 v1, vec3 v2) {
  vec3 e1 = v1 - v0, e2 = v2 - v0, d = p - v0;
  float d00 = dot(e1, e1), d01 = dot(e1, e2), d11 = dot(e2, e2);
  float d20 = dot(d, e1), d21 = dot(d, e2);
  float denom = d00 * d11 - d01 * d01;
  return vec2(d11 * d20 - d01 * d21, d00 * d21 - d01 * d20) / denom;
}

SurfaceHit surface_at(Ray ray, Hit hit) {
  InstanceData inst = instances[hit.instance];
  SurfaceHit s;
  s.position = ray_at(ray, hit.t);
  s.material = inst.info.z;
  vec4 r0, r1, r2;
  instance_world_to_object(hit.instance, ray.time, r0, r1, r2);
  vec3 p = transform_point(r0, r1, r2, s.position);
  vec3 n, shading;
  if (inst.info.x == INSTANCE_SHAPE) {
    ShapeData shape = shapes[inst.info.y];
    shape_surface(shape.info.x, shape.p0, shape.p1, shape.p2, p, n, s.uv);
    shading = n;
  } else if (mesh_bounds != 0u) {
    MeshData m = meshes[inst.info.y];
    n = box_normal(m.bounds_min.xyz, m.bounds_max.xyz, p);
    s.uv = vec2(0.0);
    shading = n;
  } else {
    // a mesh triangle: face normal, vertex normals and uvs by barycentrics
    TriangleData tri = load_triangle(hit.primitive);
    TriangleAttributes a = load_attributes(hit.primitive);
    n = normalize(cross(tri.v1.xyz - tri.v0.xyz, tri.v2.xyz - tri.v0.xyz));
    vec2 b = triangle_barycentrics(p, tri.v0.xyz, tri.v1.xyz, tri.v2.xyz);
    float b0 = 1.0 - b.x - b.y;
    shading = n;
    if (meshes[inst.info.y].info.w != 0u) {
      vec3 interpolated = b0 * a.n0.xyz + b.x * a.n1.xyz + b.y * a.n2.xyz;
      if (dot(interpolated, interpolated) > 0.0) shading = normalize(interpolated);
      // vertex normals say where outside is; the winding may disagree (as pbrt-v4 does it)
      if (dot(n, shading) < 0.0) n = -n;
    }
    s.uv = b0 * vec2(a.n0.w, a.n1.w) + b.x * vec2(a.n2.w, a.uv.x) + b.y * a.uv.yz;
  }
  s.normal = normalize(transform_normal(r0, r1, r2, n));
  s.shading_normal = normalize(transform_normal(r0, r1, r2, shading));
  return s;
}

/// Turns both normals to the side the ray came from.
void face_forward(inout SurfaceHit s, vec3 direction) {
  if (dot(s.normal, direction) > 0.0) {
    s.normal = -s.normal;
    s.shading_normal = -s.shading_normal;
  } else if (dot(s.shading_normal, direction) > 0.0) {
    // an interpolated normal may lean past the view: fall back to the face's
    s.shading_normal = s.normal;
  }
}

#endif
