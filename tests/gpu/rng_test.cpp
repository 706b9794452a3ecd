// rng_test.cpp — the GLSL rng (shaders/lib/rng.glsl, run in
// tests/shaders/rng_test.comp on lavapipe) equals its C++ twin
// (host/cpu/rng.h) value for value, bits and floats.
#include <cstring>

#include <gtest/gtest.h>

#include "cpu/rng.h"
#include "gpu/buffer.h"
#include "gpu/compute_pipeline.h"
#include "gpu/context.h"
#include "gpu/shader_registry.h"

using namespace vkray;

namespace {
/// The -DRNG_TEST_GROUP_SIZE the kernel was built with (CMakeLists.txt).
constexpr uint32_t rng_test_group_size = RNG_TEST_GROUP_SIZE;
/// The kernel's push constants and std430 record (tests/shaders/rng_test.comp).
struct RngPush {
  uint32_t sample_index;
  uint32_t first_dimension;
  uint32_t dimensions; // per pixel
  uint32_t seed;
  uint32_t pixels;
  uint32_t unused0, unused1, unused2;
};
struct RngValue {
  uint32_t bits; // rng_bits
  float value;   // rng
  uint32_t pixel;
  uint32_t dimension;
};
static_assert(sizeof(RngPush) == 32 && sizeof(RngValue) == 16);
} // namespace

TEST(GpuRng, MatchesCppValueForValue) {
  gpu::Context ctx({.device = "lavapipe", .validate = true});
  const uint32_t pixels = 4096, dims = 8;
  gpu::Buffer out(ctx, "rng values", size_t(pixels) * dims * sizeof(RngValue));
  gpu::ComputePipeline pipeline(ctx, {.name = "rng_test",
                                      .spirv = shader_spirv("rng_test"),
                                      .buffer_count = 1,
                                      .push_constant_size = sizeof(RngPush)});
  pipeline.bind_buffers({&out});

  size_t compared = 0;
  for (glm::uvec2 sample_seed : {glm::uvec2(0, 0), glm::uvec2(7, 0), glm::uvec2(123456, 42),
                                 glm::uvec2(0xFFFFFFFFu, 0xDEADBEEFu)}) {
    RngPush push{sample_seed.x, 3, dims, sample_seed.y, pixels, 0, 0, 0};
    ctx.submit_and_wait(
        [&](VkCommandBuffer cmd) { pipeline.record_dispatch(cmd, push, pixels / rng_test_group_size, 1, 1); });
    std::vector<RngValue> values = out.download_vector<RngValue>();
    for (uint32_t p = 0; p < pixels; ++p) {
      for (uint32_t k = 0; k < dims; ++k) {
        const RngValue& v = values[size_t(p) * dims + k];
        uint32_t dim = 3 + k;
        ASSERT_EQ(v.pixel, p);
        ASSERT_EQ(v.dimension, dim);
        ASSERT_EQ(v.bits, cpu::rng_bits(p, sample_seed.x, dim, sample_seed.y))
            << "pixel " << p << " dimension " << dim;
        float expected = cpu::rng(p, sample_seed.x, dim, sample_seed.y);
        uint32_t expected_bits, got_bits;
        std::memcpy(&expected_bits, &expected, 4);
        std::memcpy(&got_bits, &v.value, 4);
        ASSERT_EQ(got_bits, expected_bits) << "pixel " << p << " dimension " << dim;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, size_t(4) * pixels * dims);
  EXPECT_EQ(ctx.validation_message_count(), 0u);
}
