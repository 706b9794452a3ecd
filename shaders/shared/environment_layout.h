// environment_layout.h — the importance-sampling distribution of an
// environment (a latitude-longitude map, or a constant or gradient sky seen
// as one) as it crosses to the GPU: one storage buffer holding an
// EnvironmentData header and then a flat float array.
//
// Included by C++ (host/) and GLSL (shaders/), with the conventions of
// scene_layout.h: std430, members packed in vec4-sized groups, the layout
// static_asserted below. Built by
// host/render/environment.h; sampled by shaders/lib/environment.glsl and its
// C++ twin host/cpu/environment.h.
//
// The map is piecewise constant over cells: cell (i, j) of a w x h map is
// texel (i, j) of the lat-long image (row 0 at the bottom, as in the
// TextureTable), covering u in [i / w, (i + 1) / w] and v in [j / h,
// (j + 1) / h] of background.glsl's BACKGROUND_LATLONG convention
// (u = 0.5 + atan(d.x, -d.z) / 2 pi, v = 0.5 + asin(d.y) / pi). Row j spans
// d.y = z in [-cos(pi j / h), -cos(pi (j + 1) / h)]: the row bounds below.
// Inside a cell the direction is uniform in (phi, z), i.e. uniform in solid
// angle, so the pdf per steradian is constant there (pbrt-v3 Distribution2D /
// pbrt-v4 PiecewiseConstant2D, Pharr, Jakob and Humphreys, "Physically Based
// Rendering", 3rd ed. §13.6.7 and §14.2.4, with the row drawn in z instead of
// v: the cell's solid angle (2 pi / w) (z_{j+1} - z_j) is proportional to the
// sine of the row centre's polar angle, exactly).
//
// env_cdf[] (all offsets in floats from the start of the array):
//   [marginal_offset, + h + 1)        marginal CDF over rows: 0, ..., 1
//   [row_bounds_offset, + h + 1)      row bounds z_j = -cos(pi j / h): -1, ..., 1
//   [conditional_offset, + h (w + 1)) conditional CDF of each row j at
//                                     conditional_offset + j (w + 1)
//   [pdf_offset, + w h)               pdf per steradian of cell (i, j) at pdf_offset + j w + i
#ifndef VKRAY_SHARED_ENVIRONMENT_LAYOUT_H
#define VKRAY_SHARED_ENVIRONMENT_LAYOUT_H

#include "glsl_cpp.h"
#include "scene_layout.h"

VKRAY_BEGIN_NAMESPACE

// ---- Default binding (set 0) ---------------------------------------------------
// shaders/lib/environment_bindings.glsl puts the buffer at the binding a kernel
// #defines as ENV_DISTRIBUTION_BINDING, or at BINDING_ENV_DISTRIBUTION of
// scene_layout.h (11): an EnvironmentData header, then float env_cdf[].

// ---- Limits --------------------------------------------------------------------

/// Steps of every CDF inversion (a binary search over at most 2^steps cells),
/// whatever the map's size, so that GLSL and C++ do the same work.
VKRAY_CONST uint ENVIRONMENT_SEARCH_STEPS = 16u;
/// Most cells along either axis of a map: 2^ENVIRONMENT_SEARCH_STEPS.
VKRAY_CONST uint ENVIRONMENT_MAX_CELLS = 65536u;

// ---- Structs -------------------------------------------------------------------

/// The header of the distribution buffer.
struct EnvironmentData {
  uint columns; ///< w >= 1
  uint rows;    ///< h >= 1
  uint unused0;
  uint unused1;
  uint marginal_offset;    ///< into env_cdf[]: the marginal CDF over rows
  uint row_bounds_offset;  ///< the row bounds
  uint conditional_offset; ///< the conditional CDFs
  uint pdf_offset;         ///< the cell pdfs
  /// integral over the sphere of the cells' luminance (sum of luminance x
  /// solid angle; cell pdf = luminance / luminance_integral)
  float luminance_integral;
  uint unused2;
  uint unused3;
  uint unused4;
};
#ifdef __cplusplus
static_assert(sizeof(EnvironmentData) == 48 && alignof(EnvironmentData) == 4);
static_assert(offsetof(EnvironmentData, columns) == 0);
static_assert(offsetof(EnvironmentData, rows) == 4);
static_assert(offsetof(EnvironmentData, unused0) == 8);
static_assert(offsetof(EnvironmentData, unused1) == 12);
static_assert(offsetof(EnvironmentData, marginal_offset) == 16);
static_assert(offsetof(EnvironmentData, row_bounds_offset) == 20);
static_assert(offsetof(EnvironmentData, conditional_offset) == 24);
static_assert(offsetof(EnvironmentData, pdf_offset) == 28);
static_assert(offsetof(EnvironmentData, luminance_integral) == 32);
static_assert(offsetof(EnvironmentData, unused2) == 36);
static_assert(offsetof(EnvironmentData, unused3) == 40);
static_assert(offsetof(EnvironmentData, unused4) == 44);
#endif

VKRAY_END_NAMESPACE

#endif
