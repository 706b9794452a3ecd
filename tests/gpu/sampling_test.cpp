// sampling_test.cpp — the GLSL sampling module (shaders/lib/sampling.glsl,
// run by tests/shaders/sampling_test.comp on lavapipe) agrees with its C++
// twin (host/cpu/sampling.h): every function on a few thousand inputs (random
// ones and the edges 0, 0.5, 1 - 2^-24, the poles), each result within 1e-6
// of its scale or a few ulps. The largest differences are printed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu/query_kernel.h"

#include "cpu/sampling.h"
#include "gpu/buffer.h"
#include "gpu/context.h"

using namespace vkray;
using glm::vec2;
using glm::vec3;
using glm::vec4;

namespace {
/// The kernel's std430 records (tests/shaders/sampling_test.comp).
struct Query {
  vec4 u;           // xy = u, zw = a film offset for the filter pdfs (also erf's x)
  vec4 params;      // x = filter radius, y = sigma, z = exponent, w = cos_theta_max
  vec4 normal;      // xyz = unit n, w = cos(theta) for the pdfs (also erf_inv's x)
  glm::uvec4 index; // x = sample index, y = sample count
};
struct Answer {
  vec4 v[13];
};
static_assert(sizeof(Query) == 64 && sizeof(Answer) == 208);

/// The C++ twin of the kernel's main().
Answer cpu_answer(const Query& q) {
  vec2 u(q.u), p(q.u.z, q.u.w);
  float radius = q.params.x, sigma = q.params.y, exponent = q.params.z, cos_max = q.params.w;
  vec3 n(q.normal);
  float cos_theta = q.normal.w;
  vec3 t, b;
  cpu::make_frame(n, t, b);
  glm::uvec2 grid = cpu::stratified_grid(q.index.y);
  return {
      {vec4(cpu::stratified_sample(q.index.x, q.index.y, u),
            cpu::grid_sample(q.index.x, q.index.y)),
       vec4(cpu::sample_box_filter(u, radius), cpu::sample_tent_filter(u, radius)),
       vec4(cpu::sample_gaussian_filter(u, sigma, radius), cpu::sample_uniform_disk_concentric(u)),
       vec4(cpu::sample_cosine_hemisphere(u), cpu::cosine_hemisphere_pdf(cos_theta)),
       vec4(cpu::sample_power_cosine(u, exponent), cpu::power_cosine_pdf(cos_theta, exponent)),
       vec4(cpu::sample_uniform_sphere(u), cpu::uniform_sphere_pdf()),
       vec4(cpu::sample_uniform_cone(u, cos_max), cpu::uniform_cone_pdf(cos_max)),
       vec4(cpu::sample_uniform_triangle(u), cpu::sample_thin_lens(u, radius)),
       vec4(t, cpu::box_filter_pdf(p, radius)), vec4(b, cpu::tent_filter_pdf(p, radius)),
       vec4(cpu::to_world(vec3(p, cos_theta), n), cpu::gaussian_filter_pdf(p, sigma, radius)),
       vec4(cpu::erf_approx(p.x), cpu::erf_inv(cos_theta), float(grid.x), float(grid.y)),
       vec4(cpu::concentric_polar(u), cpu::sample_expm1(0.6f * p.y / radius),
            cpu::sample_log(u.x))}};
}

/// Distance in units in the last place between two finite floats.
int64_t ulps(float a, float b) {
  auto ordered = [](float x) {
    int32_t i;
    std::memcpy(&i, &x, 4);
    return i < 0 ? int64_t(INT32_MIN) - i : int64_t(i);
  };
  return std::abs(ordered(a) - ordered(b));
}

/// One compared result: components [first, first + size) of slot `slot`,
/// measured against max(|cpu|, scale) (the domain's size for directions and
/// points in [0,1)^2, 0 for values judged relative to themselves). It passes
/// within 1e-6 of that, or within `ulps` (4 when null) of the float.
struct Field {
  const char* name;
  int slot, first, size;
  float scale;
  double (*ulps)(const Query&) = nullptr;
};
/// exp's error grows with its argument x (Vulkan's bound: 3 + 2|x| ulps): the
/// Gaussian's two exp(-s^2 / 2); the Phong pdf's exp(n ln cos), where each
/// ulp of ln cos (a few on lavapipe) also becomes |x| ulps of the result.
double gaussian_ulps(const Query& q) {
  double sx = q.u.z / q.params.y, sy = q.u.w / q.params.y;
  return 8 + sx * sx + sy * sy;
}
double power_cosine_ulps(const Query& q) {
  return 8 + 8 * q.params.z * std::abs(std::log(std::max(double(q.normal.w), 1e-30)));
}
const Field fields[] = {
    {"stratified_sample", 0, 0, 2, 1},
    {"grid_sample", 0, 2, 2, 1},
    {"sample_box_filter", 1, 0, 2, 0},
    {"sample_tent_filter", 1, 2, 2, 0},
    {"sample_gaussian_filter", 2, 0, 2, 0},
    {"sample_uniform_disk_conc.", 2, 2, 2, 1},
    {"sample_cosine_hemisphere", 3, 0, 3, 1},
    {"cosine_hemisphere_pdf", 3, 3, 1, 0},
    {"sample_power_cosine", 4, 0, 3, 1},
    {"power_cosine_pdf", 4, 3, 1, 0, power_cosine_ulps},
    {"sample_uniform_sphere", 5, 0, 3, 1},
    {"uniform_sphere_pdf", 5, 3, 1, 0},
    {"sample_uniform_cone", 6, 0, 3, 1},
    {"uniform_cone_pdf", 6, 3, 1, 0},
    {"sample_uniform_triangle", 7, 0, 2, 1},
    {"sample_thin_lens", 7, 2, 2, 0},
    {"make_frame t", 8, 0, 3, 1},
    {"box_filter_pdf", 8, 3, 1, 0},
    {"make_frame b", 9, 0, 3, 1},
    {"tent_filter_pdf", 9, 3, 1, 0},
    {"to_world", 10, 0, 3, 1},
    {"gaussian_filter_pdf", 10, 3, 1, 0, gaussian_ulps},
    {"erf_approx (absolute)", 11, 0, 1, 1},
    {"erf_inv", 11, 1, 1, 0},
    {"stratified_grid", 11, 2, 2, 1},
    {"concentric_polar", 12, 0, 2, 1},
    {"sample_expm1", 12, 2, 1, 0},
    {"sample_log", 12, 3, 1, 0},
};

/// The queries: random u, parameters and normals, with the edges of u and
/// the poles among them.
std::vector<Query> make_queries() {
  std::mt19937 rng(17);
  auto uni = [&] { return float(rng() >> 8u) * (1.0f / 16777216.0f); };
  const float edges[] = {0.0f, 0.5f, cpu::sample_one_minus_epsilon, 0.25f, 0.75f};
  const vec3 poles[] = {{0, 0, 1}, {0, 0, -1}, {1e-4f, 0, -1}, {0, -1e-4f, 1}, {1, 0, 0}};
  std::vector<Query> queries;
  for (int k = 0; k < 4096; ++k) {
    vec2 u(uni(), uni());
    if (k < 25) u = vec2(edges[k % 5], edges[k / 5]);
    float radius = 0.5f + 2 * uni();
    vec2 p = (2.0f * vec2(uni(), uni()) - 1.0f) * (1.25f * radius);
    float sigma = 0.25f + 0.75f * uni();
    float exponent = std::exp(std::log(1000.0f) * uni());
    float cos_max = -1 + 1.9999f * uni();
    vec3 n = cpu::sample_uniform_sphere(vec2(uni(), uni()));
    if (k % 64 < 5) n = glm::normalize(poles[k % 64]);
    float cos_theta = 2 * uni() - 1;
    uint32_t count = 1 + rng() % 256, index = rng() % (2 * count);
    queries.push_back({vec4(u, p), vec4(radius, sigma, exponent, cos_max), vec4(n, cos_theta),
                       glm::uvec4(index, count, 0, 0)});
  }
  return queries;
}
} // namespace

TEST(GpuSampling, MatchesCppTwin) {
  std::vector<Query> queries = make_queries();
  gpu::Context ctx({.device = "lavapipe", .validate = true});
  std::vector<Answer> answers = test::run_query_kernel<Answer>(ctx, "sampling_test", queries);
  ASSERT_EQ(answers.size(), queries.size());

  std::printf("[ gpu samp ] %zu queries; per function: max |gpu - cpu|, relative, ulps, "
              "bit-equal\n",
              queries.size());
  for (const Field& f : fields) {
    double max_abs = 0, max_rel = 0;
    int64_t max_ulps = 0;
    size_t equal = 0, failed = 0;
    for (size_t i = 0; i < queries.size(); ++i) {
      Answer c = cpu_answer(queries[i]);
      const vec4 &gv = answers[i].v[f.slot], &cv = c.v[f.slot];
      double diff = 0, ref = f.scale;
      int64_t ulp = 0;
      for (int k = f.first; k < f.first + f.size; ++k) {
        ASSERT_TRUE(std::isfinite(gv[k])) << f.name << " query " << i;
        // a GPU may flush denormals: below 1e-30 counts as 0
        float g = std::abs(gv[k]) < 1e-30f ? 0.0f : gv[k];
        float e = std::abs(cv[k]) < 1e-30f ? 0.0f : cv[k];
        diff = std::max(diff, std::abs(double(g) - double(e)));
        ref = std::max(ref, std::abs(double(e)));
        ulp = std::max(ulp, ulps(g, e));
      }
      double rel = ref > 0 ? diff / ref : 0;
      max_abs = std::max(max_abs, diff);
      max_rel = std::max(max_rel, rel);
      max_ulps = std::max(max_ulps, ulp);
      equal += diff == 0;
      double allowed = f.ulps ? f.ulps(queries[i]) : 4;
      if (rel > 1e-6 && double(ulp) > allowed && ++failed <= 3)
        ADD_FAILURE() << f.name << " query " << i << ": gpu " << gv[f.first] << " cpu "
                      << cv[f.first] << " (relative " << rel << ", " << ulp << " ulps, " << allowed
                      << " allowed)";
    }
    std::printf("[ gpu samp ] %-26s %9.3g %9.3g %6lld %5zu/%zu\n", f.name, max_abs, max_rel,
                (long long)max_ulps, equal, queries.size());
    EXPECT_EQ(failed, 0u) << f.name;
  }
  EXPECT_EQ(ctx.validation_message_count(), 0u);
}
