// environment.glsl — importance sampling of the environment: a direction drawn
// with pdf proportional to the luminance of a latitude-longitude map (or of a
// constant or gradient sky, seen as a map), and the pdf of any direction. The
// distribution is built on the host (host/render/environment.h) and laid out
// in shaders/shared/environment_layout.h; the buffer is declared in
// shaders/lib/environment_bindings.glsl (a kernel may #define
// ENV_DISTRIBUTION_BINDING first). C++ twin: host/cpu/environment.cpp (same
// names, same order of operations).
//
// Piecewise-constant 2D distribution (pbrt-v3 Distribution2D, pbrt-v4
// PiecewiseConstant2D; Pharr, Jakob and Humphreys, "Physically Based
// Rendering", 3rd ed. §13.6.7): a row by the marginal CDF (u.y), a column by
// that row's conditional CDF (u.x), each inverted by a binary search of
// ENVIRONMENT_SEARCH_STEPS steps whatever the map's size. Inside the cell the
// direction is uniform in (phi, z = d.y), so uniform in solid angle, and the
// pdf per steradian is the cell's stored value: the same number in
// sample_environment and environment_pdf.
//
// Directions follow background.glsl's BACKGROUND_LATLONG: u = 0.5 +
// atan(d.x, -d.z) / 2 pi, v = 0.5 + asin(d.y) / pi. Cells are texels under
// NEAREST filtering: the radiance of a sample is texel_fetch(texture, cell),
// which is sample_image(texture, uv) with FILTER_NEAREST (uv lies in the cell
// up to rounding at its edges; the cell is authoritative). atan and asin are
// the polynomials of lib/fast_math.glsl (lavapipe's are good to about 1e-4),
// which the C++ twin shares (host/cpu/fast_math.h).
#ifndef VKRAY_LIB_ENVIRONMENT_GLSL
#define VKRAY_LIB_ENVIRONMENT_GLSL

#include "lib/constants.glsl"
#include "lib/environment_bindings.glsl"
#include "lib/fast_math.glsl"
#include "lib/sampling.glsl"
#include "shared/environment_layout.h"

/// A direction drawn from the environment's distribution.
struct EnvironmentSample {
  vec3 direction; ///< world space, unit
  float pdf;      ///< per steradian
  vec2 uv;        ///< lat-long uv of the direction
  uvec2 cell;     ///< (column, row) = the texel whose radiance it carries
};

// ---- Accessor ------------------------------------------------------------------

/// env_cdf[i]: CDFs, row bounds and cell pdfs (environment_layout.h).
float environment_cdf(uint i) { return env_cdf[i]; }

// ---- Angles --------------------------------------------------------------------

/// The lat-long u of unit direction d, in [0, 1]; 0.5 straight up and down.
float environment_u(vec3 d) {
  precise float u = 0.5 + fast_atan2(d.x, -d.z) / TWO_PI;
  return clamp(u, 0.0, 1.0);
}

/// The unit direction at lat-long u and height z = d.y: phi = 2 pi (u - 0.5),
/// d = (r sin phi, z, -r cos phi) with r = sqrt((1 - z)(1 + z)).
vec3 environment_direction(float u, float z) {
  precise float phi = TWO_PI * (u - 0.5);
  precise float r = sqrt(max(0.0, (1.0 - z) * (1.0 + z)));
  return vec3(r * sin(phi), z, -r * cos(phi));
}

// ---- CDF inversion -------------------------------------------------------------

/// The largest i in [0, n) with env_cdf[offset + i] <= x, for a
/// non-decreasing run that starts at most at x; ENVIRONMENT_SEARCH_STEPS
/// halvings, enough for n <= ENVIRONMENT_MAX_CELLS. Equal entries (cells of
/// probability 0) are skipped: the last of them is taken, whose successor is
/// above x. 0 for a NaN x.
uint environment_search(uint offset, uint n, float x) {
  uint lo = 0u;
  uint size = n;
  for (uint step = 0u; step < ENVIRONMENT_SEARCH_STEPS; ++step) {
    uint left = size >> 1u;
    uint mid = lo + left;
    if (environment_cdf(offset + mid) <= x) {
      lo = mid;
      size -= left;
    } else {
      size = left;
    }
  }
  return lo;
}

// ---- Sampling ------------------------------------------------------------------

/// A direction with pdf proportional to the weighted luminance of its cell,
/// from u in [0, 1)^2 (u.y picks the row, u.x the column).
EnvironmentSample sample_environment(vec2 u) {
  uint w = environment.columns;
  uint h = environment.rows;
  vec2 s = min(u, vec2(SAMPLE_ONE_MINUS_EPSILON));
  // row by the marginal CDF, and where in it
  uint mo = environment.marginal_offset;
  uint j = environment_search(mo, h, s.y);
  float m0 = environment_cdf(mo + j);
  float m1 = environment_cdf(mo + j + 1u);
  precise float fy = (s.y - m0) / (m1 - m0);
  // column by the row's conditional CDF
  uint co = environment.conditional_offset + j * (w + 1u);
  uint i = environment_search(co, w, s.x);
  float c0 = environment_cdf(co + i);
  float c1 = environment_cdf(co + i + 1u);
  precise float fx = (s.x - c0) / (c1 - c0);
  // uniform in solid angle inside the cell: z linear between the row bounds
  uint bo = environment.row_bounds_offset;
  float z0 = environment_cdf(bo + j);
  float z1 = environment_cdf(bo + j + 1u);
  precise float z = z0 + fy * (z1 - z0);
  z = clamp(z, z0, z1);
  precise float uu = (float(i) + fx) / float(w);
  precise float v = 0.5 + fast_asin(z) / PI;
  EnvironmentSample es;
  es.direction = environment_direction(uu, z);
  es.pdf = environment_cdf(environment.pdf_offset + j * w + i);
  es.uv = vec2(uu, clamp(v, 0.0, 1.0));
  es.cell = uvec2(i, j);
  return es;
}

/// The cell (column, row) unit direction d lies in: its row by a search of
/// the row bounds, its column from environment_u.
uvec2 environment_cell(vec3 d) {
  uint w = environment.columns;
  uint h = environment.rows;
  float z = clamp(d.y, -1.0, 1.0);
  uint j = environment_search(environment.row_bounds_offset, h, z);
  uint i = min(uint(environment_u(d) * float(w)), w - 1u);
  return uvec2(i, j);
}

/// The pdf per steradian with which sample_environment draws unit direction
/// d: the stored pdf of its cell.
float environment_pdf(vec3 d) {
  uvec2 cell = environment_cell(d);
  return environment_cdf(environment.pdf_offset + cell.y * environment.columns + cell.x);
}

#endif
