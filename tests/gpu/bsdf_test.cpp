// bsdf_test.cpp — the GLSL BSDFs (shaders/lib/bsdf.glsl, run by
// tests/shaders/bsdf_test.comp on lavapipe) agree with their C++ twin
// (host/cpu/bsdf.h): bsdf_eval, bsdf_pdf and bsdf_sample on a few thousand
// random (config, wo, wi, u) over every type, wo and wi on both sides.
// Values agree within a relative 1e-4 (directions within 1e-4); the largest
// differences are printed.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu/query_kernel.h"

#include "cpu/bsdf.h"
#include "cpu/sampling.h"
#include "gpu/context.h"

using namespace vkray;
using glm::vec2;
using glm::vec3;
using glm::vec4;

namespace {
/// The kernel's std430 records (tests/shaders/bsdf_test.comp).
struct Query {
  vec3 albedo;
  float exponent;
  vec3 specular;
  float alpha;
  vec3 eta;
  float ior;
  vec3 k;
  float metallic;
  vec3 wo;
  float sigma;
  vec3 wi;
  float u_lobe;
  vec2 u;
  uint32_t type; // BSDF_*
  uint32_t unused0;
};
struct Answer {
  vec3 eval; // bsdf_eval
  float pdf; // bsdf_pdf
  vec3 sample_wi; // bsdf_sample
  float sample_pdf;
  vec3 sample_weight;
  float sample_delta; // 1 for a delta sample
  float is_delta;     // bsdf_is_delta
  float has_transmission; // bsdf_has_transmission
  float unused0;
  float unused1;
};
static_assert(sizeof(Query) == 112 && sizeof(Answer) == 64);

cpu::Bsdf to_bsdf(const Query& q) {
  cpu::Bsdf b;
  b.type = q.type;
  b.albedo = q.albedo;
  b.specular = q.specular;
  b.exponent = q.exponent;
  b.alpha = q.alpha;
  b.ior = q.ior;
  b.eta = q.eta;
  b.k = q.k;
  b.metallic = q.metallic;
  b.sigma = q.sigma;
  return b;
}

/// The C++ twin of the kernel's main().
Answer cpu_answer(const Query& q) {
  cpu::Bsdf b = to_bsdf(q);
  cpu::BsdfSample s = cpu::bsdf_sample(b, q.wo, q.u_lobe, q.u);
  Answer a{};
  a.eval = cpu::bsdf_eval(b, q.wo, q.wi);
  a.pdf = cpu::bsdf_pdf(b, q.wo, q.wi);
  a.sample_wi = s.wi;
  a.sample_pdf = s.pdf;
  a.sample_weight = s.weight;
  a.sample_delta = s.delta ? 1.0f : 0.0f;
  a.is_delta = cpu::bsdf_is_delta(b) ? 1.0f : 0.0f;
  a.has_transmission = cpu::bsdf_has_transmission(b) ? 1.0f : 0.0f;
  return a;
}

/// Random configurations of every type, smooth ones among them.
std::vector<Query> make_queries() {
  std::mt19937 rng(23);
  auto uni = [&] { return float(rng() >> 8u) * (1.0f / 16777216.0f); };
  auto colour = [&] { return vec3(uni(), uni(), uni()); };
  std::vector<Query> queries;
  for (int n = 0; n < 8192; ++n) {
    uint32_t type = uint32_t(n) % BSDF_TYPE_COUNT;
    vec3 kd = 0.5f * colour(), ks = 0.5f * colour();
    float exponent = std::exp(std::log(200.0f) * uni());
    float alpha = 0.02f + 0.98f * uni() * uni();
    if ((n / 8) % 16 == 0) alpha = 0.0f; // smooth conductor and rough dielectric
    float ior = 1.1f + uni();
    vec3 eta = 0.1f + 2.0f * colour(), k = 1.0f + 4.0f * colour();
    float metallic = n % 3 == 0 ? 1.0f : uni(), sigma = uni();
    vec3 wo = cpu::sample_uniform_sphere(vec2(uni(), uni()));
    vec3 wi = cpu::sample_uniform_sphere(vec2(uni(), uni()));
    // keep wo off the exact horizon, where the pdfs divide by wo.z
    if (std::abs(wo.z) < 1e-2f) wo = glm::normalize(vec3(wo.x, wo.y, wo.z < 0 ? -1e-2f : 1e-2f));
    float u_lobe = uni();
    vec2 u(uni(), uni());
    queries.push_back({kd, exponent, ks, alpha, eta, ior, k, metallic, wo, sigma, wi, u_lobe, u,
                       type, 0});
  }
  return queries;
}

/// The floats of an answer, in the order of its fields.
const float* floats(const Answer& a) { return &a.eval.x; }

/// max |a - b| over n floats of two answers from `first`, relative to max(|b|, scale).
double relative(const float* a, const float* b, size_t first, int n, double scale) {
  double diff = 0, ref = scale;
  for (size_t i = first; i < first + size_t(n); ++i) {
    diff = std::max(diff, std::abs(double(a[i]) - double(b[i])));
    ref = std::max(ref, std::abs(double(b[i])));
  }
  return diff / ref;
}
} // namespace

TEST(GpuBsdf, MatchesCppTwin) {
  std::vector<Query> queries = make_queries();
  gpu::Context ctx({.device = "lavapipe", .validate = true});
  std::vector<Answer> answers = test::run_query_kernel<Answer>(ctx, "bsdf_test", queries);
  ASSERT_EQ(answers.size(), queries.size());

  struct Field {
    const char* name;
    size_t first; // index of the field's first float in the Answer
    int size;
    double scale; // absolute floor of the reference: 1 for unit directions
  };
  constexpr size_t F = sizeof(float);
  const Field fields[] = {
      {"bsdf_eval", offsetof(Answer, eval) / F, 3, 0},
      {"bsdf_pdf", offsetof(Answer, pdf) / F, 1, 0},
      {"bsdf_sample wi", offsetof(Answer, sample_wi) / F, 3, 1},
      {"bsdf_sample pdf", offsetof(Answer, sample_pdf) / F, 1, 0},
      {"bsdf_sample weight", offsetof(Answer, sample_weight) / F, 3, 0},
      {"bsdf_sample delta", offsetof(Answer, sample_delta) / F, 1, 1},
      {"bsdf_is_delta etc.", offsetof(Answer, is_delta) / F, 2, 1},
  };
  std::printf("[ gpu bsdf ] %zu queries; per field: max relative difference (query, type)\n",
              queries.size());
  for (const Field& f : fields) {
    double worst = 0;
    size_t worst_i = 0, failed = 0;
    for (size_t i = 0; i < queries.size(); ++i) {
      Answer c = cpu_answer(queries[i]);
      const float* g = floats(answers[i]);
      const float* e = floats(c);
      for (size_t k = f.first; k < f.first + size_t(f.size); ++k)
        ASSERT_TRUE(std::isfinite(g[k])) << f.name << " query " << i;
      double rel = relative(g, e, f.first, f.size, f.scale);
      if (rel > worst) worst = rel, worst_i = i;
      if (rel > 1e-4 && ++failed <= 3)
        ADD_FAILURE() << f.name << " query " << i << " type " << queries[i].type << ": gpu "
                      << g[f.first] << " cpu " << e[f.first] << " (relative "
                      << rel << ")";
    }
    std::printf("[ gpu bsdf ] %-20s %10.3g (query %zu, type %u)\n", f.name, worst, worst_i,
                queries[worst_i].type);
    EXPECT_EQ(failed, 0u) << f.name;
  }
  // the queries reach every lobe: nonzero values, valid samples, delta samples per type
  for (uint32_t type = 0; type < BSDF_TYPE_COUNT; ++type) {
    size_t evals = 0, samples = 0, deltas = 0;
    for (size_t i = 0; i < queries.size(); ++i) {
      if (queries[i].type != type) continue;
      Answer c = cpu_answer(queries[i]);
      evals += c.pdf > 0;
      samples += c.sample_pdf > 0 && c.sample_delta == 0;
      deltas += c.sample_delta != 0;
    }
    std::printf("[ gpu bsdf ] type %u: %zu nonzero pdfs, %zu non-delta and %zu delta samples\n",
                type, evals, samples, deltas);
    if (type != BSDF_DIELECTRIC) {
      EXPECT_GT(evals, 200u) << "type " << type;
      EXPECT_GT(samples, 500u) << "type " << type;
    }
    if (type == BSDF_CONDUCTOR || type == BSDF_ROUGH_DIELECTRIC) {
      EXPECT_GT(deltas, 20u) << "type " << type << ": smooth ones";
    }
  }
  EXPECT_EQ(ctx.validation_message_count(), 0u);
}
