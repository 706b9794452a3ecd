// shape_surface.h — C++ twin of shaders/lib/shape_surface.glsl: the outward
// unit geometric normal (not face-forwarded) and the UV of every analytic
// shape (SHAPE_* in shaders/shared/scene_layout.h) at an object-space point on
// its surface. The UV conventions and the part selection on cylinders and
// cones are documented in the GLSL file; in short, with phi the right-handed
// angle about +y from +x toward -z:
//   sphere (phi / 2pi, theta / pi from -y); box per face, unmirrored from
//   outside; quad bilinear (u along edge_u, v along edge_v); disk
//   (phi / 2pi, (r - inner) / (radius - inner)); cylinder and cone side
//   (phi / 2pi, y / height), caps as the disk, the nearest part wins (ties:
//   the side); torus (phi / 2pi, theta / 2pi around the tube from the outer
//   equator toward +y); plane (p - point in its tangent frame, object-space
//   units: u along the tangent, v along normal x tangent; for normal +y,
//   (x, -z)).
// The overloads with dpdu and dpdv also give the object-space derivatives of
// the point along u and v (zero where the parameterisation degenerates).
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

namespace vkray::cpu {

/// The angle of p about +y in [0, 2 pi): right-handed, from +x toward -z; 0 on
/// the y axis.
float shape_angle_y(glm::vec3 p);

/// The unit direction of p.xz from the y axis, (1, 0) on the axis.
glm::vec2 shape_radial(glm::vec3 p);

/// A disk or cap in the plane of p facing +y (facing = 1) or -y (facing = -1),
/// radius `radius` around a hole of radius `inner`.
void shape_surface_disk(glm::vec3 p, float radius, float inner, float facing, glm::vec3& normal,
                        glm::vec2& uv);
/// The same with dp/du and dp/dv.
void shape_surface_disk(glm::vec3 p, float radius, float inner, float facing, glm::vec3& normal,
                        glm::vec2& uv, glm::vec3& dpdu, glm::vec3& dpdv);

/// A cylinder or cone: radius r0 at y = 0 to r1 at y = height, the side and,
/// when capped, the end disks of nonzero radius; the nearest part wins.
void shape_surface_cone(glm::vec3 p, float r0, float height, float r1, bool capped,
                        glm::vec3& normal, glm::vec2& uv);
/// The same with dp/du and dp/dv.
void shape_surface_cone(glm::vec3 p, float r0, float height, float r1, bool capped,
                        glm::vec3& normal, glm::vec2& uv, glm::vec3& dpdu, glm::vec3& dpdv);

/// The outward unit geometric normal and the UV at object-space point p on
/// the surface of the shape with tag `type` (SHAPE_*) and parameters p0, p1,
/// p2 as packed in ShapeData. An unknown tag gives normal +y and uv 0.
void shape_surface(uint32_t type, glm::vec4 p0, glm::vec4 p1, glm::vec4 p2, glm::vec3 p,
                   glm::vec3& normal, glm::vec2& uv);
/// The same with the object-space derivatives dp/du and dp/dv (zero where
/// the parameterisation degenerates: a sphere's poles, a disk's centre).
void shape_surface(uint32_t type, glm::vec4 p0, glm::vec4 p1, glm::vec4 p2, glm::vec3 p,
                   glm::vec3& normal, glm::vec2& uv, glm::vec3& dpdu, glm::vec3& dpdv);

} // namespace vkray::cpu
