// surface.glsl — what a hit point looks like: position, normals, uv,
// material, vertex colour. C++ twin: host/cpu/surface.cpp.
#ifndef VKRAY_LIB_SURFACE_GLSL
#define VKRAY_LIB_SURFACE_GLSL

#include "lib/scene_bindings.glsl"
#include "lib/scene_intersect.glsl"
#include "lib/shape_surface.glsl"
#include "lib/triangle_attributes.glsl"

/// The surface at a hit, in world space unless named object_.
struct SurfaceHit {
  vec3 position;
  vec3 normal;          ///< unit geometric normal, outward (not yet facing the ray)
  vec3 shading_normal;  ///< unit; interpolated vertex normals on smooth meshes
  vec2 uv;
  uint material;
  vec3 object_point;    ///< the hit in the instance's object space (procedural textures)
  vec3 dpdu;            ///< dp/du: zero where there is no parameterisation (mesh boxes,
  vec3 dpdv;            ///< degenerate uvs, a sphere's poles)
  vec3 object_dpdu;     ///< the same in object space
  vec3 object_dpdv;
  vec4 color;           ///< linear RGBA vertex colour, interpolated; 1 without one
};

/// Barycentric coordinates (of v1, v2) of point p in triangle (v0, v1, v2).
vec2 triangle_barycentrics(vec3 p, vec3 v0, vec3 v1, vec3 v2) {
  vec3 e1 = v1 - v0, e2 = v2 - v0, d = p - v0;
  float d00 = dot(e1, e1), d01 = dot(e1, e2), d11 = dot(e2, e2);
  float d20 = dot(d, e1), d21 = dot(d, e2);
  float denom = d00 * d11 - d01 * d01;
  return vec2(d11 * d20 - d01 * d21, d00 * d21 - d01 * d20) / denom;
}

/// dp/du and dp/dv of triangle (p0, p1, p2) with uvs (uv0, uv1, uv2), as
/// pbrt-v4's Triangle::InteractionFromIntersection solves them; zero when
/// the uvs are degenerate (|determinant| < 1e-9, as in pbrt).
void triangle_derivatives(vec3 p0, vec3 p1, vec3 p2, vec2 uv0, vec2 uv1, vec2 uv2,
                          out vec3 dpdu, out vec3 dpdv) {
  vec2 duv02 = uv0 - uv2, duv12 = uv1 - uv2;
  vec3 dp02 = p0 - p2, dp12 = p1 - p2;
  precise float det = duv02.x * duv12.y - duv02.y * duv12.x;
  if (!(abs(det) >= 1e-9)) {
    dpdu = vec3(0.0);
    dpdv = vec3(0.0);
    return;
  }
  float inv = 1.0 / det;
  precise vec3 u = (duv12.y * dp02 - duv02.y * dp12) * inv;
  precise vec3 v = (duv02.x * dp12 - duv12.x * dp02) * inv;
  dpdu = u;
  dpdv = v;
}

SurfaceHit surface_at(Ray ray, Hit hit) {
  InstanceData inst = load_instance(hit.instance);
  SurfaceHit s;
  s.position = ray_at(ray, hit.t);
  s.material = inst.material;
  s.color = vec4(1.0);
  vec4 r0, r1, r2;
  instance_world_to_object(hit.instance, ray.time, r0, r1, r2);
  vec3 p = transform_point(r0, r1, r2, s.position);
  s.object_point = p;
  vec3 n, shading;
  vec3 dpdu = vec3(0.0), dpdv = vec3(0.0);
  if (inst.type == INSTANCE_SHAPE) {
    ShapeData shape = load_shape(inst.index);
    shape_surface(shape.type, shape.p0, shape.p1, shape.p2, p, n, s.uv, dpdu, dpdv);
    shading = n;
  } else if (mesh_bounds != 0u) {
    MeshData m = load_mesh(inst.index);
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
    MeshData mesh = load_mesh(inst.index);
    if (mesh.has_normals != 0u) {
      vec3 interpolated = b0 * a.n0.xyz + b.x * a.n1.xyz + b.y * a.n2.xyz;
      if (dot(interpolated, interpolated) > 0.0) shading = normalize(interpolated);
      // vertex normals say where outside is; the winding may disagree (as pbrt-v4 does it)
      if (dot(n, shading) < 0.0) n = -n;
    }
    vec2 uv0 = vec2(a.u0, a.v0), uv1 = vec2(a.u1, a.v1), uv2 = vec2(a.u2, a.v2);
    s.uv = triangle_uv(a, b);
    triangle_derivatives(tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, uv0, uv1, uv2, dpdu, dpdv);
    s.color = mesh_color(mesh, hit.primitive, b);
  }
  vec4 w0, w1, w2;
  instance_object_to_world(hit.instance, ray.time, w0, w1, w2);
  s.object_dpdu = dpdu;
  s.object_dpdv = dpdv;
  s.dpdu = transform_vector(w0, w1, w2, dpdu);
  s.dpdv = transform_vector(w0, w1, w2, dpdv);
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
