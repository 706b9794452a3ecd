// motion_test.cpp — the GLSL motion module (shaders/lib/motion.glsl, run by
// tests/shaders/motion_test.comp on lavapipe) agrees with its C++ twin
// (host/core/motion.h): world-to-object and object-to-world rows and the
// slerped rotation of random motions (turns up to 180 degrees, nearly still
// ones on the nlerp branch, changing stretches) at random times, the clamped
// ones outside [0, 1] among them. Each row is compared relative to its size.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "gpu/query_kernel.h"

#include "core/motion.h"
#include "gpu/context.h"
#include "render/motion.h"

using namespace vkray;
using glm::vec3;
using glm::vec4;

namespace {
/// The kernel's std430 records (tests/shaders/motion_test.comp).
struct Query {
  MotionData motion;
  float time;
  uint32_t unused0;
  uint32_t unused1;
  uint32_t unused2;
};
struct Answer {
  vec4 world_to_object[3];
  vec4 object_to_world[3];
  vec4 rotation;
};
static_assert(sizeof(Query) == 176 && sizeof(Answer) == 112);

Answer cpu_answer(const Query& q) {
  Answer a;
  vec4* to_object = a.world_to_object;
  vec4* to_world = a.object_to_world;
  cpu::motion_world_to_object(q.motion, q.time, to_object[0], to_object[1], to_object[2]);
  cpu::motion_object_to_world(q.motion, q.time, to_world[0], to_world[1], to_world[2]);
  a.rotation = cpu::motion_slerp(q.motion.rotation[0], q.motion.rotation[1],
                                 std::clamp(q.time, 0.0f, 1.0f));
  return a;
}

glm::mat4 random_transform(std::mt19937& rng, float max_angle) {
  std::uniform_real_distribution<float> u(-1, 1), scale(0.3f, 3.0f);
  vec3 axis = glm::normalize(vec3(u(rng), u(rng), u(rng)) + vec3(1e-4f));
  glm::mat4 m = glm::translate(glm::mat4(1), 5.0f * vec3(u(rng), u(rng), u(rng)));
  m = glm::rotate(m, max_angle * u(rng), axis);
  return glm::scale(m, vec3(scale(rng), scale(rng), scale(rng)));
}

std::vector<Query> make_queries() {
  std::mt19937 rng(29);
  std::uniform_real_distribution<float> time(-0.25f, 1.25f), small(-1e-3f, 1e-3f);
  std::vector<Query> queries;
  for (int k = 0; k < 4096; ++k) {
    glm::mat4 start = random_transform(rng, 3.14f), end;
    switch (k % 4) {
    case 0: end = random_transform(rng, 3.14f); break;                 // anything
    case 1: end = glm::translate(glm::mat4(1), vec3(1, 2, 3)) * start; break; // a velocity
    case 2: end = start * glm::rotate(glm::mat4(1), small(rng), vec3(0, 1, 0)); break; // nlerp
    default: end = start * glm::rotate(glm::mat4(1), 1.0f, vec3(1, 0, 0)); break;
    }
    float t = k < 16 ? float(k % 4) / 3.0f : time(rng);
    queries.push_back({make_motion(start, end), t, 0, 0, 0});
  }
  return queries;
}

/// max |gpu - cpu| over a row, relative to the row's largest component (at least 1).
double row_error(const vec4& g, const vec4& c) {
  double diff = 0, scale = 1;
  for (int k = 0; k < 4; ++k) {
    diff = std::max(diff, std::abs(double(g[k]) - double(c[k])));
    scale = std::max(scale, std::abs(double(c[k])));
  }
  return diff / scale;
}
} // namespace

TEST(GpuMotion, MatchesCppTwin) {
  std::vector<Query> queries = make_queries();
  gpu::Context ctx({.device = "lavapipe", .validate = true});
  std::vector<Answer> answers = test::run_query_kernel<Answer>(ctx, "motion_test", queries);
  ASSERT_EQ(answers.size(), queries.size());
  double worst[3] = {0, 0, 0};
  size_t failed = 0;
  for (size_t i = 0; i < queries.size(); ++i) {
    Answer c = cpu_answer(queries[i]);
    const Answer& g = answers[i];
    double e[3] = {0, 0, 0};
    for (int r = 0; r < 3; ++r) {
      e[0] = std::max(e[0], row_error(g.world_to_object[r], c.world_to_object[r]));
      e[1] = std::max(e[1], row_error(g.object_to_world[r], c.object_to_world[r]));
    }
    e[2] = row_error(g.rotation, c.rotation);
    for (int k = 0; k < 3; ++k) worst[k] = std::max(worst[k], e[k]);
    if (std::max({e[0], e[1], e[2]}) > 1e-5 && ++failed <= 3)
      ADD_FAILURE() << "query " << i << " (time " << queries[i].time << "): relative errors "
                    << e[0] << ", " << e[1] << ", " << e[2];
  }
  std::printf("[ gpu motion ] %zu queries; max relative |gpu - cpu|: world_to_object %.3g, "
              "object_to_world %.3g, slerp %.3g\n",
              queries.size(), worst[0], worst[1], worst[2]);
  EXPECT_EQ(failed, 0u);
  EXPECT_EQ(ctx.validation_message_count(), 0u);
}
