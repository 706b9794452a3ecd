// kernel_cache_test.cpp — the kernel cache (gpu/kernel_cache.h): kernels made
// as shader objects, from SPIR-V or from a cached driver binary, render the
// very pixels the pipelines of a validated run render; a damaged cache file is
// refused by the driver and replaced; the cache can be turned off.
//
// These runs are the vkray binary without --validate: the Khronos layer of
// Debian 12 (1.3.239) predates VK_EXT_shader_object, so vkray uses pipelines
// whenever it validates. The validated run here is the pipelines' reference.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "app/run_vkray.h"
#include "core/image_io.h"
#include "gpu/context.h"
#include "gpu/kernel_cache.h"

namespace fs = std::filesystem;

namespace {

using vkray::test::run_vkray;

const std::string scene = VKRAY_SOURCE_DIR "/scenes/cornell-box.json";

class KernelCache : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vkray-kernel-cache-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    vkray::gpu::Context ctx({.device = "lavapipe"});
    shader_objects_ = ctx.features().shader_object;
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Renders the Cornell box (path tracer, 4 spp, 48 x 36) on lavapipe with
  /// `env` before the command and `extra` after it; returns the image.
  vkray::Image render(const std::string& env, const std::string& extra, const std::string& out) {
    const fs::path file = dir_ / out;
    const auto run = run_vkray("render " + scene + " --device lavapipe --integrator path --spp 4 "
                               "--width 48 --height 36 --seed 3 -q -o " + file.string() + " " + extra,
                               {}, env);
    EXPECT_EQ(run.status, 0) << run.err;
    return fs::exists(file) ? vkray::read_image(file) : vkray::Image{};
  }
  std::string cache_env() const { return "VKRAY_KERNEL_CACHE_DIR=" + (dir_ / "kernels").string(); }
  std::vector<fs::path> cached_files() const {
    std::vector<fs::path> files;
    if (fs::exists(dir_ / "kernels"))
      for (const auto& entry : fs::directory_iterator(dir_ / "kernels")) files.push_back(entry.path());
    return files;
  }
  fs::path dir_;
  bool shader_objects_ = false;
};

void expect_same_pixels(const vkray::Image& a, const vkray::Image& b) {
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  ASSERT_GT(a.width, 0u);
  size_t differing = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i)
    if (a.pixels[i] != b.pixels[i]) ++differing;
  EXPECT_EQ(differing, 0u);
}

} // namespace

TEST_F(KernelCache, ColdAndWarmRunsRenderThePixelsOfTheValidatedPipelines) {
  if (!shader_objects_) GTEST_SKIP() << "lavapipe here does not offer VK_EXT_shader_object";
  const vkray::Image pipelines = render(cache_env(), "--validate", "pipelines.exr");
  EXPECT_TRUE(cached_files().empty()) << "a validated run uses pipelines and caches nothing";

  const vkray::Image cold = render(cache_env(), "", "cold.exr");
  const std::vector<fs::path> files = cached_files();
  ASSERT_EQ(files.size(), 1u) << "the path kernel's binary is stored";
  EXPECT_EQ(files[0].extension(), ".bin");
  EXPECT_EQ(files[0].filename().string().rfind("path-", 0), 0u) << files[0];
  EXPECT_GT(fs::file_size(files[0]), 1000u);

  const auto stored = fs::last_write_time(files[0]);
  const vkray::Image warm = render(cache_env(), "", "warm.exr");
  EXPECT_EQ(fs::last_write_time(files[0]), stored) << "a warm run reads the binary, writes none";

  expect_same_pixels(pipelines, cold);
  expect_same_pixels(pipelines, warm);
}

TEST_F(KernelCache, ADamagedBinaryIsRefusedAndReplaced) {
  if (!shader_objects_) GTEST_SKIP() << "lavapipe here does not offer VK_EXT_shader_object";
  const vkray::Image first = render(cache_env(), "", "first.exr");
  ASSERT_EQ(cached_files().size(), 1u);
  const fs::path file = cached_files()[0];
  const auto size = fs::file_size(file);
  {
    // flip bytes in the middle: the driver's SHA-1 of the data no longer matches
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(std::streamoff(size / 2));
    const char junk[16] = {'v', 'k', 'r', 'a', 'y', '!', 0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
    f.write(junk, sizeof junk);
  }
  const vkray::Image second = render(cache_env(), "", "second.exr");
  expect_same_pixels(first, second);
  const vkray::Image third = render(cache_env(), "", "third.exr");
  expect_same_pixels(first, third);

  // truncated to a few bytes: refused as well
  fs::resize_file(file, 7);
  const vkray::Image fourth = render(cache_env(), "", "fourth.exr");
  expect_same_pixels(first, fourth);
  EXPECT_EQ(fs::file_size(file), size) << "the damaged file was replaced by a whole binary";
}

TEST_F(KernelCache, OffOrMesaCacheDisabledWritesNothing) {
  if (!shader_objects_) GTEST_SKIP() << "lavapipe here does not offer VK_EXT_shader_object";
  render("VKRAY_KERNEL_CACHE_DIR=off", "", "off.exr");
  render(cache_env() + " MESA_SHADER_CACHE_DISABLE=true", "", "disabled.exr");
  EXPECT_TRUE(cached_files().empty());
  EXPECT_FALSE(fs::exists(dir_ / "off"));
}

TEST(KernelCacheKey, DependsOnEveryByte) {
  vkray::gpu::KernelKey a, b, c;
  const uint32_t words_a[] = {0x07230203u, 1u, 2u};
  const uint32_t words_b[] = {0x07230203u, 1u, 3u};
  a.add(std::as_bytes(std::span(words_a)));
  b.add(std::as_bytes(std::span(words_b)));
  c.add(std::as_bytes(std::span(words_a)));
  EXPECT_NE(a.hex(), b.hex());
  EXPECT_EQ(a.hex(), c.hex());
  EXPECT_EQ(a.hex().size(), 32u);
  EXPECT_EQ(vkray::gpu::kernel_cache_file("/c", "path", a).string(), "/c/path-" + a.hex() + ".bin");
}

TEST(KernelCacheDir, FollowsTheEnvironment) {
  const auto with = [](const char* name, const char* value, auto f) {
    const char* old = std::getenv(name);
    const std::string saved = old ? old : "";
    if (value) ::setenv(name, value, 1);
    else ::unsetenv(name);
    f();
    if (old) ::setenv(name, saved.c_str(), 1);
    else ::unsetenv(name);
  };
  with("MESA_SHADER_CACHE_DISABLE", nullptr, [&] {
    with("VKRAY_KERNEL_CACHE_DIR", "/tmp/k", [] {
      EXPECT_EQ(vkray::gpu::kernel_cache_dir(), fs::path("/tmp/k"));
    });
    with("VKRAY_KERNEL_CACHE_DIR", "off", [] { EXPECT_FALSE(vkray::gpu::kernel_cache_dir()); });
    with("VKRAY_KERNEL_CACHE_DIR", nullptr, [&] {
      with("XDG_CACHE_HOME", "/x", [] {
        EXPECT_EQ(vkray::gpu::kernel_cache_dir(), fs::path("/x/vkray/kernels"));
      });
      with("XDG_CACHE_HOME", nullptr, [&] {
        with("HOME", "/h", [] {
          EXPECT_EQ(vkray::gpu::kernel_cache_dir(), fs::path("/h/.cache/vkray/kernels"));
        });
      });
    });
  });
  with("MESA_SHADER_CACHE_DISABLE", "true", [&] {
    with("VKRAY_KERNEL_CACHE_DIR", "/tmp/k", [] { EXPECT_FALSE(vkray::gpu::kernel_cache_dir()); });
  });
}
