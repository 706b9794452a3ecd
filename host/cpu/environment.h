// environment.h — C++ twin of shaders/lib/environment.glsl: importance
// sampling of the environment by a piecewise-constant 2D distribution over the
// cells of a latitude-longitude map (pbrt-v3 Distribution2D, pbrt-v4
// PiecewiseConstant2D; Pharr, Jakob and Humphreys, "Physically Based
// Rendering", 3rd ed. §13.6.7), uniform in solid angle inside a cell. The
// conventions are documented in the GLSL file and in
// shaders/shared/environment_layout.h; in short: directions follow
// BACKGROUND_LATLONG (u = 0.5 + atan(d.x, -d.z) / 2 pi, v = 0.5 + asin(d.y) /
// pi, by the polynomials of fast_math.h), a cell is a texel read NEAREST,
// pdfs are per steradian.
//
// Where GLSL reads the header `environment` and the array env_cdf[] of the
// distribution buffer, these functions take the EnvironmentData and the float
// array of a host EnvironmentDistribution (host/render/environment.h).
#pragma once

#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "shared/environment_layout.h"

namespace vkray::cpu {

/// A direction drawn from the environment's distribution.
struct EnvironmentSample {
  glm::vec3 direction; ///< world space, unit
  float pdf;           ///< per steradian
  glm::vec2 uv;        ///< lat-long uv of the direction
  glm::uvec2 cell;     ///< (column, row) = the texel whose radiance it carries
};

// ---- Accessor ------------------------------------------------------------------

/// cdf[i]; 0 past the array.
float environment_cdf(std::span<const float> cdf, uint32_t i);

// ---- Angles --------------------------------------------------------------------

/// The lat-long u of unit direction d, in [0, 1]; 0.5 straight up and down
/// (by fast_atan2, host/core/fast_math.h).
float environment_u(glm::vec3 d);
/// The unit direction at lat-long u and height z = d.y: (r sin phi, z, -r cos phi),
/// phi = 2 pi (u - 0.5), r = sqrt((1 - z)(1 + z)).
glm::vec3 environment_direction(float u, float z);

// ---- CDF inversion -------------------------------------------------------------

/// The largest i in [0, n) with cdf[offset + i] <= x (a non-decreasing run
/// that starts at most at x), by ENVIRONMENT_SEARCH_STEPS halvings; 0 for NaN.
uint32_t environment_search(std::span<const float> cdf, uint32_t offset, uint32_t n, float x);

// ---- Sampling ------------------------------------------------------------------

/// A direction with pdf proportional to its cell's weighted luminance, from u
/// in [0, 1)^2 (u.y picks the row, u.x the column).
EnvironmentSample sample_environment(const EnvironmentData& env, std::span<const float> cdf,
                                     glm::vec2 u);

/// The cell (column, row) unit direction d lies in.
glm::uvec2 environment_cell(const EnvironmentData& env, std::span<const float> cdf, glm::vec3 d);

/// The pdf per steradian with which sample_environment draws unit direction d.
float environment_pdf(const EnvironmentData& env, std::span<const float> cdf, glm::vec3 d);

} // namespace vkray::cpu
