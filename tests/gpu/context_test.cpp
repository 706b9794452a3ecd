// context_test.cpp — the Vulkan layer (host/gpu/) on lavapipe, under validation.
//
// Every test runs with VK_LAYER_KHRONOS_validation (synchronization validation
// on) and fails on any validation message, including those emitted while its
// Context is destroyed. Suites are named Gpu* (filter: --gtest_filter='Gpu*').
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "gpu/buffer.h"
#include "gpu/compute_pipeline.h"
#include "gpu/context.h"
#include "gpu/handle.h"
#include "gpu/timer.h"
#include "gpu/vk_check.h"

#ifndef VKRAY_GLSLANG_VALIDATOR
#define VKRAY_GLSLANG_VALIDATOR "glslangValidator"
#endif

namespace vkray::gpu {
namespace {

// ---- Helpers ------------------------------------------------------------------------

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

ContextOptions lavapipe_options(bool force_staging = false) {
  ContextOptions options;
  options.device = "lavapipe";
  options.validate = true;
  options.force_staging = force_staging;
  return options;
}

/// The message of the RuntimeError that `fn` throws ("" if it throws none).
template <typename Fn> std::string runtime_error_of(Fn&& fn) {
  try {
    fn();
  } catch (const RuntimeError& e) {
    return e.what();
  }
  return "";
}

/// GLSL compute source -> SPIR-V, by running glslangValidator (the build's
/// shader embedding belongs to CMake; a unit test may compile its own kernel).
std::vector<uint32_t> compile_compute_shader(const std::string& source) {
  std::random_device random;
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("vkray_gpu_test_" + std::to_string(random()) + std::to_string(random()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path src = dir / "kernel.comp", spv = dir / "kernel.spv",
                              log = dir / "log.txt";
  std::ofstream(src) << source;
  const std::string command = std::string(VKRAY_GLSLANG_VALIDATOR) +
                              " --target-env vulkan1.2 -o \"" + spv.string() + "\" \"" +
                              src.string() + "\" > \"" + log.string() + "\" 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream log_file(log);
  const std::string log_text((std::istreambuf_iterator<char>(log_file)),
                             std::istreambuf_iterator<char>());
  std::vector<uint32_t> words;
  if (status == 0) {
    std::ifstream file(spv, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(file)),
                            std::istreambuf_iterator<char>());
    words.resize(bytes.size() / 4);
    std::memcpy(words.data(), bytes.data(), words.size() * 4);
  }
  std::filesystem::remove_all(dir);
  EXPECT_EQ(status, 0) << command << "\n" << log_text;
  return words;
}

/// data[i] = input[i] + i * K + offset for i < count; K a specialization
/// constant, offset and count push constants, workgroup size specialized too.
constexpr const char* fill_kernel = R"(#version 460
layout(local_size_x_id = 0) in;
layout(constant_id = 1) const uint K = 1;
layout(push_constant) uniform Push { uint offset; uint count; } pc;
layout(std430, set = 0, binding = 0) readonly buffer Input { uint input_data[]; };
layout(std430, set = 0, binding = 1) buffer Output { uint data[]; };
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= pc.count) return;
  data[i] = input_data[i] + i * K + pc.offset;
}
)";

struct FillPush {
  uint32_t offset;
  uint32_t count;
};

constexpr uint32_t fill_group_size = 64;

ComputePipelineDesc fill_pipeline_desc(std::span<const uint32_t> spirv, uint32_t k) {
  return {.name = "fill_test",
          .spirv = spirv,
          .specialization = {{0, fill_group_size}, {1, k}},
          .buffer_count = 2,
          .push_constant_size = sizeof(FillPush)};
}

/// Fails the test on any validation message, those of the Context's
/// destruction included (checked after the test body, in TearDown).
class GpuTest : public testing::Test {
protected:
  void SetUp() override { total_before_ = Context::total_validation_message_count(); }
  void TearDown() override {
    EXPECT_EQ(Context::total_validation_message_count() - total_before_, expected_messages_)
        << "validation messages (see stderr), teardown included";
  }
  uint32_t expected_messages_ = 0;

private:
  uint32_t total_before_ = 0;
};

using GpuContext = GpuTest;
using GpuBuffer = GpuTest;
using GpuComputePipeline = GpuTest;
using GpuTimerTest = GpuTest;
using GpuValidation = GpuTest;

// ---- VK_CHECK and Handle ----------------------------------------------------------------

TEST(GpuVkCheck, NamesCallResultFileAndLine) {
  EXPECT_STREQ(vk_result_name(VK_SUCCESS), "VK_SUCCESS");
  EXPECT_STREQ(vk_result_name(VK_ERROR_OUT_OF_DEVICE_MEMORY), "VK_ERROR_OUT_OF_DEVICE_MEMORY");
  EXPECT_STREQ(vk_result_name(static_cast<VkResult>(-12345)), "VK_RESULT_-12345");
  const std::string message =
      runtime_error_of([] { VK_CHECK(static_cast<VkResult>(VK_ERROR_DEVICE_LOST)); });
  EXPECT_TRUE(
      contains(message, "static_cast<VkResult>(VK_ERROR_DEVICE_LOST) failed: VK_ERROR_DEVICE_LOST"))
      << message;
  EXPECT_TRUE(contains(message, "context_test.cpp:")) << message;
  EXPECT_EQ(runtime_error_of([] { VK_CHECK(VK_SUCCESS); }), "");
}

TEST_F(GpuContext, HandleMovesAndFreesOnce) {
  Context ctx(lavapipe_options());
  VkFenceCreateInfo info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence raw = VK_NULL_HANDLE;
  VK_CHECK(vkCreateFence(ctx.device(), &info, nullptr, &raw));
  Handle<VkFence> a(ctx.device(), raw);
  Handle<VkFence> b(std::move(a));
  EXPECT_FALSE(a);
  EXPECT_EQ(b.get(), raw);
  Handle<VkFence> c;
  c = std::move(b);
  EXPECT_EQ(c.get(), raw);
  c.reset();
  EXPECT_FALSE(c);
  EXPECT_EQ(ctx.validation_message_count(), 0u);
}

// ---- Context and device selection ------------------------------------------------------

TEST_F(GpuContext, ChoosesLavapipeAndSaysWhy) {
  Context ctx(lavapipe_options());
  EXPECT_TRUE(ctx.validating());
  EXPECT_TRUE(contains(ctx.device_name(), "llvmpipe")) << ctx.device_name();
  EXPECT_TRUE(contains(ctx.describe(), "llvmpipe")) << ctx.describe();
  EXPECT_TRUE(contains(ctx.describe(), "[cpu, Mesa ")) << ctx.describe();
  EXPECT_GE(ctx.properties().apiVersion, VK_API_VERSION_1_2);
  EXPECT_GT(ctx.subgroup_size(), 0u);

  int chosen = 0;
  for (const DeviceReport& report : ctx.device_reports()) {
    std::printf("  [%u] %s: %s\n", report.index, report.describe().c_str(), report.reason.c_str());
    EXPECT_FALSE(report.reason.empty());
    if (!report.chosen) {
      EXPECT_TRUE(report.reason.starts_with("rejected: ")) << report.reason;
      continue;
    }
    ++chosen;
    EXPECT_TRUE(contains(report.name, "llvmpipe"));
    EXPECT_EQ(report.driver_id, VK_DRIVER_ID_MESA_LLVMPIPE);
    EXPECT_EQ(report.type, VK_PHYSICAL_DEVICE_TYPE_CPU);
    EXPECT_TRUE(report.usable);
    EXPECT_EQ(report.reason, "chosen: matches --device 'lavapipe'");
  }
  EXPECT_EQ(chosen, 1);
  EXPECT_EQ(ctx.validation_message_count(), 0u);
}

TEST_F(GpuContext, SelectsByIndexAndByNameSubstring) {
  std::optional<uint32_t> lavapipe;
  for (const DeviceReport& report : Context::list_devices())
    if (report.driver_id == VK_DRIVER_ID_MESA_LLVMPIPE) lavapipe = report.index;
  ASSERT_TRUE(lavapipe.has_value()) << "lavapipe missing from Context::list_devices()";

  for (const std::string& selector : {std::to_string(*lavapipe), std::string("LLVMpipe")}) {
    ContextOptions options = lavapipe_options();
    options.device = selector;
    Context ctx(options);
    EXPECT_TRUE(contains(ctx.device_name(), "llvmpipe")) << selector;
    EXPECT_EQ(ctx.validation_message_count(), 0u);
  }
}

TEST_F(GpuContext, ListDevicesReportsEveryDevice) {
  const std::vector<DeviceReport> reports = Context::list_devices();
  ASSERT_FALSE(reports.empty());
  int chosen = 0;
  bool saw_lavapipe = false;
  for (const DeviceReport& report : reports) {
    chosen += report.chosen ? 1 : 0;
    saw_lavapipe |= contains(report.name, "llvmpipe");
    EXPECT_FALSE(report.reason.empty());
  }
  EXPECT_EQ(chosen, 1); // "auto" always picks one when a usable device exists
  EXPECT_TRUE(saw_lavapipe);
}

TEST_F(GpuContext, BadSelectorThrowsListingTheDevices) {
  for (const std::string& selector : {std::string("no-such-device"), std::string("99")}) {
    ContextOptions options = lavapipe_options();
    options.device = selector;
    const std::string message = runtime_error_of([&] { Context ctx(options); });
    EXPECT_TRUE(contains(message, "--device '" + selector + "'")) << message;
    EXPECT_TRUE(contains(message, "devices seen")) << message;
    EXPECT_TRUE(contains(message, "llvmpipe")) << message;
    EXPECT_TRUE(contains(message, "does not match")) << message;
    if (selector == "99") {
      EXPECT_TRUE(contains(message, "index out of range")) << message;
    }
  }
}

// Ray queries (the ray-query benchmark's device, bench/accel_structure.h) are
// off unless asked for, and on where the device offers both extensions.
TEST_F(GpuContext, RayQueryOnlyWhenAskedAndOffered) {
  {
    Context ctx(lavapipe_options());
    EXPECT_FALSE(ctx.features().ray_query);
    EXPECT_EQ(ctx.validation_message_count(), 0u);
  }
  ContextOptions options = lavapipe_options();
  options.ray_query = true;
  Context ctx(options);
  uint32_t count = 0;
  VK_CHECK(vkEnumerateDeviceExtensionProperties(ctx.physical_device(), nullptr, &count, nullptr));
  std::vector<VkExtensionProperties> extensions(count);
  VK_CHECK(vkEnumerateDeviceExtensionProperties(ctx.physical_device(), nullptr, &count,
                                                extensions.data()));
  auto offers = [&](const char* name) {
    for (const VkExtensionProperties& e : extensions)
      if (std::strcmp(e.extensionName, name) == 0) return true;
    return false;
  };
  const bool offered = offers(VK_KHR_ACCELERATION_STRUCTURE_EXTENSION_NAME) &&
                       offers(VK_KHR_RAY_QUERY_EXTENSION_NAME);
  EXPECT_EQ(ctx.features().ray_query, offered && ctx.features().buffer_device_address);
  if (!offered)
    GTEST_SKIP() << ctx.device_name() << " offers no VK_KHR_acceleration_structure and "
                 << "VK_KHR_ray_query (Mesa before 24.1): nothing more to check";
  // the extension's entry points are there once it is enabled
  EXPECT_NE(vkGetDeviceProcAddr(ctx.device(), "vkCmdBuildAccelerationStructuresKHR"), nullptr);
  EXPECT_NE(vkGetDeviceProcAddr(ctx.device(), "vkGetAccelerationStructureBuildSizesKHR"), nullptr);
  EXPECT_EQ(ctx.validation_message_count(), 0u);
}

// Ranking on made-up devices (no Vulkan involved): what "auto" prefers, and
// the reason each other device gets.
TEST(GpuDeviceSelect, RanksDiscreteThenIntegratedThenCpu) {
  const auto make = [](uint32_t index, std::string name, VkPhysicalDeviceType type, bool usable) {
    DeviceReport r;
    r.index = index;
    r.name = std::move(name);
    r.type = type;
    r.usable = usable;
    r.driver_id = type == VK_PHYSICAL_DEVICE_TYPE_CPU ? VK_DRIVER_ID_MESA_LLVMPIPE
                                                      : VK_DRIVER_ID_NVIDIA_PROPRIETARY;
    if (!usable) r.reason = "rejected: no queue family with compute support";
    return r;
  };
  const std::vector<DeviceReport> devices = {
      make(0, "llvmpipe (LLVM 15.0.6, 256 bits)", VK_PHYSICAL_DEVICE_TYPE_CPU, true),
      make(1, "Intel(R) UHD Graphics 770", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU, true),
      make(2, "Broken GPU", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, false),
      make(3, "NVIDIA GeForce RTX 4090", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, true),
      make(4, "NVIDIA GeForce RTX 3060", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, true),
  };

  std::vector<DeviceReport> reports = devices;
  EXPECT_EQ(apply_selector(reports, "auto"), std::optional<uint32_t>(3));
  EXPECT_EQ(reports[3].reason, "chosen: best device type (discrete GPU) for --device auto");
  EXPECT_TRUE(contains(reports[0].reason, "rejected: lower rank than device 3"))
      << reports[0].reason;
  EXPECT_TRUE(contains(reports[1].reason, "rejected: lower rank than device 3"))
      << reports[1].reason;
  EXPECT_EQ(reports[2].reason, "rejected: no queue family with compute support");
  EXPECT_TRUE(contains(reports[4].reason, "same rank as device 3")) << reports[4].reason;

  reports = devices;
  EXPECT_EQ(apply_selector(reports, "lavapipe"), std::optional<uint32_t>(0));
  EXPECT_EQ(reports[3].reason, "rejected: does not match --device 'lavapipe'");
  reports = devices;
  EXPECT_EQ(apply_selector(reports, "1"), std::optional<uint32_t>(1));
  reports = devices;
  EXPECT_EQ(apply_selector(reports, "rtx 30"), std::optional<uint32_t>(4));
  reports = devices;
  EXPECT_EQ(apply_selector(reports, "broken"), std::nullopt);
  EXPECT_EQ(reports[2].reason,
            "rejected: no queue family with compute support"); // matched, still unusable
  EXPECT_EQ(apply_selector(reports = devices, "2"), std::nullopt);
}

// ---- Buffers (mapped, and through staging buffers as on a discrete GPU) ----------------

TEST_F(GpuBuffer, UploadDownloadRoundTrip) {
  for (const bool staging : {false, true}) {
    SCOPED_TRACE(staging ? "staging" : "mapped");
    Context ctx(lavapipe_options(staging));
    std::vector<uint32_t> values(1000);
    std::mt19937 random(7);
    for (uint32_t& v : values)
      v = random();
    Buffer buffer = Buffer::from_vector(ctx, "values", values);
    EXPECT_EQ(buffer.host_visible(), !staging);
    EXPECT_EQ(buffer.size(), values.size() * 4);
    EXPECT_EQ(buffer.download_vector<uint32_t>(), values);

    // A partial update at an offset, and a partial read.
    const uint32_t patch[3] = {1, 2, 3};
    buffer.upload(patch, sizeof patch, 40);
    values[10] = 1, values[11] = 2, values[12] = 3;
    uint32_t middle[4] = {};
    buffer.download(middle, sizeof middle, 36);
    EXPECT_EQ(middle[0], values[9]);
    EXPECT_EQ(middle[1], 1u);
    EXPECT_EQ(middle[3], 3u);
    EXPECT_EQ(buffer.download_vector<uint32_t>(), values);

    const std::string past_end = runtime_error_of([&] { buffer.upload(values.data(), 4001); });
    EXPECT_TRUE(contains(past_end, "'values'")) << past_end;
    EXPECT_EQ(ctx.validation_message_count(), 0u);
  }
}

TEST_F(GpuBuffer, ZeroBytesIsAllowed) {
  for (const bool staging : {false, true}) {
    SCOPED_TRACE(staging ? "staging" : "mapped");
    Context ctx(lavapipe_options(staging));
    Buffer empty = Buffer::from_vector(ctx, "empty", std::vector<float>{});
    EXPECT_EQ(empty.size(), 0u);
    EXPECT_EQ(empty.allocated_size(), 16u);
    EXPECT_TRUE(empty.download_vector<float>().empty());
    empty.fill_zero();
    EXPECT_EQ(ctx.validation_message_count(), 0u);
  }
}

TEST_F(GpuBuffer, FillZero) {
  for (const bool staging : {false, true}) {
    SCOPED_TRACE(staging ? "staging" : "mapped");
    Context ctx(lavapipe_options(staging));
    std::vector<uint8_t> bytes(10, 0xAB); // not a multiple of 4: rounded up inside
    Buffer buffer = Buffer::from_vector(ctx, "bytes", bytes);
    EXPECT_EQ(buffer.allocated_size(), 12u);
    buffer.fill_zero();
    EXPECT_EQ(buffer.download_vector<uint8_t>(), std::vector<uint8_t>(10, 0));
    EXPECT_EQ(ctx.validation_message_count(), 0u);
  }
}

TEST_F(GpuBuffer, TooLargeForAStorageBufferThrowsNamingIt) {
  Context ctx(lavapipe_options());
  const VkDeviceSize limit = ctx.properties().limits.maxStorageBufferRange;
  const std::string message = runtime_error_of([&] { Buffer huge(ctx, "triangles", limit + 4); });
  EXPECT_TRUE(contains(message, "'triangles'")) << message;
  EXPECT_TRUE(contains(message, "maxStorageBufferRange")) << message;
  EXPECT_EQ(ctx.validation_message_count(), 0u);
}

// ---- Compute pipeline ----------------------------------------------------------------------

TEST_F(GpuComputePipeline, SpecializationAndPushConstants) {
  const std::vector<uint32_t> spirv = compile_compute_shader(fill_kernel);
  ASSERT_FALSE(spirv.empty());
  for (const bool staging : {false, true}) {
    SCOPED_TRACE(staging ? "staging" : "mapped");
    Context ctx(lavapipe_options(staging));
    constexpr uint32_t k = 3, offset = 7, count = 1000, slack = 24;
    ComputePipeline pipeline(ctx, fill_pipeline_desc(spirv, k));
    std::printf("  pipeline '%s' created in %.2f ms on %s\n", pipeline.name().c_str(),
                pipeline.creation_ms(), ctx.device_name().c_str());
    EXPECT_GE(pipeline.creation_ms(), 0.0);

    std::vector<uint32_t> input(count + slack);
    std::iota(input.begin(), input.end(), 100u);
    const Buffer in = Buffer::from_vector(ctx, "input", input);
    Buffer out(ctx, "output", (count + slack) * sizeof(uint32_t));
    out.fill_zero();
    pipeline.bind_buffers({&in, &out});

    // Two dispatches into the same output: the barrier orders their writes.
    const FillPush push{offset, count};
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
      pipeline.record_dispatch(cmd, push, (count + fill_group_size - 1) / fill_group_size, 1, 1);
      compute_barrier(cmd);
      pipeline.record_dispatch(cmd, push, (count + fill_group_size - 1) / fill_group_size, 1, 1);
    });

    const std::vector<uint32_t> data = out.download_vector<uint32_t>();
    ASSERT_EQ(data.size(), count + slack);
    for (uint32_t i = 0; i < count; ++i)
      ASSERT_EQ(data[i], input[i] + i * k + offset) << "at " << i;
    for (uint32_t i = count; i < count + slack; ++i)
      ASSERT_EQ(data[i], 0u) << "written past count at " << i;
    EXPECT_EQ(ctx.validation_message_count(), 0u);
  }
}

TEST_F(GpuComputePipeline, MisuseThrowsNamingThePipeline) {
  const std::vector<uint32_t> spirv = compile_compute_shader(fill_kernel);
  ASSERT_FALSE(spirv.empty());
  Context ctx(lavapipe_options());

  const std::vector<uint32_t> not_spirv = {1, 2, 3};
  std::string message = runtime_error_of(
      [&] { ComputePipeline p(ctx, {.name = "garbage", .spirv = not_spirv, .buffer_count = 1}); });
  EXPECT_TRUE(contains(message, "'garbage'") && contains(message, "not SPIR-V")) << message;

  ComputePipeline pipeline(ctx, fill_pipeline_desc(spirv, 1));
  const Buffer buffer(ctx, "b", 64);
  message = runtime_error_of([&] { pipeline.bind_buffers({&buffer}); });
  EXPECT_TRUE(contains(message, "'fill_test' has 2 buffer bindings but 1")) << message;

  const uint32_t too_short = 0;
  message = runtime_error_of([&] {
    ctx.submit_and_wait(
        [&](VkCommandBuffer cmd) { pipeline.record_dispatch(cmd, too_short, 1, 1, 1); });
  });
  EXPECT_TRUE(contains(message, "bind_buffers was not called")) << message;

  pipeline.bind_buffers({&buffer, &buffer});
  message = runtime_error_of([&] {
    ctx.submit_and_wait(
        [&](VkCommandBuffer cmd) { pipeline.record_dispatch(cmd, too_short, 1, 1, 1); });
  });
  EXPECT_TRUE(contains(message, "4 bytes of push constants given, the pipeline takes 8"))
      << message;
  EXPECT_EQ(ctx.validation_message_count(), 0u);
}

// ---- Timer ---------------------------------------------------------------------------------

TEST_F(GpuTimerTest, MeasuresADispatch) {
  const std::vector<uint32_t> spirv = compile_compute_shader(fill_kernel);
  ASSERT_FALSE(spirv.empty());
  Context ctx(lavapipe_options());
  ComputePipeline pipeline(ctx, fill_pipeline_desc(spirv, 1));
  constexpr uint32_t count = 1 << 16;
  const Buffer in(ctx, "input", count * 4), out(ctx, "output", count * 4);
  pipeline.bind_buffers({&in, &out});

  GpuTimer timer(ctx);
  ASSERT_TRUE(timer.supported()) << "lavapipe writes timestamps";
  EXPECT_FALSE(timer.elapsed_ms().has_value()); // nothing recorded yet
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    timer.begin(cmd);
    pipeline.record_dispatch(cmd, FillPush{0, count}, count / fill_group_size, 1, 1);
    timer.end(cmd);
  });
  const std::optional<double> ms = timer.elapsed_ms();
  ASSERT_TRUE(ms.has_value());
  EXPECT_GE(*ms, 0.0);
  std::printf("  dispatch of %u invocations: %.3f ms (GPU timer)\n", count, *ms);
  EXPECT_EQ(ctx.validation_message_count(), 0u);
}

// ---- Validation itself ------------------------------------------------------------------------

// The zero counts above mean something only if messages are caught. One
// kernel writes `out`, the next reads it, with no barrier between: a
// read-after-write hazard that synchronization validation reports. (The
// 1.3.239 layer does not report two dispatches of one pipeline writing the
// same buffer, write-after-write; reads of earlier writes it does catch.)
TEST_F(GpuValidation, CountsAMissingBarrier) {
  const std::vector<uint32_t> spirv = compile_compute_shader(fill_kernel);
  ASSERT_FALSE(spirv.empty());
  Context ctx(lavapipe_options());
  ComputePipeline first(ctx, fill_pipeline_desc(spirv, 1)),
      second(ctx, fill_pipeline_desc(spirv, 1));
  const Buffer in(ctx, "input", 256), out(ctx, "output", 256);
  first.bind_buffers({&in, &out});
  second.bind_buffers({&out, &in});
  std::printf("  expect SYNC-HAZARD messages below:\n");
  std::fflush(stdout);
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    first.record_dispatch(cmd, FillPush{0, 64}, 1, 1, 1);
    second.record_dispatch(cmd, FillPush{0, 64}, 1, 1, 1); // no compute_barrier
  });
  EXPECT_GE(ctx.validation_message_count(), 1u);
  expected_messages_ = ctx.validation_message_count();
}

} // namespace
} // namespace vkray::gpu
