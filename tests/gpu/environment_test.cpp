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
  vec2 u;         // the sample's u
  uint unused0;
  uint unused1;
  vec3 direction; // a unit direction for environment_cell and environment_pdf
  uint unused2;
};
struct Answer {
  vec3 sample_direction;
  float sample_pdf;
  vec2 sample_uv;
  float direction_u;    // environment_u of the query direction
  float direction_asin; // fast_asin of its y
  glm::uvec2 sample_cell;
  glm::uvec2 direction_cell; // environment_cell of the query direction
  float direction_pdf;  // environment_pdf of the query direction
  uint unused0;
  uint unused1;
  uint unused2;
};
static_assert(sizeof(Query) == 32 && sizeof(Answer) == 64);

/// The C++ twin of the kernel's main().
Answer cpu_answer(const EnvironmentDistribution& env, const Query& q) {
  cpu::EnvironmentSample s = cpu::sample_environment(env.data, env.cdf, q.u);
  vec3 d = q.direction;
  Answer a{};
  a.sample_direction = s.direction;
  a.sample_pdf = s.pdf;
  a.sample_uv = s.uv;
  a.direction_u = cpu::environment_u(d);
  a.direction_asin = cpu::fast_asin(d.y);
  a.sample_cell = s.cell;
  a.direction_cell = cpu::environment_cell(env.data, env.cdf, d);
  a.direction_pdf = cpu::environment_pdf(env.data, env.cdf, d);
  return a;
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
    queries.push_back({u, 0, 0, d, 0});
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
      double dir = glm::length(glm::dvec3(g.sample_direction) -
                               glm::dvec3(c.sample_direction));
      double pdf = rel(g.sample_pdf, c.sample_pdf);
      double uv = std::max(std::abs(g.sample_uv.x - c.sample_uv.x),
                           std::abs(g.sample_uv.y - c.sample_uv.y));
      max_dir = std::max(max_dir, dir);
      max_pdf = std::max(max_pdf, pdf);
      max_uv = std::max(max_uv, uv);
      max_u = std::max(max_u, double(std::abs(g.direction_u - c.direction_u)));
      max_asin = std::max(max_asin, double(std::abs(g.direction_asin - c.direction_asin)));
      bool same_cell = g.sample_cell.x == c.sample_cell.x && g.sample_cell.y == c.sample_cell.y;
      cell_diff += !same_cell;
      bool bad = !same_cell || !(dir <= 1e-5) || !(pdf <= 1e-4) || !(uv <= 1e-5) ||
                 !(std::abs(g.direction_u - c.direction_u) <= 1e-6f) ||
                 !(std::abs(g.direction_asin - c.direction_asin) <= 1e-6f);
      // the query direction's cell and pdf
      bool same_query_cell = g.direction_cell.x == c.direction_cell.x && g.direction_cell.y == c.direction_cell.y;
      if (same_query_cell) {
        double q = rel(g.direction_pdf, c.direction_pdf);
        max_query_pdf = std::max(max_query_pdf, q);
        bad |= !(q <= 1e-4);
      } else if (near_cell_edge(env, queries[i].direction, 1e-5)) {
        ++near_edge;
      } else {
        ++query_cell_diff;
        bad = true;
      }
      if (bad && ++failed <= 3)
        ADD_FAILURE() << map.name << " query " << i << ": gpu cell " << g.sample_cell.x << ", "
                      << g.sample_cell.y << " dir " << g.sample_direction.x << ", "
                      << g.sample_direction.y << ", " << g.sample_direction.z << " pdf "
                      << g.sample_pdf << "; cpu cell " << c.sample_cell.x << ", " << c.sample_cell.y
                      << " dir " << c.sample_direction.x << ", " << c.sample_direction.y << ", "
                      << c.sample_direction.z << " pdf " << c.sample_pdf
                      << "; query cells gpu " << g.direction_cell.x << ", "
                      << g.direction_cell.y << " cpu "
                      << c.direction_cell.x << ", " << c.direction_cell.y;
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
