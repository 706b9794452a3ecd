// shape_surface.cpp — see shape_surface.h; the order of operations follows
// shaders/lib/shape_surface.glsl line by line.
#include "cpu/shape_surface.h"

#include <algorithm>
#include <cmath>

#include "core/constants.h"
#include "cpu/intersect.h"
#include "shared/scene_layout.h"

namespace vkray::cpu {

namespace {
glm::vec2 xz(glm::vec3 p) { return {p.x, p.z}; }
} // namespace

// ---- Helpers ---------------------------------------------------------------------

float shape_angle_y(glm::vec3 p) {
  if (p.x == 0 && p.z == 0) return 0;
  float phi = std::atan2(-p.z, p.x);
  return phi < 0 ? phi + two_pi : phi;
}

glm::vec2 shape_radial(glm::vec3 p) {
  float r = glm::length(xz(p));
  return r > 0 ? xz(p) / r : glm::vec2(1, 0);
}

void shape_surface_disk(glm::vec3 p, float radius, float inner, float facing, glm::vec3& normal,
                        glm::vec2& uv, glm::vec3& dpdu, glm::vec3& dpdv) {
  normal = glm::vec3(0, facing, 0);
  float span = radius - inner;
  float v = span > 0 ? (glm::length(xz(p)) - inner) / span : 0;
  uv = glm::vec2(shape_angle_y(p) / two_pi, v);
  glm::vec2 radial = shape_radial(p);
  dpdu = two_pi * glm::vec3(p.z, 0, -p.x);
  dpdv = span * glm::vec3(radial.x, 0, radial.y);
}

void shape_surface_disk(glm::vec3 p, float radius, float inner, float facing, glm::vec3& normal,
                        glm::vec2& uv) {
  glm::vec3 dpdu, dpdv;
  shape_surface_disk(p, radius, inner, facing, normal, uv, dpdu, dpdv);
}

void shape_surface_cone(glm::vec3 p, float r0, float height, float r1, bool capped,
                        glm::vec3& normal, glm::vec2& uv, glm::vec3& dpdu, glm::vec3& dpdv) {
  float k = (r1 - r0) / height; // d radius / dy
  float d_side = std::abs(glm::length(xz(p)) - (r0 + k * p.y)) / std::sqrt(1 + k * k);
  float d_bottom = capped && r0 > 0 ? std::abs(p.y) : float_max;
  float d_top = capped && r1 > 0 ? std::abs(p.y - height) : float_max;
  if (d_bottom < d_side && d_bottom <= d_top) {
    shape_surface_disk(p, r0, 0, -1, normal, uv, dpdu, dpdv);
  } else if (d_top < d_side) {
    shape_surface_disk(p, r1, 0, 1, normal, uv, dpdu, dpdv);
  } else {
    // the gradient of x^2 + z^2 - (r0 + k y)^2, over 2 radius(y)
    glm::vec2 radial = shape_radial(p);
    normal = glm::normalize(glm::vec3(radial.x, -k, radial.y));
    uv = glm::vec2(shape_angle_y(p) / two_pi, p.y / height);
    dpdu = two_pi * glm::vec3(p.z, 0, -p.x);
    dpdv = height * glm::vec3(k * radial.x, 1, k * radial.y);
  }
}

void shape_surface_cone(glm::vec3 p, float r0, float height, float r1, bool capped,
                        glm::vec3& normal, glm::vec2& uv) {
  glm::vec3 dpdu, dpdv;
  shape_surface_cone(p, r0, height, r1, capped, normal, uv, dpdu, dpdv);
}

// ---- Every shape -------------------------------------------------------------------

void shape_surface(uint32_t type, glm::vec4 p0, glm::vec4 p1, glm::vec4 p2, glm::vec3 p,
                   glm::vec3& normal, glm::vec2& uv, glm::vec3& dpdu, glm::vec3& dpdv) {
  normal = glm::vec3(0, 1, 0);
  uv = glm::vec2(0);
  dpdu = glm::vec3(0);
  dpdv = glm::vec3(0);
  if (type == SHAPE_SPHERE) {
    normal = glm::normalize(p - glm::vec3(p0));
    uv = glm::vec2(shape_angle_y(normal) / two_pi,
                   std::acos(std::clamp(-normal.y, -1.0f, 1.0f)) / pi);
    // p = c + r (sin t cos phi, -cos t, -sin t sin phi), u = phi / 2 pi, v = t / pi
    glm::vec3 q = p - glm::vec3(p0);
    glm::vec2 radial = shape_radial(q);
    dpdu = two_pi * glm::vec3(q.z, 0, -q.x);
    dpdv = pi * glm::vec3(-q.y * radial.x, glm::length(xz(q)), -q.y * radial.y);
  } else if (type == SHAPE_BOX) {
    normal = box_normal(glm::vec3(p0), glm::vec3(p1), p);
    glm::vec3 e = glm::max(glm::vec3(p1) - glm::vec3(p0), glm::vec3(1e-30f));
    glm::vec3 l = (p - glm::vec3(p0)) / e;
    if (normal.x != 0) {
      uv = glm::vec2(normal.x > 0 ? 1 - l.z : l.z, l.y);
      dpdu = glm::vec3(0, 0, normal.x > 0 ? -e.z : e.z);
      dpdv = glm::vec3(0, e.y, 0);
    } else if (normal.y != 0) {
      uv = glm::vec2(l.x, normal.y > 0 ? 1 - l.z : l.z);
      dpdu = glm::vec3(e.x, 0, 0);
      dpdv = glm::vec3(0, 0, normal.y > 0 ? -e.z : e.z);
    } else {
      uv = glm::vec2(normal.z >= 0 ? l.x : 1 - l.x, l.y);
      dpdu = glm::vec3(normal.z >= 0 ? e.x : -e.x, 0, 0);
      dpdv = glm::vec3(0, e.y, 0);
    }
  } else if (type == SHAPE_QUAD) {
    glm::vec3 n = glm::cross(glm::vec3(p1), glm::vec3(p2));
    normal = glm::normalize(n);
    glm::vec3 q = p - glm::vec3(p0);
    glm::vec3 w = n / glm::dot(n, n);
    uv = glm::vec2(glm::dot(w, glm::cross(q, glm::vec3(p2))),
                   glm::dot(w, glm::cross(glm::vec3(p1), q)));
    dpdu = glm::vec3(p1);
    dpdv = glm::vec3(p2);
  } else if (type == SHAPE_DISK) {
    shape_surface_disk(p, p0.x, p0.y, 1, normal, uv, dpdu, dpdv);
  } else if (type == SHAPE_CYLINDER) {
    shape_surface_cone(p, p0.x, p0.y, p0.x, p0.z != 0, normal, uv, dpdu, dpdv);
  } else if (type == SHAPE_CONE) {
    shape_surface_cone(p, p0.x, p0.y, p0.z, p0.w != 0, normal, uv, dpdu, dpdv);
  } else if (type == SHAPE_TORUS) {
    glm::vec2 radial = shape_radial(p);
    glm::vec2 tube(glm::length(xz(p)) - p0.x, p.y); // from the tube's centre circle
    normal = glm::normalize(glm::vec3(tube.x * radial.x, tube.y, tube.x * radial.y));
    float theta = tube.x == 0 && tube.y == 0 ? 0 : std::atan2(tube.y, tube.x);
    if (theta < 0) theta += two_pi;
    uv = glm::vec2(shape_angle_y(p) / two_pi, theta / two_pi);
    dpdu = two_pi * glm::vec3(p.z, 0, -p.x);
    dpdv = two_pi * glm::vec3(-p.y * radial.x, tube.x, -p.y * radial.y);
  } else if (type == SHAPE_PLANE) {
    normal = glm::vec3(p1);
    glm::vec3 bitangent = glm::cross(glm::vec3(p1), glm::vec3(p2));
    glm::vec3 q = p - glm::vec3(p0);
    uv = glm::vec2(glm::dot(q, glm::vec3(p2)), glm::dot(q, bitangent));
    dpdu = glm::vec3(p2);
    dpdv = bitangent;
  }
}

void shape_surface(uint32_t type, glm::vec4 p0, glm::vec4 p1, glm::vec4 p2, glm::vec3 p,
                   glm::vec3& normal, glm::vec2& uv) {
  glm::vec3 dpdu, dpdv;
  shape_surface(type, p0, p1, p2, p, normal, uv, dpdu, dpdv);
}

} // namespace vkray::cpu
