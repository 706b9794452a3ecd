// environment_layout.h — the importance-sampling distribution of an
// environment (a latitude-longitude map, or a constant or gradient sky seen
// as one) as it crosses to the GPU: one storage buffer holding an
// EnvironmentData header and then a flat float array.
//
// Included by C++ (host/) and GLSL (shaders/), with the conventions of
// scene_layout.h: std430, members packed in vec4-sized groups, the size
// static_asserted in host/render/environment.cpp. Built by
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
//   [offsets.x, + h + 1)       marginal CDF over rows: 0, ..., 1
//   [offsets.y, + h + 1)       row bounds z_j = -cos(pi j / h): -1, ..., 1
//   [offsets.z, + h (w + 1))   conditional CDF of each row j at offsets.z + j (w + 1)
//   [offsets.w, + w h)         pdf per steradian of cell (i, j) at offsets.w + j w + i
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
  uvec4 info;    ///< x = columns w, y = rows h (both >= 1), z = 0, w = 0
  uvec4 offsets; ///< into env_cdf[]: x = marginal CDF, y = row bounds, z = conditional CDFs,
                 ///< w = cell pdfs
  vec4 params;   ///< x = integral over the sphere of the cells' luminance (sum of luminance x
                 ///< solid angle; cell pdf = luminance / x), y = 0, z = 0, w = 0
};

VKRAY_END_NAMESPACE

#endif
