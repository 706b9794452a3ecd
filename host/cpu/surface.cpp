// surface.cpp — see surface.h; follows shaders/lib/surface.glsl.
#include "cpu/surface.h"

#include <cmath>

#include "cpu/intersect.h"
#include "cpu/scene_intersect.h"
#include "cpu/shape_surface.h"
#include "core/transform.h"
#include "cpu/triangle_attributes.h"

namespace vkray::cpu {

glm::vec2 triangle_barycentrics(glm::vec3 p, glm::vec3 v0, glm::vec3 v1, glm::vec3 v2) {
  glm::vec3 e1 = v1 - v0, e2 = v2 - v0, d = p - v0;
  float d00 = glm::dot(e1, e1), d01 = glm::dot(e1, e2), d11 = glm::dot(e2, e2);
  float d20 = glm::dot(d, e1), d21 = glm::dot(d, e2);
  float denom = d00 * d11 - d01 * d01;
  return glm::vec2(d11 * d20 - d01 * d21, d00 * d21 - d01 * d20) / denom;
}

void triangle_derivatives(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec2 uv0, glm::vec2 uv1,
                          glm::vec2 uv2, glm::vec3& dpdu, glm::vec3& dpdv) {
  glm::vec2 duv02 = uv0 - uv2, duv12 = uv1 - uv2;
  glm::vec3 dp02 = p0 - p2, dp12 = p1 - p2;
  float det = duv02.x * duv12.y - duv02.y * duv12.x;
  if (!(std::abs(det) >= 1e-9f)) {
    dpdu = glm::vec3(0);
    dpdv = glm::vec3(0);
    return;
  }
  float inv = 1.0f / det;
  dpdu = (duv12.y * dp02 - duv02.y * dp12) * inv;
  dpdv = (duv02.x * dp12 - duv12.x * dp02) * inv;
}

SurfaceHit surface_at(const SceneBuffers& scene, bool mesh_bounds, const Ray& ray, const Hit& hit) {
  const InstanceData& inst = scene.instances[hit.instance];
  SurfaceHit s;
  s.position = ray_at(ray, hit.t);
  s.material = inst.material;
  vec4 r0, r1, r2;
  instance_world_to_object(scene, hit.instance, ray.time, r0, r1, r2);
  glm::vec3 p = transform_point(r0, r1, r2, s.position);
  s.object_point = p;
  glm::vec3 n, shading;
  glm::vec3 dpdu(0), dpdv(0);
  if (inst.type == INSTANCE_SHAPE) {
    const ShapeData& shape = scene.shapes[inst.index];
    shape_surface(shape.type, shape.p0, shape.p1, shape.p2, p, n, s.uv, dpdu, dpdv);
    shading = n;
  } else if (mesh_bounds) {
    const MeshData& m = scene.meshes[inst.index];
    n = box_normal(m.bounds_min, m.bounds_max, p);
    s.uv = glm::vec2(0);
    shading = n;
  } else {
    // a mesh triangle: face normal, vertex normals and uvs by barycentrics
    const TriangleData& tri = scene.triangles[hit.primitive];
    const TriangleAttributes& a = scene.attributes[hit.primitive];
    n = glm::normalize(glm::cross(glm::vec3(tri.v1 - tri.v0), glm::vec3(tri.v2 - tri.v0)));
    glm::vec2 b = triangle_barycentrics(p, tri.v0, tri.v1, tri.v2);
    float b0 = 1.0f - b.x - b.y;
    shading = n;
    const MeshData& mesh = scene.meshes[inst.index];
    if (mesh.has_normals != 0) {
      glm::vec3 interpolated = b0 * glm::vec3(a.n0) + b.x * glm::vec3(a.n1) + b.y * glm::vec3(a.n2);
      if (glm::dot(interpolated, interpolated) > 0) shading = glm::normalize(interpolated);
      // vertex normals say where outside is; the winding may disagree (as pbrt-v4 does it)
      if (glm::dot(n, shading) < 0) n = -n;
    }
    glm::vec2 uv0(a.u0, a.v0), uv1(a.u1, a.v1), uv2(a.u2, a.v2);
    s.uv = triangle_uv(a, b);
    triangle_derivatives(tri.v0, tri.v1, tri.v2, uv0, uv1, uv2, dpdu, dpdv);
    s.color = mesh_color(scene, mesh, hit.primitive, b);
  }
  vec4 w0, w1, w2;
  instance_object_to_world(scene, hit.instance, ray.time, w0, w1, w2);
  s.object_dpdu = dpdu;
  s.object_dpdv = dpdv;
  s.dpdu = transform_vector(w0, w1, w2, dpdu);
  s.dpdv = transform_vector(w0, w1, w2, dpdv);
  s.normal = glm::normalize(transform_normal(r0, r1, r2, n));
  s.shading_normal = glm::normalize(transform_normal(r0, r1, r2, shading));
  return s;
}

void face_forward(SurfaceHit& s, glm::vec3 direction) {
  if (glm::dot(s.normal, direction) > 0) {
    s.normal = -s.normal;
    s.shading_normal = -s.shading_normal;
  } else if (glm::dot(s.shading_normal, direction) > 0) {
    s.shading_normal = s.normal;
  }
}

} // namespace vkray::cpu
