// sampling.h — C++ twin of shaders/lib/sampling.glsl: warps of uniform random
// numbers u in [0,1)^2 to stratified film positions, reconstruction filters,
// disks, hemispheres, cones, spheres and triangles, and the orthonormal frame
// of a normal.
//
// Pure functions, no RNG state, no rejection loops; the same names, argument
// order and order of operations as the GLSL, so both sides draw the same
// point from the same u up to the rounding of sqrt, sin, cos, exp and
// log (tests/gpu/sampling_test.cpp measures it). Solid-angle pdfs are per
// steradian, filter pdfs per pixel^2. Papers: see each declaration.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

namespace vkray::cpu {

/// The largest float below 1 (0x1.fffffep-1): keeps a result in [0, 1).
inline constexpr float sample_one_minus_epsilon = 0x1.fffffep-1f;

// ---- Stratification ----------------------------------------------------------

/// The grid (cols, rows) that stratifies `count` samples: rows is the largest
/// divisor of count with rows <= sqrt(count), so a square count gets its
/// sqrt x sqrt grid and a prime one a single row. count 0 counts as 1.
glm::uvec2 stratified_grid(uint32_t count);

/// Jittered stratification (Cook, ACM TOG 5(1), 1986): sample `index` of
/// `count` lies in stratum (index % cols, index / cols) of
/// stratified_grid(count), at u inside it; index wraps modulo count.
glm::vec2 stratified_sample(uint32_t index, uint32_t count, glm::vec2 u);

/// The centre of sample index's stratum: the regular grid of --aa grid.
glm::vec2 grid_sample(uint32_t index, uint32_t count);

// ---- Error function ------------------------------------------------------------

/// erf(x) by Abramowitz and Stegun (1964) 7.1.26: absolute error <= 1.5e-7.
float erf_approx(float x);

/// erf^-1(x) by Giles, "Approximating the erfinv function" (2011), single
/// precision; |x| is clamped to 1 - 2^-24 so that the result stays finite.
float erf_inv(float x);

// ---- Reconstruction filters ------------------------------------------------------
// Filter importance sampling (Ernst et al., RT 2006; pbrt-v4 Filter::Sample):
// offsets in pixels from the pixel centre, drawn with pdf proportional to the
// filter, within [-radius, radius]^2.

/// Box filter: uniform over the square of half-width radius.
glm::vec2 sample_box_filter(glm::vec2 u, float radius);
/// 1 / (2 radius)^2 inside the square, else 0.
float box_filter_pdf(glm::vec2 p, float radius);

/// Tent filter radius - |x| on one axis, by the inverse of its CDF.
float sample_tent(float u, float radius);
/// Tent filter on both axes.
glm::vec2 sample_tent_filter(glm::vec2 u, float radius);
/// max(radius - |x|, 0) / radius^2.
float tent_pdf(float x, float radius);
/// tent_pdf(p.x) tent_pdf(p.y).
float tent_filter_pdf(glm::vec2 p, float radius);

/// Gaussian of standard deviation sigma truncated to [-radius, radius] on one
/// axis, by inversion: sigma sqrt(2) erf^-1((2u - 1) erf(radius / (sigma sqrt(2)))).
float sample_gaussian(float u, float sigma, float radius);
/// Truncated Gaussian on both axes.
glm::vec2 sample_gaussian_filter(glm::vec2 u, float sigma, float radius);
/// The truncated Gaussian's pdf on one axis; 0 beyond the radius.
float gaussian_pdf(float x, float sigma, float radius);
/// gaussian_pdf(p.x) gaussian_pdf(p.y).
float gaussian_filter_pdf(glm::vec2 p, float sigma, float radius);

// ---- Disk and directions ------------------------------------------------------------

/// The concentric map (Shirley and Chiu, "A Low Distortion Map Between Disk
/// and Square", JGT 2(3), 1997) in polar coordinates (r, theta); r is exactly
/// 2 u.x - 1 or 2 u.y - 1, negative r covering the other half.
glm::vec2 concentric_polar(glm::vec2 u);

/// Uniform point on the unit disk by the concentric map. pdf 1 / pi.
glm::vec2 sample_uniform_disk_concentric(glm::vec2 u);

/// The unit vector at polar angle theta (from +z) and azimuth phi.
glm::vec3 spherical_direction(float sin_theta, float cos_theta, float phi);

/// Cosine-weighted direction about +z by Malley's method (pbrt 4th ed.
/// §A.5.3), z = sqrt((1 - r)(1 + r)) from the exact polar radius.
glm::vec3 sample_cosine_hemisphere(glm::vec2 u);
/// cos(theta) / pi; 0 below the horizon.
float cosine_hemisphere_pdf(float cos_theta);

/// e^x - 1 without cancellation near 0 (Taylor series to x^9 where |x| < 0.5).
float sample_expm1(float x);
/// ln(u) for u in [0, 1], relatively accurate near 1 (a series in v = 1 - u
/// where v < 0.125, else log(u); u = 0 is read as 1e-30).
float sample_log(float u);

/// Phong lobe cos^n about +z (Lafortune and Willems 1994):
/// cos(theta) = u.x^(1 / (n + 1)), phi = 2 pi u.y, with 1 - cos(theta) =
/// -expm1(ln(u.x) / (n + 1)) so that narrow lobes keep sin(theta) precise.
glm::vec3 sample_power_cosine(glm::vec2 u, float exponent);
/// (n + 1) / (2 pi) cos^n(theta), cos^n as exp(n sample_log(cos)); 0 below
/// the horizon.
float power_cosine_pdf(float cos_theta, float exponent);

/// Uniform direction on the unit sphere (z = 1 - 2 u.x, phi = 2 pi u.y,
/// sin from (1 - z)(1 + z)).
glm::vec3 sample_uniform_sphere(glm::vec2 u);
/// 1 / (4 pi).
float uniform_sphere_pdf();

/// Uniform direction in the cone about +z of half-angle acos(cos_theta_max)
/// (pbrt-v4 SampleUniformCone, with sin from (1 - cos)(1 + cos)).
glm::vec3 sample_uniform_cone(glm::vec2 u, float cos_theta_max);
/// 1 / (2 pi (1 - cos_theta_max)).
float uniform_cone_pdf(float cos_theta_max);

// ---- Triangle -----------------------------------------------------------------------

/// Uniform barycentrics (b0, b1), b2 = 1 - b0 - b1 (Heitz, "A Low-Distortion
/// Map Between Triangle and Square", 2019): exact in float on both sides.
glm::vec2 sample_uniform_triangle(glm::vec2 u);

// ---- Frames -------------------------------------------------------------------------

/// An orthonormal right-handed frame (t, b, n) around the unit n (Duff et al.,
/// "Building an Orthonormal Basis, Revisited", JCGT 6(1), 2017), valid at
/// both poles; the sign is n.z >= 0 ? 1 : -1, as in the GLSL.
void make_frame(glm::vec3 n, glm::vec3& t, glm::vec3& b);

/// A direction in the local frame of n (z along n) to world space.
glm::vec3 to_world(glm::vec3 local, glm::vec3 n);

// ---- Lens ---------------------------------------------------------------------------

/// A point on a thin lens of the given radius in the lens plane (camera x, y),
/// by the concentric map.
glm::vec2 sample_thin_lens(glm::vec2 u, float aperture_radius);

} // namespace vkray::cpu
