// bsdf_test.cpp — the GLSL BSDFs (shaders/lib/bsdf.glsl, run by
// tests/shaders/bsdf_test.comp on lavapipe) agree with their C++ twin
// (host/cpu/bsdf.h): bsdf_eval, bsdf_pdf and bsdf_sample on a few thousand
// random (config, wo, wi, u) over every type, wo and wi on both sides.
// Values agree within a relative 1e-4 (directions within 1e-4); the largest
// differences are printed.
#include <algorithm>
#include <cmath>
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
  vec4 albedo;   // w = exponent
  vec4 specular; // w = alpha
  vec4 eta;      // w = ior
  vec4 k;        // w = metallic
  vec4 wo;       // w = sigma
  vec4 wi;       // w = u_lobe
  vec4 u;        // xy = u
  glm::uvec4 type;
};
struct Answer {
  vec4 eval_pdf;      // xyz = bsdf_eval, w = bsdf_pdf
  vec4 sample_wi;     // xyz = wi, w = pdf
  vec4 sample_weight; // xyz = weight, w = delta
  vec4 flags;         // x = bsdf_is_delta, y = bsdf_has_transmission
};
static_assert(sizeof(Query) == 128 && sizeof(Answer) == 64);

cpu::Bsdf to_bsdf(const Query& q) {
  cpu::Bsdf b;
  b.type = q.type.x;
  b.albedo = vec3(q.albedo);
  b.specular = vec3(q.specular);
  b.exponent = q.albedo.w;
  b.alpha = q.specular.w;
  b.ior = q.eta.w;
  b.eta = vec3(q.eta);
  b.k = vec3(q.k);
  b.metallic = q.k.w;
  b.sigma = q.wo.w;
  return b;
}

/// The C++ twin of the kernel's main().
Answer cpu_answer(const Query& q) {
  cpu::Bsdf b = to_bsdf(q);
  vec3 wo(q.wo), wi(q.wi);
  cpu::BsdfSample s = cpu::bsdf_sample(b, wo, q.wi.w, vec2(q.u));
  return {vec4(cpu::bsdf_eval(b, wo, wi), cpu::bsdf_pdf(b, wo, wi)), vec4(s.wi, s.pdf),
          vec4(s.weight, s.delta ? 1.0f : 0.0f),
          vec4(cpu::bsdf_is_delta(b) ? 1.0f : 0.0f, cpu::bsdf_has_transmission(b) ? 1.0f : 0.0f,
               0, 0)};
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
    queries.push_back({vec4(kd, exponent), vec4(ks, alpha), vec4(eta, ior), vec4(k, metallic),
                       vec4(wo, sigma), vec4(wi, u_lobe), vec4(u, 0, 0),
                       glm::uvec4(type, 0, 0, 0)});
  }
  return queries;
}

/// max |a - b| over the first n components, relative to max(|b|, scale).
double relative(const vec4& a, const vec4& b, int first, int n, double scale) {
  double diff = 0, ref = scale;
  for (int i = first; i < first + n; ++i) {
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
    int slot, first, size;
    double scale; // absolute floor of the reference: 1 for unit directions
  };
  const Field fields[] = {
      {"bsdf_eval", 0, 0, 3, 0},      {"bsdf_pdf", 0, 3, 1, 0},
      {"bsdf_sample wi", 1, 0, 3, 1}, {"bsdf_sample pdf", 1, 3, 1, 0},
      {"bsdf_sample weight", 2, 0, 3, 0}, {"bsdf_sample delta", 2, 3, 1, 1},
      {"bsdf_is_delta etc.", 3, 0, 2, 1},
  };
  std::printf("[ gpu bsdf ] %zu queries; per field: max relative difference (query, type)\n",
              queries.size());
  for (const Field& f : fields) {
    double worst = 0;
    size_t worst_i = 0, failed = 0;
    for (size_t i = 0; i < queries.size(); ++i) {
      Answer c = cpu_answer(queries[i]);
      const vec4* g = &answers[i].eval_pdf;
      const vec4* e = &c.eval_pdf;
      for (int k = f.first; k < f.first + f.size; ++k)
        ASSERT_TRUE(std::isfinite(g[f.slot][k])) << f.name << " query " << i;
      double rel = relative(g[f.slot], e[f.slot], f.first, f.size, f.scale);
      if (rel > worst) worst = rel, worst_i = i;
      if (rel > 1e-4 && ++failed <= 3)
        ADD_FAILURE() << f.name << " query " << i << " type " << queries[i].type.x << ": gpu "
                      << g[f.slot][f.first] << " cpu " << e[f.slot][f.first] << " (relative "
                      << rel << ")";
    }
    std::printf("[ gpu bsdf ] %-20s %10.3g (query %zu, type %u)\n", f.name, worst, worst_i,
                queries[worst_i].type.x);
    EXPECT_EQ(failed, 0u) << f.name;
  }
  // the queries reach every lobe: nonzero values, valid samples, delta samples per type
  for (uint32_t type = 0; type < BSDF_TYPE_COUNT; ++type) {
    size_t evals = 0, samples = 0, deltas = 0;
    for (size_t i = 0; i < queries.size(); ++i) {
      if (queries[i].type.x != type) continue;
      Answer c = cpu_answer(queries[i]);
      evals += c.eval_pdf.w > 0;
      samples += c.sample_wi.w > 0 && c.sample_weight.w == 0;
      deltas += c.sample_weight.w != 0;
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
