// environment.cpp — lat-long maps, constant and gradient skies -> the
// piecewise-constant distribution of environment_layout.h. Sums are in
// double; the CDFs end in exactly 1 and the row bounds run from exactly -1
// to exactly 1.
#include "render/environment.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include "core/error.h"
#include "core/textures.h"
#include "render/texture_table.h"

namespace vkray {

// The layout is std430 in GLSL; the float array starts right after the header.

namespace {

constexpr double pi = std::numbers::pi;

/// w as a weight: 0 for NaN, infinite and negative values.
double clean_weight(double w) { return std::isfinite(w) && w > 0 ? w : 0; }

} // namespace

double environment_luminance(glm::vec3 rgb) {
  glm::dvec3 c = glm::max(glm::dvec3(rgb), glm::dvec3(0));
  return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z;
}

EnvironmentDistribution build_environment(uint32_t width, uint32_t height,
                                          std::span<const double> luminance) {
  const std::string what = "environment map " + std::to_string(width) + " x " +
                           std::to_string(height) + ": ";
  if (width == 0 || height == 0 || width > ENVIRONMENT_MAX_CELLS ||
      height > ENVIRONMENT_MAX_CELLS)
    throw InputError(what + "each side must be 1 to " + std::to_string(ENVIRONMENT_MAX_CELLS) +
                     " texels");
  const size_t w = width, h = height, cells = w * h;
  if (luminance.size() != cells)
    throw InputError(what + std::to_string(luminance.size()) + " weights for " +
                     std::to_string(cells) + " cells");
  const size_t floats = 2 * (h + 1) + h * (w + 1) + cells;
  if (sizeof(EnvironmentData) + 4 * floats > max_environment_bytes)
    throw InputError(what + "its distribution would pass " +
                     std::to_string(max_environment_bytes >> 20) + " MiB");

  // weights: luminance; uniform where the whole map is black
  std::vector<double> lum(cells);
  double any = 0;
  for (size_t k = 0; k < cells; ++k) any += lum[k] = clean_weight(luminance[k]);
  if (any == 0) std::fill(lum.begin(), lum.end(), 1.0);

  EnvironmentDistribution env;
  EnvironmentData& d = env.data;
  d.columns = width;
  d.rows = height;
  d.marginal_offset = 0;                                     // marginal CDF, h + 1
  d.row_bounds_offset = uint32_t(h + 1);                     // row bounds, h + 1
  d.conditional_offset = uint32_t(2 * (h + 1));              // conditional CDFs, h (w + 1)
  d.pdf_offset = uint32_t(2 * (h + 1) + h * (w + 1));        // cell pdfs, w h
  env.cdf.assign(floats, 0.0f);
  float* marginal = env.cdf.data() + d.marginal_offset;
  float* bounds = env.cdf.data() + d.row_bounds_offset;
  float* conditional = env.cdf.data() + d.conditional_offset;
  float* pdf = env.cdf.data() + d.pdf_offset;

  // row bounds z_j = -cos(pi j / h); each row's solid angle (2 pi / w)(z_{j+1} - z_j)
  for (size_t j = 0; j <= h; ++j) bounds[j] = float(-std::cos(pi * double(j) / double(h)));
  bounds[0] = -1.0f;
  bounds[h] = 1.0f;
  std::vector<double> row_sum(h, 0.0), cell_solid_angle(h);
  double integral = 0;
  for (size_t j = 0; j < h; ++j) {
    // z_{j+1} - z_j = 2 sin(theta of the row centre) sin(pi / 2h), without cancellation
    double dz = 2 * std::sin(pi * (double(j) + 0.5) / double(h)) * std::sin(pi / (2 * double(h)));
    cell_solid_angle[j] = 2 * pi / double(w) * dz;
    // conditional CDF of the row, uniform for a black row
    float* c = conditional + j * (w + 1);
    const double* row = lum.data() + j * w;
    for (size_t i = 0; i < w; ++i) row_sum[j] += row[i];
    double running = 0;
    c[0] = 0.0f;
    for (size_t i = 0; i < w; ++i) {
      running += row[i];
      c[i + 1] = row_sum[j] > 0 ? float(running / row_sum[j]) : float(double(i + 1) / double(w));
    }
    c[w] = 1.0f;
    integral += row_sum[j] * cell_solid_angle[j];
  }

  // marginal CDF over rows, weighed by solid angle
  double running = 0;
  marginal[0] = 0.0f;
  for (size_t j = 0; j < h; ++j) {
    running += row_sum[j] * cell_solid_angle[j];
    marginal[j + 1] = float(running / integral);
  }
  marginal[h] = 1.0f;

  // pdf per steradian of each cell: its luminance over the sphere's integral
  for (size_t k = 0; k < cells; ++k) pdf[k] = float(lum[k] / integral);
  d.luminance_integral = float(integral);
  return env;
}

EnvironmentDistribution build_image_environment(const TextureData& t,
                                                std::span<const uint32_t> texels) {
  const uint32_t w = t.width, h = t.height;
  if (cpu::texture_kind(t) != TEXTURE_IMAGE)
    throw InputError("environment map: the texture is not an image");
  const size_t per_texel = cpu::texture_format(t) == TEXEL_FORMAT_RGBA32F ? 4 : 1;
  if (size_t(t.first_word) + size_t(w) * size_t(h) * per_texel > texels.size())
    throw InputError("environment map: its " + std::to_string(w) + " x " + std::to_string(h) +
                     " texels from word " + std::to_string(t.first_word) +
                     " are not in the texel array");
  const bool bilinear = cpu::texture_filter(t) == FILTER_BILINEAR;
  std::vector<double> lum(size_t(w) * size_t(h));
  for (uint32_t j = 0; j < h; ++j)
    for (uint32_t i = 0; i < w; ++i) {
      const glm::ivec2 xy{int(i), int(j)};
      double y = environment_luminance(glm::vec3(cpu::texel_fetch(texels, t, xy)));
      if (bilinear)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            y = std::max(y, environment_luminance(glm::vec3(
                                cpu::texel_fetch(texels, t, xy + glm::ivec2(dx, dy)))));
      lum[size_t(j) * w + i] = y;
    }
  return build_environment(w, h, lum);
}

EnvironmentDistribution build_constant_environment() {
  const double one = 1.0;
  return build_environment(1, 1, std::span<const double>(&one, 1));
}

EnvironmentDistribution build_gradient_environment(glm::vec3 top, glm::vec3 bottom,
                                                   uint32_t rows) {
  const uint32_t h = std::max(rows, 1u);
  std::vector<double> lum(h);
  auto at = [&](double z) {
    return environment_luminance(glm::mix(bottom, top, float(0.5 * z + 0.5)));
  };
  for (uint32_t j = 0; j < h; ++j)
    lum[j] = std::max(at(-std::cos(pi * j / h)), at(-std::cos(pi * (j + 1) / h)));
  return build_environment(1, h, lum);
}

EnvironmentDistribution build_scene_environment(const SceneBuffers& scene) {
  const SceneGlobals& g = scene.globals;
  const uint32_t type = g.background_type;
  if (type == BACKGROUND_GRADIENT)
    return build_gradient_environment(glm::vec3(g.background_a), glm::vec3(g.background_b));
  if (type == BACKGROUND_LATLONG && g.textures_on != 0 && g.background_texture != TEXTURE_NONE &&
      g.background_texture < scene.textures.size() &&
      cpu::texture_kind(scene.textures[g.background_texture]) == TEXTURE_IMAGE)
    return build_image_environment(scene.textures[g.background_texture], scene.texels);
  return build_constant_environment();
}

std::vector<uint32_t> environment_buffer(const EnvironmentDistribution& env) {
  std::vector<uint32_t> words(sizeof(EnvironmentData) / 4 + env.cdf.size());
  std::memcpy(words.data(), &env.data, sizeof(EnvironmentData));
  std::memcpy(words.data() + sizeof(EnvironmentData) / 4, env.cdf.data(), 4 * env.cdf.size());
  return words;
}

} // namespace vkray
