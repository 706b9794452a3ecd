// sampling_test.cpp — the GLSL sampling module (shaders/lib/sampling.glsl,
// run by tests/shaders/sampling_test.comp on lavapipe) agrees with its C++
// twin (host/cpu/sampling.h): every function on a few thousand inputs (random
// ones and the edges 0, 0.5, 1 - 2^-24, the poles), each result within 1e-6
// of its scale or a few ulps. The largest differences are printed.
#include <algorithm>
#include <cmath>
#include <cstddef>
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
  vec2 u;
  vec2 film_offset;    // for the filter pdfs (its x also erf's x)
  float radius;        // of the filters and the lens
  float sigma;
  float exponent;
  float cos_theta_max;
  vec3 normal;         // unit
  float cos_theta;     // for the pdfs (also erf_inv's x)
  uint32_t sample_index;
  uint32_t sample_count;
  uint32_t unused0;
  uint32_t unused1;
};
struct Answer {
  vec2 stratified_sample;
  vec2 grid_sample;
  vec2 sample_box_filter;
  vec2 sample_tent_filter;
  vec2 sample_gaussian_filter;
  vec2 sample_uniform_disk_concentric;
  vec3 sample_cosine_hemisphere;
  float cosine_hemisphere_pdf;
  vec3 sample_power_cosine;
  float power_cosine_pdf;
  vec3 sample_uniform_sphere;
  float uniform_sphere_pdf;
  vec3 sample_uniform_cone;
  float uniform_cone_pdf;
  vec2 sample_uniform_triangle;
  vec2 sample_thin_lens;
  vec3 frame_t;        // make_frame's t and b
  float box_filter_pdf;
  vec3 frame_b;
  float tent_filter_pdf;
  vec3 to_world;
  float gaussian_filter_pdf;
  float erf_approx;
  float erf_inv;
  vec2 stratified_grid;
  vec2 concentric_polar;
  float sample_expm1;
  float sample_log;
};
static_assert(sizeof(Query) == 64 && sizeof(Answer) == 208);

/// The floats of an answer, in the order of its fields.
const float* floats(const Answer& a) { return &a.stratified_sample.x; }

/// The C++ twin of the kernel's main().
Answer cpu_answer(const Query& q) {
  vec2 u = q.u, p = q.film_offset;
  float radius = q.radius, sigma = q.sigma;
  vec3 n = q.normal;
  float cos_theta = q.cos_theta;
  vec3 t, b;
  cpu::make_frame(n, t, b);
  Answer a;
  a.stratified_sample = cpu::stratified_sample(q.sample_index, q.sample_count, u);
  a.grid_sample = cpu::grid_sample(q.sample_index, q.sample_count);
  a.sample_box_filter = cpu::sample_box_filter(u, radius);
  a.sample_tent_filter = cpu::sample_tent_filter(u, radius);
  a.sample_gaussian_filter = cpu::sample_gaussian_filter(u, sigma, radius);
  a.sample_uniform_disk_concentric = cpu::sample_uniform_disk_concentric(u);
  a.sample_cosine_hemisphere = cpu::sample_cosine_hemisphere(u);
  a.cosine_hemisphere_pdf = cpu::cosine_hemisphere_pdf(cos_theta);
  a.sample_power_cosine = cpu::sample_power_cosine(u, q.exponent);
  a.power_cosine_pdf = cpu::power_cosine_pdf(cos_theta, q.exponent);
  a.sample_uniform_sphere = cpu::sample_uniform_sphere(u);
  a.uniform_sphere_pdf = cpu::uniform_sphere_pdf();
  a.sample_uniform_cone = cpu::sample_uniform_cone(u, q.cos_theta_max);
  a.uniform_cone_pdf = cpu::uniform_cone_pdf(q.cos_theta_max);
  a.sample_uniform_triangle = cpu::sample_uniform_triangle(u);
  a.sample_thin_lens = cpu::sample_thin_lens(u, radius);
  a.frame_t = t;
  a.box_filter_pdf = cpu::box_filter_pdf(p, radius);
  a.frame_b = b;
  a.tent_filter_pdf = cpu::tent_filter_pdf(p, radius);
  a.to_world = cpu::to_world(vec3(p, cos_theta), n);
  a.gaussian_filter_pdf = cpu::gaussian_filter_pdf(p, sigma, radius);
  a.erf_approx = cpu::erf_approx(p.x);
  a.erf_inv = cpu::erf_inv(cos_theta);
  a.stratified_grid = vec2(cpu::stratified_grid(q.sample_count));
  a.concentric_polar = cpu::concentric_polar(u);
  a.sample_expm1 = cpu::sample_expm1(0.6f * p.y / radius);
  a.sample_log = cpu::sample_log(u.x);
  return a;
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

/// One compared result: `size` floats of the answer from field `first`,
/// measured against max(|cpu|, scale) (the domain's size for directions and
/// points in [0,1)^2, 0 for values judged relative to themselves). It passes
/// within 1e-6 of that, or within `ulps` (4 when null) of the float.
struct Field {
  const char* name;
  size_t first; // index of the field's first float in the Answer
  int size;
  float scale;
  double (*ulps)(const Query&) = nullptr;
};
/// exp's error grows with its argument x (Vulkan's bound: 3 + 2|x| ulps): the
/// Gaussian's two exp(-s^2 / 2); the Phong pdf's exp(n ln cos), where each
/// ulp of ln cos (a few on lavapipe) also becomes |x| ulps of the result.
double gaussian_ulps(const Query& q) {
  double sx = q.film_offset.x / q.sigma, sy = q.film_offset.y / q.sigma;
  return 8 + sx * sx + sy * sy;
}
double power_cosine_ulps(const Query& q) {
  return 8 + 8 * q.exponent * std::abs(std::log(std::max(double(q.cos_theta), 1e-30)));
}
const Field fields[] = {
    {"stratified_sample", offsetof(Answer, stratified_sample) / 4, 2, 1},
    {"grid_sample", offsetof(Answer, grid_sample) / 4, 2, 1},
    {"sample_box_filter", offsetof(Answer, sample_box_filter) / 4, 2, 0},
    {"sample_tent_filter", offsetof(Answer, sample_tent_filter) / 4, 2, 0},
    {"sample_gaussian_filter", offsetof(Answer, sample_gaussian_filter) / 4, 2, 0},
    {"sample_uniform_disk_conc.", offsetof(Answer, sample_uniform_disk_concentric) / 4, 2, 1},
    {"sample_cosine_hemisphere", offsetof(Answer, sample_cosine_hemisphere) / 4, 3, 1},
    {"cosine_hemisphere_pdf", offsetof(Answer, cosine_hemisphere_pdf) / 4, 1, 0},
    {"sample_power_cosine", offsetof(Answer, sample_power_cosine) / 4, 3, 1},
    {"power_cosine_pdf", offsetof(Answer, power_cosine_pdf) / 4, 1, 0, power_cosine_ulps},
    {"sample_uniform_sphere", offsetof(Answer, sample_uniform_sphere) / 4, 3, 1},
    {"uniform_sphere_pdf", offsetof(Answer, uniform_sphere_pdf) / 4, 1, 0},
    {"sample_uniform_cone", offsetof(Answer, sample_uniform_cone) / 4, 3, 1},
    {"uniform_cone_pdf", offsetof(Answer, uniform_cone_pdf) / 4, 1, 0},
    {"sample_uniform_triangle", offsetof(Answer, sample_uniform_triangle) / 4, 2, 1},
    {"sample_thin_lens", offsetof(Answer, sample_thin_lens) / 4, 2, 0},
    {"make_frame t", offsetof(Answer, frame_t) / 4, 3, 1},
    {"box_filter_pdf", offsetof(Answer, box_filter_pdf) / 4, 1, 0},
    {"make_frame b", offsetof(Answer, frame_b) / 4, 3, 1},
    {"tent_filter_pdf", offsetof(Answer, tent_filter_pdf) / 4, 1, 0},
    {"to_world", offsetof(Answer, to_world) / 4, 3, 1},
    {"gaussian_filter_pdf", offsetof(Answer, gaussian_filter_pdf) / 4, 1, 0, gaussian_ulps},
    {"erf_approx (absolute)", offsetof(Answer, erf_approx) / 4, 1, 1},
    {"erf_inv", offsetof(Answer, erf_inv) / 4, 1, 0},
    {"stratified_grid", offsetof(Answer, stratified_grid) / 4, 2, 1},
    {"concentric_polar", offsetof(Answer, concentric_polar) / 4, 2, 1},
    {"sample_expm1", offsetof(Answer, sample_expm1) / 4, 1, 0},
    {"sample_log", offsetof(Answer, sample_log) / 4, 1, 0},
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
    queries.push_back({u, p, radius, sigma, exponent, cos_max, n, cos_theta, index, count, 0, 0});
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
      const float *gv = floats(answers[i]), *cv = floats(c);
      double diff = 0, ref = f.scale;
      int64_t ulp = 0;
      for (size_t k = f.first; k < f.first + size_t(f.size); ++k) {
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
