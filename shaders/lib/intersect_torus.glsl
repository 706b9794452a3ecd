// intersect_torus.glsl — ray intersection with the torus around the y axis,
// (sqrt(x^2 + z^2) - R)^2 + y^2 = r^2 with R > r > 0, torus = (R, r) as packed
// in ShapeData.p0 (shaders/shared/scene_layout.h SHAPE_TORUS).
//
// Method. Substituting the ray into the implicit form squared,
//   (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2) = 0,
// gives a quartic in t (coefficients as in Cychosz, "Intersecting a Ray with
// an Elliptical Torus", Graphics Gems II (1991) 251-256, who also clips to a
// bounding sphere first). Closed-form quartic solvers (Ferrari's, or Inigo
// Quilez's resolvent cubic) lose or invent roots in float where the root count
// changes, which shows as speckles; here the roots are isolated, then
// polished, which can only err on rays that graze the surface:
//   1. the ray is clipped to (t_min, t_max) and to the bounding sphere
//      |p| <= R + 1.1 r (padded by r / 10: the outer equator touches R + r,
//      and the quartic must stand clear of its rounding error at the ends);
//      the quartic is written in x = t - t_shift from the ray's point o
//      nearest the centre, so that its coefficients are of the torus's size
//      whatever the ray's origin (as Haines et al., Ray Tracing Gems (2019)
//      ch. 7, do for the sphere); as o . d = 0 it is depressed:
//      x^4 + p x^2 + q x + s;
//   2. its second derivative 12 x^2 + 2 p has the roots +-sqrt(-p / 6), which
//      split the interval into pieces where the first derivative is
//      monotone; each piece holds at most one critical point of the quartic,
//      found where the derivative changes sign;
//   3. the critical points split the interval into pieces where the quartic
//      is monotone (Rolle's theorem), each holding at most one root, which
//      exists where the quartic changes sign; the first such piece holds the
//      nearest hit.
// Each root (of the derivative in 2, of the quartic in 3) is found by Newton
// steps kept inside its bracket, bisecting when a step would leave it
// (Press et al., "Numerical Recipes", 3rd ed. (2007), §9.4, rtsafe); the hit
// is then polished by Newton steps on the exact distance to the torus, which
// rounds far better than the quartic near the surface (torus_polish).
// Cost: at most 3 + 4 bracketed solves (usually 1 to 3) of at most
// TORUS_ROOT_STEPS steps each, then at most 3 distance evaluations.
// Measured (tests/cpu/intersect_torus_test.cpp, NoSpeckles): against a
// double-precision reference, hit/miss and t (1e-3) agree on every one of
// 1.3 M view rays of the torus (1, 0.25) and on >= 99.86% of rays skimming
// the surface within 1% of r, the rest all within 1e-5 (R + r) of a silhouette.
//
// Rays arrive in object space with a unit direction; true when the ray hits
// at t_min < t < t_max, writing the nearest such t. Normal and UV:
// shaders/lib/shape_surface.glsl. C++ twin: host/cpu/intersect_torus.cpp
// (same names, same order of operations).
#ifndef VKRAY_LIB_INTERSECT_TORUS_GLSL
#define VKRAY_LIB_INTERSECT_TORUS_GLSL

#include "lib/constants.glsl"
#include "lib/ray.glsl"

/// Most Newton-or-bisection steps per bracketed root: bisection alone takes
/// 2 (R + r) to 1e-7 (R + r) in 25; Newton usually stops after 4 to 8.
const int TORUS_ROOT_STEPS = 32;

/// The polynomial lead x^4 + c.w x^3 + c.z x^2 + c.y x + c.x, by Horner's rule.
float torus_poly(float lead, vec4 c, float x) {
  return (((lead * x + c.w) * x + c.z) * x + c.y) * x + c.x;
}

/// The root in [lo, hi] of a polynomial (as torus_poly) that is monotone there
/// and changes sign, lo_negative being whether it is < 0 at lo: Newton steps
/// kept inside the bracket, else bisection (Numerical Recipes §9.4, rtsafe);
/// stops when a step moves less than `tolerance`.
float torus_root(float lead, vec4 c, float lo, float hi, bool lo_negative, float tolerance) {
  vec4 dc = vec4(c.y, 2.0 * c.z, 3.0 * c.w, 4.0 * lead);  // the derivative
  float x = 0.5 * (lo + hi);
  for (int i = 0; i < TORUS_ROOT_STEPS; ++i) {
    float f = torus_poly(lead, c, x);
    if (f == 0.0) return x;
    if ((f < 0.0) == lo_negative)
      lo = x;
    else
      hi = x;
    float df = torus_poly(0.0, dc, x);
    float next = df != 0.0 ? x - f / df : lo;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    float moved = abs(next - x);
    x = next;
    if (moved <= tolerance) break;
  }
  return x;
}

/// Polishes a root x of the quartic by Newton steps on the signed distance to
/// the torus along the ray, length(vec2(|p.xz| - R, p.y)) - r at p = o + x d,
/// kept within the root's bracket [lo, hi] and while the distance shrinks.
/// Near the surface the distance rounds to about an ulp of the torus's size,
/// where the quartic's terms, of size (R + r)^4 against a slope of about
/// 8 R^2 r, round some (R + r)^2 / r times worse: this keeps thin tori and
/// rays leaving the tube at a shallow angle accurate.
float torus_polish(float major, float minor, vec3 o, vec3 d, float x, float lo, float hi) {
  float best = x;
  float best_dist = FLOAT_MAX;
  for (int i = 0; i < 3; ++i) {
    vec3 p = o + x * d;
    float rho = length(p.xz);
    vec2 q = vec2(rho - major, p.y);  // from the tube's centre circle
    float len = length(q);
    float dist = len - minor;
    if (!(abs(dist) < best_dist)) break;
    best = x;
    best_dist = abs(dist);
    if (i == 2 || !(rho > 0.0 && len > 0.0)) break;
    float slope = (q.x * dot(p.xz, d.xz) / rho + q.y * d.y) / len;  // d dist / dx
    if (slope == 0.0) break;
    float next = x - dist / slope;
    if (!(next >= lo && next <= hi)) break;
    x = next;
  }
  return best;
}

/// Torus around the y axis in the xz plane, torus = (major radius R, minor
/// radius r), R > r > 0. Root isolation by the derivatives, then bracketed
/// Newton (see the file comment): no speckles, errs only on grazing rays.
bool intersect_torus(Ray ray, vec4 torus, float t_min, float t_max, out float t) {
  t = 0.0;
  float major = torus.x;
  float minor = torus.y;
  // clip to the bounding sphere, from the ray's point o nearest the centre
  vec3 d = ray.direction;
  float t_shift = -dot(ray.origin, d);
  vec3 o = ray_at(ray, t_shift);
  float bound = major + 1.1 * minor;  // padded: the quartic is clearly > 0 at the ends
  float h2 = dot(o, o);
  if (h2 >= bound * bound) return false;
  float half_chord = sqrt(bound * bound - h2);
  float lo = max(-half_chord, t_min - t_shift);
  float hi = min(half_chord, t_max - t_shift);
  if (!(lo < hi)) return false;
  // the quartic x^4 + p x^2 + q x + s in x = t - t_shift, as (s, q, p, 0)
  float k = h2 + major * major - minor * minor;
  float m = 4.0 * major * major;
  float a2 = d.x * d.x + d.z * d.z;
  float b2 = o.x * d.x + o.z * d.z;
  float c2 = o.x * o.x + o.z * o.z;
  vec4 quartic = vec4(k * k - m * c2, -2.0 * m * b2, 2.0 * k - m * a2, 0.0);
  vec4 derivative = vec4(quartic.y, 2.0 * quartic.z, 0.0, 4.0);  // lead 0: a cubic
  float tolerance = 1e-7 * bound;
  // pieces where the derivative is monotone: split at the roots of 12 x^2 + 2 p
  float e = quartic.z < 0.0 ? sqrt(-quartic.z / 6.0) : 0.0;
  float split[4] = float[4](lo, clamp(-e, lo, hi), clamp(e, lo, hi), hi);
  // walk the pieces where the quartic is monotone, from [x0, the next critical point]
  float x0 = lo;
  float f0 = torus_poly(1.0, quartic, x0);
  float g0 = torus_poly(0.0, derivative, split[0]);
  for (int i = 0; i < 4; ++i) {
    float x1 = hi;
    if (i < 3) {
      // the critical point in derivative piece i, if any
      if (!(split[i] < split[i + 1])) continue;
      float g1 = torus_poly(0.0, derivative, split[i + 1]);
      bool g_lo_negative = g0 < 0.0;
      g0 = g1;
      if (g_lo_negative == (g1 < 0.0)) continue;
      x1 = torus_root(0.0, derivative, split[i], split[i + 1], g_lo_negative, tolerance);
    }
    float f1 = torus_poly(1.0, quartic, x1);
    if ((f0 < 0.0) != (f1 < 0.0)) {
      float x = torus_root(1.0, quartic, x0, x1, f0 < 0.0, tolerance);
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

#endif
