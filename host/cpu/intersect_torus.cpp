// intersect_torus.cpp — see intersect_torus.h; the order of operations
// follows shaders/lib/intersect_torus.glsl line by line.
#include "cpu/intersect_torus.h"

#include <algorithm>
#include <cmath>

#include "core/constants.h"

namespace vkray::cpu {

float torus_poly(float lead, glm::vec4 c, float x) {
  return (((lead * x + c.w) * x + c.z) * x + c.y) * x + c.x;
}

float torus_root(float lead, glm::vec4 c, float lo, float hi, bool lo_negative, float tolerance) {
  glm::vec4 dc(c.y, 2.0f * c.z, 3.0f * c.w, 4.0f * lead); // the derivative
  float x = 0.5f * (lo + hi);
  for (int i = 0; i < torus_root_steps; ++i) {
    float f = torus_poly(lead, c, x);
    if (f == 0) return x;
    if ((f < 0) == lo_negative)
      lo = x;
    else
      hi = x;
    float df = torus_poly(0, dc, x);
    float next = df != 0 ? x - f / df : lo;
    if (!(next > lo && next < hi)) next = 0.5f * (lo + hi);
    float moved = std::abs(next - x);
    x = next;
    if (moved <= tolerance) break;
  }
  return x;
}

float torus_polish(float major, float minor, glm::vec3 o, glm::vec3 d, float x, float lo,
                   float hi) {
  float best = x;
  float best_dist = float_max;
  for (int i = 0; i < 3; ++i) {
    glm::vec3 p = o + x * d;
    float rho = glm::length(glm::vec2(p.x, p.z));
    glm::vec2 q(rho - major, p.y); // from the tube's centre circle
    float len = glm::length(q);
    float dist = len - minor;
    if (!(std::abs(dist) < best_dist)) break;
    best = x;
    best_dist = std::abs(dist);
    if (i == 2 || !(rho > 0 && len > 0)) break;
    float slope = (q.x * (p.x * d.x + p.z * d.z) / rho + q.y * d.y) / len; // d dist / dx
    if (slope == 0) break;
    float next = x - dist / slope;
    if (!(next >= lo && next <= hi)) break;
    x = next;
  }
  return best;
}

bool intersect_torus(const Ray& ray, glm::vec4 torus, float t_min, float t_max, float& t) {
  t = 0;
  float major = torus.x;
  float minor = torus.y;
  // clip to the bounding sphere, from the ray's point o nearest the centre
  glm::vec3 d = ray.direction;
  float t_shift = -glm::dot(ray.origin, d);
  glm::vec3 o = ray_at(ray, t_shift);
  float bound = major + 1.1f * minor; // padded: the quartic is clearly > 0 at the ends
  float h2 = glm::dot(o, o);
  if (h2 >= bound * bound) return false;
  float half_chord = std::sqrt(bound * bound - h2);
  float lo = std::max(-half_chord, t_min - t_shift);
  float hi = std::min(half_chord, t_max - t_shift);
  if (!(lo < hi)) return false;
  // the quartic x^4 + p x^2 + q x + s in x = t - t_shift, as (s, q, p, 0)
  float k = h2 + major * major - minor * minor;
  float m = 4.0f * major * major;
  float a2 = d.x * d.x + d.z * d.z;
  float b2 = o.x * d.x + o.z * d.z;
  float c2 = o.x * o.x + o.z * o.z;
  glm::vec4 quartic(k * k - m * c2, -2.0f * m * b2, 2.0f * k - m * a2, 0);
  glm::vec4 derivative(quartic.y, 2.0f * quartic.z, 0, 4); // lead 0: a cubic
  float tolerance = 1e-7f * bound;
  // pieces where the derivative is monotone: split at the roots of 12 x^2 + 2 p
  float e = quartic.z < 0 ? std::sqrt(-quartic.z / 6.0f) : 0;
  float split[4] = {lo, std::clamp(-e, lo, hi), std::clamp(e, lo, hi), hi};
  // walk the pieces where the quartic is monotone, from [x0, the next critical point]
  float x0 = lo;
  float f0 = torus_poly(1, quartic, x0);
  float g0 = torus_poly(0, derivative, split[0]);
  for (int i = 0; i < 4; ++i) {
    float x1 = hi;
    if (i < 3) {
      // the critical point in derivative piece i, if any
      if (!(split[i] < split[i + 1])) continue;
      float g1 = torus_poly(0, derivative, split[i + 1]);
      bool g_lo_negative = g0 < 0;
      g0 = g1;
      if (g_lo_negative == (g1 < 0)) continue;
      x1 = torus_root(0, derivative, split[i], split[i + 1], g_lo_negative, tolerance);
    }
    float f1 = torus_poly(1, quartic, x1);
    if ((f0 < 0) != (f1 < 0)) {
      float x = torus_root(1, quartic, x0, x1, f0 < 0, tolerance);
      x = torus_polish(major, minor, o, d, x, x0, x1);
      float t_hit = t_shift + x;
      if (t_hit > t_min && t_hit < t_max) {
        t = t_hit;
        return true;
      }
    }
    x0 = x1;
    f0 = f1;
  }
  return false;
}

} // namespace vkray::cpu
