// sampling.glsl — warps of uniform random numbers u in [0,1)^2 to the
// distributions the distribution ray tracer and the path tracer draw from:
// stratified film positions, reconstruction filters, disks, hemispheres,
// cones, spheres, triangles, and the orthonormal frame that takes a local
// direction (z up) to the world.
//
// Pure functions: no RNG state inside, u comes from lib/rng.glsl at the
// caller's fixed dimension. No rejection loops, so every call does the same
// work and the C++ twin (host/cpu/sampling.cpp, same names, same order of
// operations) draws the same point from the same u up to the rounding of
// sqrt, sin, cos, exp and log. Solid-angle pdfs are per steradian,
// filter pdfs per pixel^2.
#ifndef VKRAY_LIB_SAMPLING_GLSL
#define VKRAY_LIB_SAMPLING_GLSL

#include "lib/constants.glsl"

/// The largest float below 1 (0x1.fffffep-1): keeps a result in [0, 1).
const float SAMPLE_ONE_MINUS_EPSILON = 0.99999994;
/// sqrt(2) and sqrt(2 pi), for the Gaussian.
const float SAMPLE_SQRT2 = 1.41421356237310;
const float SAMPLE_SQRT_TWO_PI = 2.50662827463100;

// ---- Stratification ----------------------------------------------------------

/// The grid (cols, rows) that stratifies `count` samples: rows is the largest
/// divisor of count with rows <= sqrt(count), so a square count gets its
/// sqrt x sqrt grid and a prime one a single row. count 0 counts as 1.
uvec2 stratified_grid(uint count) {
  uint n = max(count, 1u);
  uint rows = max(uint(sqrt(float(n))), 1u);
  // sqrt is not exact in GLSL: correct to floor(sqrt(n)), free of overflow
  while (rows > n / rows) --rows;
  while (rows + 1u <= n / (rows + 1u)) ++rows;
  while (n % rows != 0u) --rows;
  return uvec2(n / rows, rows);
}

/// Jittered stratification (Cook, "Stochastic Sampling in Computer
/// Graphics", ACM TOG 5(1), 1986): sample `index` of `count` lies in stratum
/// (index % cols, index / cols) of stratified_grid(count), at u inside it.
/// index wraps modulo count, so later passes restratify.
vec2 stratified_sample(uint index, uint count, vec2 u) {
  uvec2 grid = stratified_grid(count);
  uint i = index % (grid.x * grid.y);
  vec2 cell = vec2(float(i % grid.x), float(i / grid.x));
  vec2 p = (cell + u) / vec2(grid);
  return min(p, vec2(SAMPLE_ONE_MINUS_EPSILON));
}

/// The centre of sample index's stratum: the regular grid of --aa grid.
vec2 grid_sample(uint index, uint count) {
  return stratified_sample(index, count, vec2(0.5));
}

// ---- Error function ------------------------------------------------------------

/// erf(x) by Abramowitz and Stegun, "Handbook of Mathematical Functions"
/// (1964), 7.1.26: absolute error <= 1.5e-7. Only exp, no table.
float erf_approx(float x) {
  float t = 1.0 / (1.0 + 0.3275911 * abs(x));
  float poly = ((((1.061405429 * t - 1.453152027) * t + 1.421413741) * t - 0.284496736) * t +
                0.254829592) * t;
  float y = 1.0 - poly * exp(-x * x);
  return x < 0.0 ? -y : y;
}

/// erf^-1(x) for x in (-1, 1) by Giles, "Approximating the erfinv function",
/// GPU Computing Gems Jade Edition (2011), single precision: relative error
/// below 4e-7; |x| is clamped to 1 - 2^-24 so that the result stays finite.
float erf_inv(float x) {
  x = clamp(x, -SAMPLE_ONE_MINUS_EPSILON, SAMPLE_ONE_MINUS_EPSILON);
  float w = -log((1.0 - x) * (1.0 + x));
  float p;
  if (w < 5.0) {
    w = w - 2.5;
    p = 2.81022636e-08;
    p = 3.43273939e-07 + p * w;
    p = -3.5233877e-06 + p * w;
    p = -4.39150654e-06 + p * w;
    p = 0.00021858087 + p * w;
    p = -0.00125372503 + p * w;
    p = -0.00417768164 + p * w;
    p = 0.246640727 + p * w;
    p = 1.50140941 + p * w;
  } else {
    w = sqrt(w) - 3.0;
    p = -0.000200214257;
    p = 0.000100950558 + p * w;
    p = 0.00134934322 + p * w;
    p = -0.00367342844 + p * w;
    p = 0.00573950773 + p * w;
    p = -0.0076224613 + p * w;
    p = 0.00943887047 + p * w;
    p = 1.00167406 + p * w;
    p = 2.83297682 + p * w;
  }
  return p * x;
}

// ---- Reconstruction filters ------------------------------------------------------
// Filter importance sampling (Ernst et al., "Filter Importance Sampling",
// RT 2006; pbrt-v4 Filter::Sample): the film offset is drawn with pdf
// proportional to the filter, so every sample weighs the same. Offsets are in
// pixels from the pixel centre, within [-radius, radius]^2.

/// Box filter: uniform over the square of half-width radius.
vec2 sample_box_filter(vec2 u, float radius) {
  return (2.0 * u - 1.0) * radius;
}
/// 1 / (2 radius)^2 inside the square, else 0.
float box_filter_pdf(vec2 p, float radius) {
  if (abs(p.x) > radius || abs(p.y) > radius) return 0.0;
  return 0.25 / (radius * radius);
}

/// Tent (triangle) filter per axis, f(x) = radius - |x|: the inverse of its
/// CDF, (x + r)^2 / (2 r^2) left of 0 and 1 - (r - x)^2 / (2 r^2) right of it.
float sample_tent(float u, float radius) {
  if (u < 0.5) return radius * (sqrt(2.0 * u) - 1.0);
  return radius * (1.0 - sqrt(2.0 - 2.0 * u));
}
/// The tent filter on both axes.
vec2 sample_tent_filter(vec2 u, float radius) {
  return vec2(sample_tent(u.x, radius), sample_tent(u.y, radius));
}
/// max(radius - |x|, 0) / radius^2.
float tent_pdf(float x, float radius) {
  return max(radius - abs(x), 0.0) / (radius * radius);
}
/// tent_pdf(p.x) tent_pdf(p.y).
float tent_filter_pdf(vec2 p, float radius) {
  return tent_pdf(p.x, radius) * tent_pdf(p.y, radius);
}

/// Gaussian of standard deviation sigma truncated to [-radius, radius] per
/// axis, by inversion: x = sigma sqrt(2) erf^-1((2u - 1) erf(radius /
/// (sigma sqrt(2)))). No rejection; clamped to the radius against rounding.
float sample_gaussian(float u, float sigma, float radius) {
  float a = erf_approx(radius / (sigma * SAMPLE_SQRT2));
  float x = sigma * SAMPLE_SQRT2 * erf_inv((2.0 * u - 1.0) * a);
  return clamp(x, -radius, radius);
}
/// The truncated Gaussian on both axes.
vec2 sample_gaussian_filter(vec2 u, float sigma, float radius) {
  return vec2(sample_gaussian(u.x, sigma, radius), sample_gaussian(u.y, sigma, radius));
}
/// The truncated Gaussian's pdf on one axis; 0 beyond the radius.
float gaussian_pdf(float x, float sigma, float radius) {
  if (abs(x) > radius) return 0.0;
  float a = erf_approx(radius / (sigma * SAMPLE_SQRT2));
  float s = x / sigma;
  return exp(-0.5 * s * s) / (sigma * SAMPLE_SQRT_TWO_PI * a);
}
/// gaussian_pdf(p.x) gaussian_pdf(p.y).
float gaussian_filter_pdf(vec2 p, float sigma, float radius) {
  return gaussian_pdf(p.x, sigma, radius) * gaussian_pdf(p.y, sigma, radius);
}

// ---- Disk and directions ------------------------------------------------------------

/// The concentric map of Shirley and Chiu, "A Low Distortion Map Between
/// Disk and Square", JGT 2(3), 1997 (pbrt-v4's form), in polar coordinates
/// (r, theta): concentric squares go to concentric circles. r is exactly
/// 2 u.x - 1 or 2 u.y - 1 (negative r with theta in [-pi/4, pi/4] covers
/// the other half).
vec2 concentric_polar(vec2 u) {
  vec2 o = 2.0 * u - 1.0;
  if (o.x == 0.0 && o.y == 0.0) return vec2(0.0);
  if (abs(o.x) > abs(o.y)) return vec2(o.x, 0.25 * PI * (o.y / o.x));
  return vec2(o.y, 0.5 * PI - 0.25 * PI * (o.x / o.y));
}

/// Uniform point on the unit disk by the concentric map. pdf 1 / pi.
vec2 sample_uniform_disk_concentric(vec2 u) {
  vec2 polar = concentric_polar(u);
  return polar.x * vec2(cos(polar.y), sin(polar.y));
}

/// The unit vector at polar angle theta (from +z) and azimuth phi.
vec3 spherical_direction(float sin_theta, float cos_theta, float phi) {
  return vec3(sin_theta * cos(phi), sin_theta * sin(phi), cos_theta);
}

/// Cosine-weighted direction about +z by Malley's method (Pharr et al.,
/// "Physically Based Rendering", 4th ed., §A.5.3): a concentric disk point
/// lifted to the hemisphere. z = sqrt((1 - r)(1 + r)) from the exact polar
/// radius rather than 1 - x^2 - y^2: no cancellation at the horizon, and the
/// same bits on both sides.
vec3 sample_cosine_hemisphere(vec2 u) {
  vec2 polar = concentric_polar(u);
  float r = polar.x;
  float z = sqrt(max(0.0, (1.0 - r) * (1.0 + r)));
  return vec3(r * cos(polar.y), r * sin(polar.y), z);
}
/// cos(theta) / pi; 0 below the horizon.
float cosine_hemisphere_pdf(float cos_theta) {
  return max(cos_theta, 0.0) / PI;
}

/// e^x - 1 without cancellation near 0: the Taylor series to x^9 (relative
/// error below 6e-10) where |x| < 0.5, else exp(x) - 1. GLSL has no expm1.
float sample_expm1(float x) {
  if (abs(x) >= 0.5) return exp(x) - 1.0;
  float s = 1.0 + 0.111111111 * x;
  s = 1.0 + 0.125 * x * s;
  s = 1.0 + 0.142857143 * x * s;
  s = 1.0 + 0.166666667 * x * s;
  s = 1.0 + 0.2 * x * s;
  s = 1.0 + 0.25 * x * s;
  s = 1.0 + 0.333333333 * x * s;
  s = 1.0 + 0.5 * x * s;
  return x * s;
}

/// ln(u) for u in [0, 1], relatively accurate near 1 where a GPU's log is
/// only absolutely so (Vulkan allows 2^-21 absolute error in [0.5, 2]): the
/// series -(v + v^2/2 + ... + v^8/8) in the exact v = 1 - u where v < 0.125
/// (relative error below 1e-8), else log(u); u = 0 is read as 1e-30.
float sample_log(float u) {
  float v = 1.0 - u;
  if (v >= 0.125) return log(max(u, 1e-30));
  float s = 0.142857143 + 0.125 * v;
  s = 0.166666667 + v * s;
  s = 0.2 + v * s;
  s = 0.25 + v * s;
  s = 0.333333333 + v * s;
  s = 0.5 + v * s;
  s = 1.0 + v * s;
  return -v * s;
}

/// Phong lobe cos^n about +z (Lafortune and Willems, "Using the Modified
/// Phong Reflectance Model for Physically Based Rendering", 1994):
/// cos(theta) = u.x^(1 / (n + 1)), phi = 2 pi u.y. 1 - cos(theta) is taken
/// as -expm1(ln(u.x) / (n + 1)) so that sin(theta) keeps its precision in
/// the narrow lobes of large n (cos rounded to float would quantise theta to
/// steps of 3.5e-4 there, and a GPU's log near 1 is worse).
vec3 sample_power_cosine(vec2 u, float exponent) {
  float one_minus_cos = -sample_expm1(sample_log(u.x) / (exponent + 1.0));
  float cos_theta = 1.0 - one_minus_cos;
  float sin_theta = sqrt(max(0.0, one_minus_cos * (2.0 - one_minus_cos)));
  return spherical_direction(sin_theta, cos_theta, TWO_PI * u.y);
}
/// (n + 1) / (2 pi) cos^n(theta); 0 below the horizon. cos^n is
/// exp(n sample_log(cos)): pow(cos, n) = exp2(n log2(cos)) loses the
/// precision of a lobe's peak on a GPU.
float power_cosine_pdf(float cos_theta, float exponent) {
  if (cos_theta <= 0.0) return 0.0;
  return (exponent + 1.0) / TWO_PI * exp(exponent * sample_log(cos_theta));
}

/// Uniform direction on the unit sphere: z = 1 - 2 u.x (Archimedes' hat-box
/// theorem), phi = 2 pi u.y, sin from (1 - z)(1 + z). pdf 1 / (4 pi).
vec3 sample_uniform_sphere(vec2 u) {
  float z = 1.0 - 2.0 * u.x;
  float r = sqrt(max(0.0, (1.0 - z) * (1.0 + z)));
  return spherical_direction(r, z, TWO_PI * u.y);
}
float uniform_sphere_pdf() {
  return 1.0 / (4.0 * PI);
}

/// Uniform direction in the cone about +z of half-angle acos(cos_theta_max)
/// (pbrt-v4 SampleUniformCone): 1 - cos(theta) = u.x (1 - cos_theta_max), and
/// sin(theta) from (1 - cos)(1 + cos), exact for narrow cones. For a
/// spherical light seen from outside, cos_theta_max = sqrt(1 - (r / d)^2).
vec3 sample_uniform_cone(vec2 u, float cos_theta_max) {
  float one_minus_cos = u.x * (1.0 - cos_theta_max);
  float cos_theta = 1.0 - one_minus_cos;
  float sin_theta = sqrt(max(0.0, one_minus_cos * (2.0 - one_minus_cos)));
  return spherical_direction(sin_theta, cos_theta, TWO_PI * u.y);
}
/// 1 / (2 pi (1 - cos_theta_max)), the cone's solid angle inverted.
float uniform_cone_pdf(float cos_theta_max) {
  return 1.0 / (TWO_PI * (1.0 - cos_theta_max));
}

// ---- Triangle -----------------------------------------------------------------------

/// Uniform barycentrics (b0, b1), b2 = 1 - b0 - b1, by Heitz, "A Low-Distortion
/// Map Between Triangle and Square", 2019 (pbrt-v4 SampleUniformTriangle):
/// only halving and subtraction, so both sides agree bit for bit.
vec2 sample_uniform_triangle(vec2 u) {
  float b0;
  float b1;
  if (u.x < u.y) {
    b0 = u.x / 2.0;
    b1 = u.y - b0;
  } else {
    b1 = u.y / 2.0;
    b0 = u.x - b1;
  }
  return vec2(b0, b1);
}

// ---- Frames -------------------------------------------------------------------------

/// An orthonormal right-handed frame (t, b, n) around the unit n, by Duff et
/// al., "Building an Orthonormal Basis, Revisited", JCGT 6(1), 2017, listing
/// 3; the sign is taken with n.z >= 0 (copysign's twin for n.z = +0, and
/// equally exact for -0), valid at both poles.
void make_frame(vec3 n, out vec3 t, out vec3 b) {
  float s = n.z >= 0.0 ? 1.0 : -1.0;
  float a = -1.0 / (s + n.z);
  float c = n.x * n.y * a;
  t = vec3(1.0 + s * n.x * n.x * a, s * c, -s * n.x);
  b = vec3(c, s + n.y * n.y * a, -n.y);
}

/// A direction in the local frame of n (z along n) to world space.
vec3 to_world(vec3 local, vec3 n) {
  vec3 t;
  vec3 b;
  make_frame(n, t, b);
  return local.x * t + local.y * b + local.z * n;
}

// ---- Lens ---------------------------------------------------------------------------

/// A point on a thin lens of the given radius, in the lens plane (camera
/// x, y), by the concentric map (Shirley and Chiu 1997; pbrt-v4
/// PerspectiveCamera). aperture_radius = focal length / (2 f-number).
vec2 sample_thin_lens(vec2 u, float aperture_radius) {
  return aperture_radius * sample_uniform_disk_concentric(u);
}

#endif
