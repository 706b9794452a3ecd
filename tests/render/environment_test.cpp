// environment_test.cpp — the environment distribution (host/render/environment.h)
// and its sampling (host/cpu/environment.h) on a synthetic HDR lat-long map, a
// gradient from dark to bright plus a sun of a few texels 1000x brighter:
// sample_environment passes chi-square tests against environment_pdf (over
// the map's cells and over a coarser (phi, z) grid whose bins cut cells; 10^6
// samples, expected < 5 pooled, alpha = 0.01 Sidak-corrected), the pdf
// integrates to 1 over the sphere, is proportional to the texels' luminance,
// is exactly uniform for a constant map; sampled directions map back to the
// sampled uv (background.glsl's BACKGROUND_LATLONG) and cell; a lat-long EXR
// written through OpenImageIO loads the right way up.
#include "render/environment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "cpu/statistics.h"

#include "core/error.h"
#include "core/image_io.h"
#include "cpu/background.h"
#include "cpu/environment.h"
#include "render/texture_table.h"

namespace vkray {
namespace {

using vkray::test::gamma_q;
using vkray::test::Uniform;

using glm::vec2;
using glm::vec3;
using glm::vec4;
constexpr double pi = 3.14159265358979323846;

// ---- The synthetic map --------------------------------------------------------

constexpr uint32_t map_w = 64, map_h = 32;

/// Texel (i, j) (row 0 at the bottom) of the test map: a gradient in both
/// directions, and a sun of 3 x 2 texels at (40..42, 24..25).
vec4 test_texel(uint32_t i, uint32_t j) {
  bool sun = i >= 40 && i <= 42 && j >= 24 && j <= 25;
  if (sun) return {900.0f, 800.0f, 600.0f, 1.0f};
  float g = 0.05f + float(i) / map_w + 0.5f * float(j) / map_h;
  return {g, 0.8f * g, 1.2f * g, 1.0f};
}

/// The test map as an Image (top row first, as files and add_image_pixels have it).
Image test_image() {
  Image image(map_w, map_h);
  for (uint32_t j = 0; j < map_h; ++j)
    for (uint32_t i = 0; i < map_w; ++i) image.at(i, map_h - 1 - j) = test_texel(i, j);
  return image;
}

/// A table holding the test map with `filter`, and the map's distribution.
struct TestMap {
  TextureTable table;
  TextureData texture{};
  EnvironmentDistribution env;
};
TestMap test_map(uint32_t filter = FILTER_NEAREST) {
  TestMap m;
  m.texture = m.table.textures()[m.table.add_image_pixels("test map", test_image(), WRAP_REPEAT,
                                                         filter)];
  m.env = build_image_environment(m.texture, m.table.texels());
  return m;
}

/// z at the bottom of row j of an h-row map, in double.
double row_z(uint32_t j, uint32_t h) { return -std::cos(pi * j / h); }

/// The solid angle of a cell of row j.
double cell_solid_angle(uint32_t j, uint32_t w, uint32_t h) {
  return 2 * pi / w * (row_z(j + 1, h) - row_z(j, h));
}

/// The stored pdf of cell (i, j).
float cell_pdf(const EnvironmentDistribution& env, uint32_t i, uint32_t j) {
  return env.cdf[env.data.pdf_offset + j * env.data.columns + i];
}

/// The direction at the centre (in phi and z) of cell (i, j).
vec3 cell_centre(const EnvironmentDistribution& env, uint32_t i, uint32_t j) {
  uint32_t w = env.data.columns, h = env.data.rows;
  double z = 0.5 * (row_z(j, h) + row_z(j + 1, h));
  return cpu::environment_direction(float((i + 0.5) / w), float(z));
}

// ---- Chi-square --------------------------------------------------------------------

/// The chi-square tests of EnvironmentChi2 share alpha = 0.01 by Sidak's correction.
constexpr int chi2_test_count = 3;
const double chi2_alpha = 1 - std::pow(1 - 0.01, 1.0 / chi2_test_count);

/// Pearson's statistic of observed against expected counts, bins with < 5
/// expected pooled in ascending order; returns the p-value and fails the
/// calling test on samples where the expectation is 0.
double chi2_p_value(const char* name, const std::vector<double>& observed,
                    const std::vector<double>& expected) {
  vkray::test::ChiSquare pearson = vkray::test::pooled_chi_square(name, observed, expected);
  double chi2 = pearson.chi2;
  int bins = pearson.cells;
  double p = pearson.p_value();
  std::printf("[ chi2     ] %-26s chi2 = %9.2f  dof = %4d  p = %.4f  (alpha %.5f)\n", name, chi2,
              bins - 1, p, chi2_alpha);
  return p;
}

/// Chi-square of 10^6 samples binned on a res_phi x res_z grid of (phi, z),
/// the expected counts from the piecewise-constant pdf (exact: a cell is a
/// rectangle in (phi, z), so a bin takes pdf x the area of the overlap).
double grid_p_value(const char* name, const EnvironmentDistribution& env, int res_phi, int res_z,
                    uint32_t seed) {
  const uint32_t w = env.data.columns, h = env.data.rows;
  const size_t samples = 1000000;
  std::vector<double> observed(size_t(res_phi) * res_z, 0), expected(observed.size(), 0);
  Uniform uniform(seed);
  for (size_t k = 0; k < samples; ++k) {
    vec3 d = cpu::sample_environment(env.data, env.cdf, uniform.pair()).direction;
    double u = cpu::latlong_uv(d).x;
    int a = std::clamp(int(u * res_phi), 0, res_phi - 1);
    int b = std::clamp(int((d.y + 1) * 0.5 * res_z), 0, res_z - 1);
    observed[size_t(a) * res_z + b] += 1;
  }
  auto overlap = [](double a0, double a1, double b0, double b1) {
    return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
  };
  for (int a = 0; a < res_phi; ++a)
    for (int b = 0; b < res_z; ++b) {
      double u0 = double(a) / res_phi, u1 = double(a + 1) / res_phi;
      double z0 = -1 + 2.0 * b / res_z, z1 = -1 + 2.0 * (b + 1) / res_z;
      double p = 0;
      for (uint32_t j = 0; j < h; ++j) {
        double dz = overlap(z0, z1, row_z(j, h), row_z(j + 1, h));
        if (dz == 0) continue;
        for (uint32_t i = 0; i < w; ++i)
          p += cell_pdf(env, i, j) * 2 * pi * dz *
               overlap(u0, u1, double(i) / w, double(i + 1) / w);
      }
      expected[size_t(a) * res_z + b] = samples * p;
    }
  return chi2_p_value(name, observed, expected);
}

TEST(EnvironmentChi2, SamplesMatchThePdf) {
  TestMap m = test_map();
  const EnvironmentDistribution& env = m.env;
  // over the map's own cells, the cell found from the direction
  {
    const size_t samples = 1000000;
    std::vector<double> observed(map_w * map_h, 0), expected(observed.size());
    Uniform uniform(1);
    for (size_t k = 0; k < samples; ++k) {
      vec3 d = cpu::sample_environment(env.data, env.cdf, uniform.pair()).direction;
      glm::uvec2 c = cpu::environment_cell(env.data, env.cdf, d);
      observed[c.y * map_w + c.x] += 1;
    }
    for (uint32_t j = 0; j < map_h; ++j)
      for (uint32_t i = 0; i < map_w; ++i)
        expected[j * map_w + i] = samples * cell_pdf(env, i, j) * cell_solid_angle(j, map_w, map_h);
    EXPECT_GT(chi2_p_value("image, 64 x 32 cells", observed, expected), chi2_alpha);
  }
  // bins that cut cells: the direction is uniform in solid angle inside a cell
  EXPECT_GT(grid_p_value("image, 23 x 19 (phi, z)", env, 23, 19, 2), chi2_alpha);
  // a gradient sky
  EnvironmentDistribution sky = build_gradient_environment(vec3(2, 3, 4), vec3(0.1f), 64);
  EXPECT_GT(grid_p_value("gradient, 7 x 40 (phi, z)", sky, 7, 40, 3), chi2_alpha);
}

// the chi-square test has power: a distribution whose sun is 10% dimmer fails
TEST(EnvironmentChi2, DetectsAWrongPdf) {
  TestMap m = test_map();
  EnvironmentDistribution wrong = m.env;
  for (uint32_t j = 24; j <= 25; ++j)
    for (uint32_t i = 40; i <= 42; ++i) wrong.cdf[wrong.data.pdf_offset + j * map_w + i] *= 0.9f;
  EnvironmentDistribution sampled = m.env;
  const size_t samples = 1000000;
  std::vector<double> observed(map_w * map_h, 0), expected(observed.size());
  Uniform uniform(4);
  for (size_t k = 0; k < samples; ++k) {
    vec3 d = cpu::sample_environment(sampled.data, sampled.cdf, uniform.pair()).direction;
    glm::uvec2 c = cpu::environment_cell(sampled.data, sampled.cdf, d);
    observed[c.y * map_w + c.x] += 1;
  }
  for (uint32_t j = 0; j < map_h; ++j)
    for (uint32_t i = 0; i < map_w; ++i)
      expected[j * map_w + i] = samples * cell_pdf(wrong, i, j) * cell_solid_angle(j, map_w, map_h);
  EXPECT_LT(chi2_p_value("sun 10% dimmer", observed, expected), 1e-6);
}

// ---- The pdf -------------------------------------------------------------------

TEST(EnvironmentPdf, IntegratesToOneOverTheSphere) {
  TestMap m = test_map();
  const EnvironmentDistribution& env = m.env;
  // exactly, over the cells
  double total = 0;
  for (uint32_t j = 0; j < map_h; ++j)
    for (uint32_t i = 0; i < map_w; ++i)
      total += double(cell_pdf(env, i, j)) * cell_solid_angle(j, map_w, map_h);
  EXPECT_NEAR(total, 1.0, 1e-6);
  // environment_pdf by the midpoint rule on a 1024 x 4096 (phi, z) grid
  const int n_phi = 1024, n_z = 4096;
  double sum = 0;
  for (int b = 0; b < n_z; ++b) {
    float z = float(-1 + (b + 0.5) * 2.0 / n_z);
    for (int a = 0; a < n_phi; ++a)
      sum += cpu::environment_pdf(env.data, env.cdf,
                                  cpu::environment_direction(float((a + 0.5) / n_phi), z));
  }
  double integral = sum * (2 * pi / n_phi) * (2.0 / n_z);
  std::printf("[ pdf      ] integral over the sphere by quadrature: %.6f\n", integral);
  EXPECT_NEAR(integral, 1.0, 2e-3);
  // the stored integral is luminance x solid angle
  double lum = 0;
  for (uint32_t j = 0; j < map_h; ++j)
    for (uint32_t i = 0; i < map_w; ++i)
      lum += environment_luminance(vec3(test_texel(i, j))) * cell_solid_angle(j, map_w, map_h);
  EXPECT_NEAR(env.data.luminance_integral, lum, 1e-5 * lum);
}

TEST(EnvironmentPdf, ProportionalToLuminance) {
  TestMap m = test_map();
  const EnvironmentDistribution& env = m.env;
  const glm::uvec2 cells[] = {{41, 25}, {3, 7}, {63, 0}, {0, 31}, {20, 16}};
  const glm::uvec2 base(10, 12);
  double base_lum = environment_luminance(vec3(test_texel(base.x, base.y)));
  float base_pdf = cpu::environment_pdf(env.data, env.cdf, cell_centre(env, base.x, base.y));
  for (glm::uvec2 c : cells) {
    double ratio = environment_luminance(vec3(test_texel(c.x, c.y))) / base_lum;
    float pdf = cpu::environment_pdf(env.data, env.cdf, cell_centre(env, c.x, c.y));
    EXPECT_NEAR(pdf / base_pdf, ratio, 1e-5 * ratio) << c.x << ", " << c.y;
  }
}

TEST(EnvironmentPdf, ConstantMapIsTheUniformSphere) {
  const float uniform = float(1 / (4 * pi));
  TextureTable table;
  Image flat(map_w, map_h, vec4(0.7f, 0.7f, 0.7f, 1));
  const TextureData t = table.textures()[table.add_image_pixels("flat", flat, WRAP_REPEAT,
                                                               FILTER_NEAREST)];
  for (const EnvironmentDistribution& env :
       {build_image_environment(t, table.texels()), build_constant_environment()}) {
    Uniform u(5);
    for (int k = 0; k < 10000; ++k) {
      cpu::EnvironmentSample s = cpu::sample_environment(env.data, env.cdf, u.pair());
      EXPECT_NEAR(s.pdf, uniform, 1e-4 * uniform);
      vec3 d = glm::normalize(vec3(u() - 0.5f, u() - 0.5f, u() - 0.5f));
      EXPECT_NEAR(cpu::environment_pdf(env.data, env.cdf, d), uniform, 1e-4 * uniform);
    }
  }
  // a black map is sampled uniformly too
  Image black(8, 4, vec4(0, 0, 0, 1));
  const TextureData b = table.textures()[table.add_image_pixels("black", black)];
  EnvironmentDistribution env = build_image_environment(b, table.texels());
  EXPECT_NEAR(cpu::environment_pdf(env.data, env.cdf, vec3(0, 1, 0)), uniform, 1e-4 * uniform);
}

// ---- Samples -------------------------------------------------------------------

TEST(EnvironmentSample, DirectionsMapBackToTheSampledUv) {
  TestMap m = test_map();
  const EnvironmentDistribution& env = m.env;
  Uniform u(6);
  int cell_mismatches = 0;
  double max_uv = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    cpu::EnvironmentSample s = cpu::sample_environment(env.data, env.cdf, u.pair());
    ASSERT_NEAR(glm::length(s.direction), 1.0f, 1e-6f);
    ASSERT_GT(s.pdf, 0.0f);
    vec2 uv = cpu::latlong_uv(s.direction); // background.cpp, std::atan2 and std::asin
    double du = std::abs(uv.x - s.uv.x);
    du = std::min(du, 1 - du); // u = 0 and u = 1 are the same meridian
    max_uv = std::max({max_uv, du, double(std::abs(uv.y - s.uv.y))});
    // the sample's cell holds its uv, and its radiance is that texel's
    glm::uvec2 c = cpu::environment_cell(env.data, env.cdf, s.direction);
    bool same = c == s.cell;
    cell_mismatches += !same;
    if (same) {
      EXPECT_EQ(cpu::environment_pdf(env.data, env.cdf, s.direction), s.pdf);
    }
    glm::uvec2 texel(std::min(uint32_t(s.uv.x * map_w), map_w - 1),
                     std::min(uint32_t(s.uv.y * map_h), map_h - 1));
    EXPECT_EQ(texel, s.cell) << s.uv.x << ", " << s.uv.y;
  }
  std::printf("[ uv       ] largest |latlong_uv(d) - uv| %.3g; %d of %d directions in another "
              "cell\n",
              max_uv, cell_mismatches, n);
  EXPECT_LT(max_uv, 1e-5);
  EXPECT_LE(cell_mismatches, n / 10000); // only directions on a cell's edge
}

TEST(EnvironmentSample, SearchSkipsEmptyCells) {
  // a map whose left half and bottom rows are black: no sample lands there
  std::vector<double> lum(16 * 8, 0.0);
  for (uint32_t j = 3; j < 8; ++j)
    for (uint32_t i = 8; i < 16; ++i) lum[j * 16 + i] = 1.0 + i + j;
  EnvironmentDistribution env = build_environment(16, 8, lum);
  for (float y : {0.0f, 0.3f, 0.999f, 1.0f})
    for (float x : {0.0f, 0.5f, 0.99999994f, 1.0f}) {
      cpu::EnvironmentSample s = cpu::sample_environment(env.data, env.cdf, vec2(x, y));
      EXPECT_GE(s.cell.x, 8u);
      EXPECT_GE(s.cell.y, 3u);
      EXPECT_GT(s.pdf, 0.0f);
    }
}

// ---- Building ------------------------------------------------------------------

class EnvironmentFileTest : public ::testing::Test {
protected:
  void SetUp() override {
    dir = std::filesystem::temp_directory_path() /
          ("vkray_environment_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::filesystem::path dir;
};

// an EXR written through OpenImageIO: the sun near the file's top is up (+y)
// and draws its share of the samples
TEST_F(EnvironmentFileTest, LatLongExrLoadsUpright) {
  write_image(dir / "sky.exr", test_image());
  TextureTable table;
  const TextureData t = table.textures()[table.add_image(dir / "sky.exr", WRAP_REPEAT,
                                                         FILTER_NEAREST)];
  EnvironmentDistribution env = build_image_environment(t, table.texels());
  TestMap m = test_map();
  EXPECT_EQ(env.cdf, m.env.cdf);
  // the sun's share of the samples lands up (+y), at its columns
  double sun_power = 0, power = 0;
  for (uint32_t j = 0; j < map_h; ++j)
    for (uint32_t i = 0; i < map_w; ++i) {
      double p = environment_luminance(vec3(test_texel(i, j))) * cell_solid_angle(j, map_w, map_h);
      power += p;
      sun_power += i >= 40 && i <= 42 && j >= 24 && j <= 25 ? p : 0;
    }
  const double share = sun_power / power, n = 10000;
  ASSERT_GT(share, 0.7);
  Uniform u(7);
  int sun = 0;
  for (int k = 0; k < int(n); ++k) {
    cpu::EnvironmentSample s = cpu::sample_environment(env.data, env.cdf, u.pair());
    sun += s.direction.y > 0.7f && s.cell.x >= 40 && s.cell.x <= 42 &&
           s.uv.x > 40.0f / map_w && s.uv.x < 43.0f / map_w;
  }
  EXPECT_NEAR(sun, n * share, 5 * std::sqrt(n * share * (1 - share)));
}

TEST(EnvironmentBuild, BilinearCoversTheFilterFootprint) {
  TextureTable table;
  Image dark(8, 4, vec4(0, 0, 0, 1));
  dark.at(3, 1) = vec4(5, 5, 5, 1); // file row 1 = texel row 2
  const TextureData t = table.textures()[table.add_image_pixels("dot", dark, WRAP_REPEAT,
                                                               FILTER_BILINEAR)];
  EnvironmentDistribution env = build_image_environment(t, table.texels());
  for (uint32_t j = 0; j < 4; ++j)
    for (uint32_t i = 0; i < 8; ++i) {
      bool near = i >= 2 && i <= 4 && j >= 1 && j <= 3;
      EXPECT_EQ(cell_pdf(env, i, j) > 0, near) << i << ", " << j;
    }
}

TEST(EnvironmentBuild, LayoutAndBuffer) {
  TestMap m = test_map();
  const EnvironmentDistribution& env = m.env;
  const EnvironmentData& d = env.data;
  EXPECT_EQ(d.columns, map_w);
  EXPECT_EQ(d.rows, map_h);
  EXPECT_EQ(env.cdf.size(), 2 * (map_h + 1) + map_h * (map_w + 1) + map_w * map_h);
  EXPECT_EQ(env.cdf[d.marginal_offset], 0.0f);
  EXPECT_EQ(env.cdf[d.marginal_offset + map_h], 1.0f);
  EXPECT_EQ(env.cdf[d.row_bounds_offset], -1.0f);
  EXPECT_EQ(env.cdf[d.row_bounds_offset + map_h], 1.0f);
  for (uint32_t j = 0; j < map_h; ++j) {
    EXPECT_LT(env.cdf[d.row_bounds_offset + j], env.cdf[d.row_bounds_offset + j + 1]);
    EXPECT_EQ(env.cdf[d.conditional_offset + j * (map_w + 1)], 0.0f);
    EXPECT_EQ(env.cdf[d.conditional_offset + j * (map_w + 1) + map_w], 1.0f);
  }
  std::vector<uint32_t> words = environment_buffer(env);
  ASSERT_EQ(words.size(), 12 + env.cdf.size());
  EXPECT_EQ(words[0], map_w);
  EXPECT_EQ(words[1], map_h);
  float last;
  std::memcpy(&last, &words.back(), 4);
  EXPECT_EQ(last, env.cdf.back());
}

TEST(EnvironmentBuild, SceneBackgrounds) {
  SceneBuffers scene;
  scene.globals.background_type = BACKGROUND_CONSTANT;
  EnvironmentDistribution constant = build_scene_environment(scene);
  EXPECT_EQ(constant.data.columns, 1u);
  EXPECT_EQ(constant.data.rows, 1u);
  scene.globals.background_type = BACKGROUND_GRADIENT;
  scene.globals.background_a = vec4(1);
  scene.globals.background_b = vec4(0);
  EnvironmentDistribution sky = build_scene_environment(scene);
  EXPECT_EQ(sky.data.columns, 1u);
  EXPECT_EQ(sky.data.rows, 64u);
  EXPECT_GT(cpu::environment_pdf(sky.data, sky.cdf, vec3(0, 1, 0)),
            10 * cpu::environment_pdf(sky.data, sky.cdf, vec3(0, -0.99f, 0.14f)));
  TestMap m = test_map();
  scene.globals.background_type = BACKGROUND_LATLONG;
  scene.globals.textures_on = 1;
  scene.globals.background_texture = 0;
  scene.textures = m.table.textures();
  scene.texels = m.table.texels();
  EXPECT_EQ(build_scene_environment(scene).cdf, m.env.cdf);
}

TEST(EnvironmentBuild, BadInputThrows) {
  std::vector<double> none;
  EXPECT_THROW(build_environment(0, 1, none), InputError);
  EXPECT_THROW(build_environment(ENVIRONMENT_MAX_CELLS + 1, 1,
                                 std::vector<double>(ENVIRONMENT_MAX_CELLS + 1)),
               InputError);
  EXPECT_THROW(build_environment(2, 2, std::vector<double>(3)), InputError);
  TextureTable table;
  const TextureData checker = table.textures()[table.add_checker({})];
  EXPECT_THROW(build_image_environment(checker, table.texels()), InputError);
  TextureData past{0, 4, 4, 0, 0, 0, 0, 0, {}, {}};
  EXPECT_THROW(build_image_environment(past, table.texels()), InputError);
}

} // namespace
} // namespace vkray
