// intersect_torus.h — C++ twin of shaders/lib/intersect_torus.glsl: ray
// intersection with the torus (sqrt(x^2 + z^2) - R)^2 + y^2 = r^2 around the
// y axis, R > r > 0, parameters (R, r) as packed in ShapeData.p0.
//
// The method (root isolation by the derivatives, bracketed Newton on the
// quartic (Cychosz, Graphics Gems II (1991); Numerical Recipes §9.4), then
// Newton on the exact distance) is described in the GLSL file; this twin
// follows it line by line.
#pragma once

#include "core/ray.h"

namespace vkray::cpu {

/// Most Newton-or-bisection steps per bracketed root (GLSL TORUS_ROOT_STEPS).
inline constexpr int torus_root_steps = 32;

/// The polynomial lead x^4 + c.w x^3 + c.z x^2 + c.y x + c.x, by Horner's rule.
float torus_poly(float lead, glm::vec4 c, float x);

/// The root in [lo, hi] of a polynomial (as torus_poly) that is monotone there
/// and changes sign, lo_negative being whether it is < 0 at lo: Newton steps
/// kept inside the bracket, else bisection (Numerical Recipes §9.4, rtsafe);
/// stops when a step moves less than `tolerance`.
float torus_root(float lead, glm::vec4 c, float lo, float hi, bool lo_negative, float tolerance);

/// Polishes a root x of the quartic by Newton steps on the signed distance to
/// the torus along the ray o + x d, kept within [lo, hi] and while the
/// distance shrinks: near the surface it rounds far better than the quartic.
float torus_polish(float major, float minor, glm::vec3 o, glm::vec3 d, float x, float lo, float hi);

/// Torus around the y axis in the xz plane, torus = (major radius R, minor
/// radius r), R > r > 0; rays in object space with a unit direction. True when
/// the ray hits at t_min < t < t_max, writing the nearest such t. No speckles:
/// only rays grazing the surface can err.
bool intersect_torus(const Ray& ray, glm::vec4 torus, float t_min, float t_max, float& t);

} // namespace vkray::cpu
