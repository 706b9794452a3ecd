// environment_test.cpp — the GLSL environment sampling (shaders/lib/environment.glsl,
// run by tests/shaders/environment_test.comp on lavapipe) agrees with its C++
// twin (host/cpu/environment.h) on three maps (the synthetic HDR map of
// tests/render/environment_test.cpp's kind with a sun, a constant map, and a
// 1000 x 500 map of random HDR texels): for a few thousand u (random, and the
// edges 0, 0.5, 1 - 2^-24) the same cells, directions within 1e-5, pdfs
// within 1e-4 relative; for sampled and random directions and the poles the
// same cells and pdfs (a direction within 1e-5 of a cell's edge may fall on
// either side, and is counted apart). The largest differences are printed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu/query_kernel.h"

#include "cpu/environment.h"
#include "core/fast_math.h"
#include "cpu/sampling.h"
#include "gpu/buffer.h"
#include "gpu/context.h"
#include "render/environment.h"

using namespace vkray;
using glm::uvec4;
using glm::vec2;
using glm::vec3;
using glm::vec4;

namespace {
/// The kernel's std430 records (tests/shaders/environment_test.comp).
struct Query {
  vec4 u;         // xy = the sample's u
  vec4 direction; // xyz = a unit direction for environment_cell and environment_pdf
};
struct Answer {
  vec4 sample_direction; // xyz = direction, w = pdf
  vec4 sample_uv;        // xy = uv, zw = environment_u and fast_asin of the direction
  uvec4 cells;           // xy = the sample's cell, zw = environment_cell of the query direction
  vec4 pdf;              // x = environment_pdf of the query direction
};
static_assert(sizeof(Query) == 32 && sizeof(Answer) == 64);

/// The C++ twin of the kernel's main().
Answer cpu_answer(const EnvironmentDistribution& env, const Query& q) {
  cpu::EnvironmentSample s = cpu::sample_environment(env.data, env.cdf, vec2(q.u));
  vec3 d(q.direction);
  glm::uvec2 c = cpu::environment_cell(env.data, env.cdf, d);
  return {vec4(s.direction, s.pdf),
          vec4(s.uv, cpu::environment_u(d), cpu::fast_asin(d.y)),
          uvec4(s.cell, c), vec4(cpu::environment_pdf(env.data, env.cdf, d), 0, 0, 0)};
}

/// The maps: name and distribution.
struct Map {
  const char* name;
  EnvironmentDistribution env;
};
std::vector<Map> make_maps() {
  std::vector<Map> maps;
  std::vector<double> lum(64 * 32);
  for (uint32_t j = 0; j < 32; ++j)
    for (uint32_t i = 0; i < 64; ++i) {
      bool sun = i >= 40 && i <= 42 && j >= 24 && j <= 25;
      lum[j * 64 + i] = sun ? 800.0 : 0.05 + i / 64.0 + 0.5 * j / 32.0;
    }
  maps.push_back({"sun and gradient 64 x 32", build_environment(64, 32, lum)});
  maps.push_back({"constant", build_constant_environment()});
  std::mt19937 rng(23);
  std::vector<double> hdr(1000 * 500);
  for (double& y : hdr) y = std::exp(8.0 * (rng() / 4294967296.0) - 4.0) * (rng() % 16 != 0);
  maps.push_back({"random HDR 1000 x 500", build_environment(1000, 500, hdr)});
  return maps;
}

/// u: random with the edges among them; directions: the CPU samples of those
/// u, uniform random ones, and the poles.
std::vector<Query> make_queries(const EnvironmentDistribution& env) {
  std::mt19937 rng(29);
  auto uni = [&] { return float(rng() >> 8u) * (1.0f / 16777216.0f); };
  const float edges[] = {0.0f, 0.5f, cpu::sample_one_minus_epsilon, 0.25f, 1.0f};
  const vec3 poles[] = {{0, 1, 0}, {0, -1, 0}, {1, 0, 0}, {0, 0, -1}, {-1, 0, 0}, {0, 0, 1}};
  std::vector<Query> queries;
  for (int k = 0; k < 4096; ++k) {
    vec2 u(uni(), uni());
    if (k < 25) u = vec2(edges[k % 5], edges[k / 5]);
    vec3 d = k % 2 ? cpu::sample_uniform_sphere(vec2(uni(), uni()))
                   : cpu::sample_environment(env.data, env.cdf, u).direction;
    if (k % 256 < 6) d = poles[k % 256];
    queries.push_back({vec4(u, 0, 0), vec4(d, 0)});
  }
  return queries;
}

/// True when d is within eps of an edge of its cell (in u or in z).
bool near_cell_edge(const EnvironmentDistribution& env, vec3 d, double eps) {
  const uint32_t w = env.data.columns, h = env.data.rows;
  double u = cpu::environment_u(d) * w;
  if (std::abs(u - std::round(u)) < eps * w) return true;
  for (uint32_t j = 0; j <= h; ++j)
    if (std::abs(double(d.y) - env.cdf[env.data.row_bounds_offset + j]) < eps) return true;
  return false;
}
} // namespace

TEST(GpuEnvironment, MatchesCppTwin) {
  gpu::Context ctx({.device = "lavapipe", .validate = true});
  for (const Map& map : make_maps()) {
    const EnvironmentDistribution& env = map.env;
    std::vector<Query> queries = make_queries(env);
    gpu::Buffer buffer = gpu::Buffer::from_vector(ctx, "environment", environment_buffer(env));
    std::vector<Answer> answers =
        test::run_query_kernel<Answer>(ctx, "environment_test", queries, {&buffer});
    ASSERT_EQ(answers.size(), queries.size());
    double max_dir = 0, max_pdf = 0, max_uv = 0, max_u = 0, max_asin = 0, max_query_pdf = 0;
    size_t cell_diff = 0, query_cell_diff = 0, near_edge = 0, failed = 0;
    for (size_t i = 0; i < queries.size(); ++i) {
      const Answer &g = answers[i], c = cpu_answer(env, queries[i]);
      auto rel = [](float a, float b) {
        return b == 0 ? double(std::abs(a)) : std::abs(double(a) - b) / std::abs(double(b));
      };
      double dir = glm::length(glm::dvec3(vec3(g.sample_direction)) -
                               glm::dvec3(vec3(c.sample_direction)));
      double pdf = rel(g.sample_direction.w, c.sample_direction.w);
      double uv = std::max(std::abs(g.sample_uv.x - c.sample_uv.x),
                           std::abs(g.sample_uv.y - c.sample_uv.y));
      max_dir = std::max(max_dir, dir);
      max_pdf = std::max(max_pdf, pdf);
      max_uv = std::max(max_uv, uv);
      max_u = std::max(max_u, double(std::abs(g.sample_uv.z - c.sample_uv.z)));
      max_asin = std::max(max_asin, double(std::abs(g.sample_uv.w - c.sample_uv.w)));
      bool same_cell = g.cells.x == c.cells.x && g.cells.y == c.cells.y;
      cell_diff += !same_cell;
      bool bad = !same_cell || !(dir <= 1e-5) || !(pdf <= 1e-4) || !(uv <= 1e-5) ||
                 !(std::abs(g.sample_uv.z - c.sample_uv.z) <= 1e-6f) ||
                 !(std::abs(g.sample_uv.w - c.sample_uv.w) <= 1e-6f);
      // the query direction's cell and pdf
      bool same_query_cell = g.cells.z == c.cells.z && g.cells.w == c.cells.w;
      if (same_query_cell) {
        double q = rel(g.pdf.x, c.pdf.x);
        max_query_pdf = std::max(max_query_pdf, q);
        bad |= !(q <= 1e-4);
      } else if (near_cell_edge(env, vec3(queries[i].direction), 1e-5)) {
        ++near_edge;
      } else {
        ++query_cell_diff;
        bad = true;
      }
      if (bad && ++failed <= 3)
        ADD_FAILURE() << map.name << " query " << i << ": gpu cell " << g.cells.x << ", "
                      << g.cells.y << " dir " << g.sample_direction.x << ", "
                      << g.sample_direction.y << ", " << g.sample_direction.z << " pdf "
                      << g.sample_direction.w << "; cpu cell " << c.cells.x << ", " << c.cells.y
                      << " dir " << c.sample_direction.x << ", " << c.sample_direction.y << ", "
                      << c.sample_direction.z << " pdf " << c.sample_direction.w
                      << "; query cells gpu " << g.cells.z << ", " << g.cells.w << " cpu "
                      << c.cells.z << ", " << c.cells.w;
    }
    std::printf("[ gpu env  ] %-26s %zu queries: |dir| %.3g, pdf rel %.3g, uv %.3g, "
                "environment_u %.3g, asin %.3g, query pdf rel %.3g; sample cells differ %zu, "
                "query cells differ %zu (+%zu on an edge)\n",
                map.name, queries.size(), max_dir, max_pdf, max_uv, max_u, max_asin,
                max_query_pdf, cell_diff, query_cell_diff, near_edge);
    EXPECT_EQ(failed, 0u) << map.name;
    EXPECT_EQ(cell_diff, 0u) << map.name;
  }
  EXPECT_EQ(ctx.validation_message_count(), 0u);
}
