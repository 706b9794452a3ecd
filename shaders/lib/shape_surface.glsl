// shape_surface.glsl — the outward unit geometric normal (not face-forwarded)
// and the UV of every analytic shape (SHAPE_* in shaders/shared/scene_layout.h)
// at an object-space point on its surface, typically ray_at(ray, t) of a hit.
// C++ twin: host/cpu/shape_surface.cpp (same names, same order of operations).
//
// UV conventions, all in [0, 1]. "The angle about +y" is phi = atan(-z, x)
// wrapped to [0, 2 pi): right-handed about +y, from +x toward -z (so that a
// texture seen from outside is not mirrored), 0 on the axis itself.
//   sphere    u = phi / 2 pi of the direction from the centre; v = theta / pi,
//             theta the angle from the bottom pole (v = 0 at -y, 1 at +y).
//   box       per face, as seen from outside with +y up on the side faces
//             (-z up on the +y face, +z up on the -y face): u to the right,
//             v up, each over the face's extent. +x: (1 - z, y); -x: (z, y);
//             +y: (x, 1 - z); -y: (x, z); +z: (x, y); -z: (1 - x, y), with
//             x, y, z here (p - min) / (max - min).
//   quad      bilinear: p = corner + u edge_u + v edge_v, found with
//             w = n / |n|^2 as in intersect_quad.
//   disk      u = phi / 2 pi; v = (r - inner) / (radius - inner), r = |p.xz|.
//   cylinder, cone   side: u = phi / 2 pi, v = y / height; caps as the disk
//             (inner radius 0, the same angle about +y).
//   torus     u = phi / 2 pi around the major circle; v = theta / 2 pi around
//             the tube, theta = atan(y, |p.xz| - R) wrapped to [0, 2 pi): 0 on
//             the outer equator, 1/4 on top, 1/2 on the inner equator.
//   plane     not in [0, 1]: the coordinates of p - point in the plane's frame,
//             in object-space units, u along the tangent p2 and v along
//             normal x tangent (textures repeat once a unit); for normal +y
//             the tangent is +x and (u, v) = (x, -z), as the box's +y face.
// Derivatives dp/du and dp/dv (object space, the lengths of one unit of u and
// v) come with the uv where a shape has a parameterisation; they are zero
// where it degenerates (the poles of a sphere, the centre of a disk), which
// callers take as "no tangent" (material_textures.glsl falls back to
// make_frame).
// Part selection on cylinders and cones: the part (side, bottom cap, top cap)
// nearest p wins: the side's distance is |r - radius(y)| / sqrt(1 + k^2),
// k = d radius / dy, a cap's |y - y_cap|; only caps that exist (capped, and
// of nonzero radius) count; ties go to the side, then to the bottom cap, as in
// intersect_cylinder and intersect_cone, where an equal t keeps the side.
#ifndef VKRAY_LIB_SHAPE_SURFACE_GLSL
#define VKRAY_LIB_SHAPE_SURFACE_GLSL

#include "lib/constants.glsl"
#include "lib/intersect.glsl"
#include "lib/scene_types.glsl"
#include "shared/scene_layout.h"

// ---- Helpers ---------------------------------------------------------------------

/// The angle of p about +y in [0, 2 pi): right-handed, from +x toward -z; 0 on
/// the y axis (where atan(0, 0) is undefined).
float shape_angle_y(vec3 p) {
  if (p.x == 0.0 && p.z == 0.0) return 0.0;
  float phi = atan(-p.z, p.x);
  return phi < 0.0 ? phi + TWO_PI : phi;
}

/// The unit direction of p.xz from the y axis, (1, 0) on the axis.
vec2 shape_radial(vec3 p) {
  float r = length(p.xz);
  return r > 0.0 ? p.xz / r : vec2(1.0, 0.0);
}

/// A disk or cap in the plane of p facing +y (facing = 1) or -y (facing = -1),
/// radius `radius` around a hole of radius `inner`, with dp/du and dp/dv.
void shape_surface_disk(vec3 p, float radius, float inner, float facing, out vec3 normal,
                        out vec2 uv, out vec3 dpdu, out vec3 dpdv) {
  normal = vec3(0.0, facing, 0.0);
  float span = radius - inner;
  float v = span > 0.0 ? (length(p.xz) - inner) / span : 0.0;
  uv = vec2(shape_angle_y(p) / TWO_PI, v);
  vec2 radial = shape_radial(p);
  dpdu = TWO_PI * vec3(p.z, 0.0, -p.x);
  dpdv = span * vec3(radial.x, 0.0, radial.y);
}

/// The same without the derivatives.
void shape_surface_disk(vec3 p, float radius, float inner, float facing, out vec3 normal,
                        out vec2 uv) {
  vec3 dpdu, dpdv;
  shape_surface_disk(p, radius, inner, facing, normal, uv, dpdu, dpdv);
}

/// A cylinder or cone: radius r0 at y = 0 to r1 at y = height, the side and,
/// when capped, the end disks of nonzero radius; the nearest part wins.
void shape_surface_cone(vec3 p, float r0, float height, float r1, bool capped, out vec3 normal,
                        out vec2 uv, out vec3 dpdu, out vec3 dpdv) {
  float k = (r1 - r0) / height;  // d radius / dy
  float d_side = abs(length(p.xz) - (r0 + k * p.y)) / sqrt(1.0 + k * k);
  float d_bottom = capped && r0 > 0.0 ? abs(p.y) : FLOAT_MAX;
  float d_top = capped && r1 > 0.0 ? abs(p.y - height) : FLOAT_MAX;
  if (d_bottom < d_side && d_bottom <= d_top) {
    shape_surface_disk(p, r0, 0.0, -1.0, normal, uv, dpdu, dpdv);
  } else if (d_top < d_side) {
    shape_surface_disk(p, r1, 0.0, 1.0, normal, uv, dpdu, dpdv);
  } else {
    // the gradient of x^2 + z^2 - (r0 + k y)^2, over 2 radius(y)
    vec2 radial = shape_radial(p);
    normal = normalize(vec3(radial.x, -k, radial.y));
    uv = vec2(shape_angle_y(p) / TWO_PI, p.y / height);
    dpdu = TWO_PI * vec3(p.z, 0.0, -p.x);
    dpdv = height * vec3(k * radial.x, 1.0, k * radial.y);
  }
}

/// The same without the derivatives.
void shape_surface_cone(vec3 p, float r0, float height, float r1, bool capped, out vec3 normal,
                        out vec2 uv) {
  vec3 dpdu, dpdv;
  shape_surface_cone(p, r0, height, r1, capped, normal, uv, dpdu, dpdv);
}

// ---- Every shape -------------------------------------------------------------------

/// The outward unit geometric normal, the UV and dp/du, dp/dv at
/// object-space point p on the surface of the shape with tag `type`
/// (SHAPE_*) and parameters p0, p1, p2 as packed in ShapeData; conventions in
/// the file comment. An unknown tag gives normal +y, uv 0 and no derivatives.
void shape_surface(uint type, vec4 p0, vec4 p1, vec4 p2, vec3 p, out vec3 normal, out vec2 uv,
                   out vec3 dpdu, out vec3 dpdv) {
  normal = vec3(0.0, 1.0, 0.0);
  uv = vec2(0.0);
  dpdu = vec3(0.0);
  dpdv = vec3(0.0);
  type = live_type(shape_types, type);
  if (!type_present(shape_types, type)) return;
  if (type == SHAPE_SPHERE) {
    normal = normalize(p - p0.xyz);
    uv = vec2(shape_angle_y(normal) / TWO_PI, acos(clamp(-normal.y, -1.0, 1.0)) / PI);
    // p = c + r (sin t cos phi, -cos t, -sin t sin phi), u = phi / 2 pi, v = t / pi
    vec3 q = p - p0.xyz;
    vec2 radial = shape_radial(q);
    dpdu = TWO_PI * vec3(q.z, 0.0, -q.x);
    dpdv = PI * vec3(-q.y * radial.x, length(q.xz), -q.y * radial.y);
  } else if (type == SHAPE_BOX) {
    normal = box_normal(p0.xyz, p1.xyz, p);
    vec3 e = max(p1.xyz - p0.xyz, vec3(1e-30));
    vec3 l = (p - p0.xyz) / e;
    if (normal.x != 0.0) {
      uv = vec2(normal.x > 0.0 ? 1.0 - l.z : l.z, l.y);
      dpdu = vec3(0.0, 0.0, normal.x > 0.0 ? -e.z : e.z);
      dpdv = vec3(0.0, e.y, 0.0);
    } else if (normal.y != 0.0) {
      uv = vec2(l.x, normal.y > 0.0 ? 1.0 - l.z : l.z);
      dpdu = vec3(e.x, 0.0, 0.0);
      dpdv = vec3(0.0, 0.0, normal.y > 0.0 ? -e.z : e.z);
    } else {
      uv = vec2(normal.z >= 0.0 ? l.x : 1.0 - l.x, l.y);
      dpdu = vec3(normal.z >= 0.0 ? e.x : -e.x, 0.0, 0.0);
      dpdv = vec3(0.0, e.y, 0.0);
    }
  } else if (type == SHAPE_QUAD) {
    vec3 n = cross(p1.xyz, p2.xyz);
    normal = normalize(n);
    vec3 q = p - p0.xyz;
    vec3 w = n / dot(n, n);
    uv = vec2(dot(w, cross(q, p2.xyz)), dot(w, cross(p1.xyz, q)));
    dpdu = p1.xyz;
    dpdv = p2.xyz;
  } else if (type == SHAPE_DISK) {
    shape_surface_disk(p, p0.x, p0.y, 1.0, normal, uv, dpdu, dpdv);
  } else if (type == SHAPE_CYLINDER) {
    shape_surface_cone(p, p0.x, p0.y, p0.x, p0.z != 0.0, normal, uv, dpdu, dpdv);
  } else if (type == SHAPE_CONE) {
    shape_surface_cone(p, p0.x, p0.y, p0.z, p0.w != 0.0, normal, uv, dpdu, dpdv);
  } else if (type == SHAPE_TORUS) {
    vec2 radial = shape_radial(p);
    vec2 tube = vec2(length(p.xz) - p0.x, p.y);  // from the tube's centre circle
    normal = normalize(vec3(tube.x * radial.x, tube.y, tube.x * radial.y));
    float theta = tube.x == 0.0 && tube.y == 0.0 ? 0.0 : atan(tube.y, tube.x);
    if (theta < 0.0) theta += TWO_PI;
    uv = vec2(shape_angle_y(p) / TWO_PI, theta / TWO_PI);
    dpdu = TWO_PI * vec3(p.z, 0.0, -p.x);
    dpdv = TWO_PI * vec3(-p.y * radial.x, tube.x, -p.y * radial.y);
  } else if (type == SHAPE_PLANE) {
    normal = p1.xyz;
    vec3 bitangent = cross(p1.xyz, p2.xyz);
    vec3 q = p - p0.xyz;
    uv = vec2(dot(q, p2.xyz), dot(q, bitangent));
    dpdu = p2.xyz;
    dpdv = bitangent;
  }
}

/// The outward unit geometric normal and the UV alone.
void shape_surface(uint type, vec4 p0, vec4 p1, vec4 p2, vec3 p, out vec3 normal, out vec2 uv) {
  vec3 dpdu, dpdv;
  shape_surface(type, p0, p1, p2, p, normal, uv, dpdu, dpdv);
}

#endif
