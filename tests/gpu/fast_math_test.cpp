// fast_math_test.cpp — the GLSL polynomials of shaders/lib/fast_math.glsl,
// run by tests/shaders/fast_math_test.comp on lavapipe, keep the error bounds
// that tests/cpu/fast_math_test.cpp asserts for the C++ twin (against the C
// library, on the same grids) and agree with the twin to a few float ulps.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "gpu/query_kernel.h"

#include "core/fast_math.h"
#include "cpu/fast_math_grid.h"
#include "gpu/context.h"

using namespace vkray;
using glm::vec4;
using test::FastMathBounds;

namespace {
/// The kernel's std430 records (tests/shaders/fast_math_test.comp).
struct Query {
  float atan2_y; // atan2's (y, x)
  float atan2_x;
  float atan_x;
  float asin_x; // asin's and acos's x
};
struct Answer {
  float atan2;
  float atan;
  float asin;
  float acos;
};
static_assert(sizeof(Query) == 16 && sizeof(Answer) == 16);

/// One query per atan2 pair; the atan and asin/acos grids ride along, cycled.
std::vector<Query> make_queries() {
  auto pairs = test::fast_math_atan2_grid();
  std::vector<float> atan_x = test::fast_math_atan_grid();
  std::vector<float> asin_x = test::fast_math_grid(-1, 1, 200001);
  size_t n = std::max({pairs.size(), atan_x.size(), asin_x.size()});
  std::vector<Query> queries;
  for (size_t i = 0; i < n; ++i) {
    auto [y, x] = pairs[i % pairs.size()];
    queries.push_back({y, x, atan_x[i % atan_x.size()], asin_x[i % asin_x.size()]});
  }
  return queries;
}
} // namespace

TEST(GpuFastMath, WithinTheBoundsAndMatchesCppTwin) {
  std::vector<Query> queries = make_queries();
  gpu::Context ctx({.device = "lavapipe", .validate = true});
  std::vector<Answer> answers = test::run_query_kernel<Answer>(ctx, "fast_math_test", queries);
  ASSERT_EQ(answers.size(), queries.size());
  double to_std[4] = {0, 0, 0, 0}, to_cpu[4] = {0, 0, 0, 0};
  for (size_t i = 0; i < queries.size(); ++i) {
    const Query& q = queries[i];
    const Answer& a = answers[i];
    double exact[4] = {std::atan2(double(q.atan2_y), double(q.atan2_x)), std::atan(double(q.atan_x)),
                       std::asin(double(q.asin_x)), std::acos(double(q.asin_x))};
    float cpu[4] = {cpu::fast_atan2(q.atan2_y, q.atan2_x), cpu::fast_atan(q.atan_x),
                    cpu::fast_asin(q.asin_x), cpu::fast_acos(q.asin_x)};
    float g[4] = {a.atan2, a.atan, a.asin, a.acos};
    for (int k = 0; k < 4; ++k) {
      to_std[k] = std::max(to_std[k], std::abs(double(g[k]) - exact[k]));
      to_cpu[k] = std::max(to_cpu[k], std::abs(double(g[k]) - double(cpu[k])));
    }
  }
  std::printf("[ gpu fast_math ] %zu queries; max |gpu - std| atan2 %.3g, atan %.3g, asin %.3g, "
              "acos %.3g; max |gpu - cpu| %.3g, %.3g, %.3g, %.3g\n",
              queries.size(), to_std[0], to_std[1], to_std[2], to_std[3], to_cpu[0], to_cpu[1],
              to_cpu[2], to_cpu[3]);
  EXPECT_LE(to_std[0], FastMathBounds::atan2);
  EXPECT_LE(to_std[1], FastMathBounds::atan);
  EXPECT_LE(to_std[2], FastMathBounds::asin);
  EXPECT_LE(to_std[3], FastMathBounds::acos);
  for (int k = 0; k < 4; ++k) EXPECT_LE(to_cpu[k], 1e-6) << "function " << k;
  EXPECT_EQ(ctx.validation_message_count(), 0u);
}
