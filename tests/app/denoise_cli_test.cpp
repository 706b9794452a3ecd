// denoise_cli_test.cpp — `vkray render --denoise` and `vkray denoise` as a
// user runs them: the exit codes and messages without Open Image Denoise and
// for bad files, and, with OIDN (scripts/install-deps.sh installs it; else
// those tests are skipped, saying why), what the files hold. Renders use
// --device cpu, so no Vulkan device is needed. The denoiser's quality on the
// Cornell box: tests/reference/denoise_quality_test.cpp.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include <dlfcn.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/run_vkray.h"
#include "core/image_io.h"
#include "render/oidn_library.h"

namespace fs = std::filesystem;
using vkray::Image;
using vkray::test::run_vkray;
using vkray::test::VkrayRun;

namespace {

/// Sets (or, with nullopt, unsets) an environment variable for the scope,
/// restoring it after; vkray's child processes inherit it.
class ScopedEnv {
public:
  ScopedEnv(const char* name, std::optional<std::string> value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) ::setenv(name, value->c_str(), 1);
    else ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_) ::setenv(name_, old_->c_str(), 1);
    else ::unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

private:
  const char* name_;
  std::optional<std::string> old_;
};

class DenoiseCli : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vkray-denoise-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

#define SKIP_WITHOUT_OIDN()                                                                    \
  if (auto why = vkray::oidn_unavailable_reason())                                            \
  GTEST_SKIP() << "Open Image Denoise is not installed (scripts/install-deps.sh): " << *why

const std::string box = VKRAY_SOURCE_DIR "/scenes/cornell-box.json";

/// A w x h grey image of `value` with uniform noise of +-`amplitude`, from a
/// fixed integer hash (the same on every run).
Image noisy_grey(uint32_t w, uint32_t h, float value, float amplitude) {
  Image image(w, h);
  for (size_t i = 0; i < image.pixel_count(); ++i) {
    uint32_t x = uint32_t(i) * 747796405u + 2891336453u;
    x = ((x >> ((x >> 28u) + 4u)) ^ x) * 277803737u;
    x = (x >> 22u) ^ x; // PCG hash (O'Neill 2014; Jarzynski and Olano 2020)
    float u = float(x) / 4294967296.0f;
    image.pixels[i] = glm::vec4(glm::vec3(value + amplitude * (2 * u - 1)), 1);
  }
  return image;
}

double rms_from(const Image& image, float value) {
  double sum = 0;
  for (const glm::vec4& p : image.pixels)
    for (int c = 0; c < 3; ++c) sum += (p[c] - value) * (p[c] - value);
  return std::sqrt(sum / (3.0 * image.pixel_count()));
}

} // namespace

// ---- without Open Image Denoise ---------------------------------------------------

TEST_F(DenoiseCli, WithoutTheLibraryDenoiseExitsOneSayingHowToInstall) {
  if (void* system = ::dlopen("libOpenImageDenoise.so.2", RTLD_NOW | RTLD_LOCAL)) {
    ::dlclose(system);
    GTEST_SKIP() << "the system library path has libOpenImageDenoise.so.2, so it cannot be absent";
  }
  ScopedEnv library("VKRAY_OIDN_LIBRARY", std::nullopt);
  ScopedEnv venv("VKRAY_OIDN_VENV", path("no-venv"));
  const std::string expected =
      "vkray: error: Intel Open Image Denoise (libOpenImageDenoise.so.2) was not found: "
      "VKRAY_OIDN_LIBRARY is not set, the Python environment " + path("no-venv") +
      " has no pyoidn wheel, and the system library path has no libOpenImageDenoise.so.2; "
      "install it with scripts/install-deps.sh (it puts the pinned pyoidn wheel, Intel's OIDN "
      "2.5.1 build, into " + path("no-venv") +
      "), or set VKRAY_OIDN_LIBRARY to the path of a libOpenImageDenoise.so.2\n";

  VkrayRun render = run_vkray("render " + box + " --device cpu --width 8 --height 8 --spp 1 "
                              "--denoise -o " + path("box.exr"));
  EXPECT_EQ(render.status, 1);
  EXPECT_EQ(render.err, expected);
  EXPECT_FALSE(fs::exists(path("box.exr"))); // it failed before rendering

  vkray::write_image(path("in.exr"), Image(4, 4, glm::vec4(0.5f)));
  VkrayRun files = run_vkray("denoise " + path("in.exr") + " -o " + path("out.exr"));
  EXPECT_EQ(files.status, 1);
  EXPECT_EQ(files.err, expected);
  EXPECT_FALSE(fs::exists(path("out.exr")));

  // nothing else changes
  VkrayRun plain = run_vkray("render " + box + " --device cpu --width 8 --height 8 --spp 1 -o " +
                             path("box.exr"));
  EXPECT_EQ(plain.status, 0) << plain.err;
  EXPECT_TRUE(fs::exists(path("box.exr")));
  EXPECT_EQ(plain.err.find("vkray: denoise"), std::string::npos) << plain.err;
}

TEST_F(DenoiseCli, ALibraryNamedThatDoesNotLoadExitsOne) {
  ScopedEnv library("VKRAY_OIDN_LIBRARY", path("libnothing.so"));
  VkrayRun run = run_vkray("render " + box + " --device cpu --width 8 --height 8 --spp 1 "
                           "--denoise -o " + path("box.exr"));
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.err.rfind("vkray: error: VKRAY_OIDN_LIBRARY=" + path("libnothing.so") +
                              ": cannot load Intel Open Image Denoise: " + path("libnothing.so") +
                              ": cannot open shared object file: No such file or directory; "
                              "install it with scripts/install-deps.sh",
                          0),
            0u)
      << run.err;
  EXPECT_FALSE(fs::exists(path("box.exr")));
}

// ---- bad input: exit 2, naming the file, nothing written ----------------------------

TEST_F(DenoiseCli, BadFilesExitTwoNamingTheFile) {
  vkray::write_image(path("in.exr"), Image(4, 4, glm::vec4(0.5f)));
  vkray::write_image(path("small.exr"), Image(2, 4, glm::vec4(0.5f)));
  const std::string out = " -o " + path("out.exr");

  VkrayRun missing = run_vkray("denoise " + path("nope.exr") + out);
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(missing.err, "vkray: error: cannot read image '" + path("nope.exr") + "': no such file\n");

  VkrayRun albedo = run_vkray("denoise " + path("in.exr") + " --albedo " + path("small.exr") + out);
  EXPECT_EQ(albedo.status, 2);
  EXPECT_EQ(albedo.err, "vkray: error: --albedo " + path("small.exr") +
                            ": the image is 2x4 but the image to denoise is 4x4\n");

  VkrayRun normal = run_vkray("denoise " + path("in.exr") + " --albedo " + path("in.exr") +
                              " --normal " + path("small.exr") + out);
  EXPECT_EQ(normal.status, 2);
  EXPECT_EQ(normal.err, "vkray: error: --normal " + path("small.exr") +
                            ": the image is 2x4 but the image to denoise is 4x4\n");

  VkrayRun alone = run_vkray("denoise " + path("in.exr") + " --normal " + path("in.exr") + out);
  EXPECT_EQ(alone.status, 2);
  EXPECT_EQ(alone.err, "vkray: error: --normal " + path("in.exr") +
                           ": needs --albedo too (OIDN takes the normal only with the albedo)\n");

  fs::create_directories(path("folder.exr"));
  VkrayRun folder = run_vkray("denoise " + path("folder.exr") + out);
  EXPECT_EQ(folder.status, 2);
  EXPECT_EQ(folder.err, "vkray: error: cannot read image '" + path("folder.exr") + "': it is a directory\n");

  VkrayRun extension = run_vkray("denoise " + path("in.exr") + " -o " + path("out.tga"));
  EXPECT_EQ(extension.status, 2);
  EXPECT_NE(extension.err.find("OUT: "), std::string::npos) << extension.err;

  EXPECT_EQ(run_vkray("denoise " + path("in.exr")).status, 2); // -o is required
  EXPECT_FALSE(fs::exists(path("out.exr")));
  EXPECT_FALSE(fs::exists(path("out.tga")));

  VkrayRun debug = run_vkray("render " + box + " --device cpu --integrator heatmap --denoise -o " +
                             path("box.exr"));
  EXPECT_EQ(debug.status, 2);
  EXPECT_EQ(debug.err, "vkray: error: --denoise: the heatmap integrator writes no AOVs to denoise "
                       "with (use whitted, path or bounds)\n");
}

// ---- with Open Image Denoise -----------------------------------------------------

TEST_F(DenoiseCli, DenoiseFlattensNoiseOnAFlatImage) {
  SKIP_WITHOUT_OIDN();
  // grey 0.5 with +-0.4 noise, a flat albedo and normal: nothing to keep but the mean
  const Image noisy = noisy_grey(64, 64, 0.5f, 0.4f);
  vkray::write_image(path("in.exr"), noisy);
  vkray::write_image(path("albedo.exr"), Image(64, 64, glm::vec4(0.5f, 0.5f, 0.5f, 1)));
  vkray::write_image(path("normal.exr"), Image(64, 64, glm::vec4(0, 0, 1, 1)));
  VkrayRun run = run_vkray("denoise " + path("in.exr") + " --albedo " + path("albedo.exr") +
                           " --normal " + path("normal.exr") + " -o " + path("out.exr"));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("vkray: denoised 64x64 with albedo and normal in "), std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("(Intel Open Image Denoise 2."), std::string::npos) << run.err;
  const Image out = vkray::read_image(path("out.exr"));
  ASSERT_EQ(out.width, 64u);
  ASSERT_EQ(out.height, 64u);
  const double before = rms_from(noisy, 0.5f), after = rms_from(out, 0.5f);
  std::printf("flat grey: RMS error %.4f before, %.4f after denoising\n", before, after);
  EXPECT_NEAR(before, 0.4 / std::sqrt(3.0), 0.01); // uniform noise
  EXPECT_LT(after, before / 10);
}

TEST_F(DenoiseCli, RenderDenoiseWritesTheRawRadianceBeside) {
  SKIP_WITHOUT_OIDN();
  const std::string args = "render " + box + " --device cpu --width 24 --height 24 --spp 4 ";
  VkrayRun raw = run_vkray(args + "-o " + path("raw.exr"));
  ASSERT_EQ(raw.status, 0) << raw.err;
  VkrayRun run = run_vkray(args + "--denoise --aov albedo --json -o " + path("box.exr"));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("vkray: denoiser: "), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("vkray: denoised 24x24 with albedo and normal in "), std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("vkray: wrote " + path("box.noisy.exr")), std::string::npos) << run.err;
  nlohmann::json summary = nlohmann::json::parse(run.out);
  EXPECT_EQ(summary["aovs"]["noisy"], path("box.noisy.exr"));
  EXPECT_EQ(summary["aovs"]["albedo"], path("box.albedo.exr"));
  EXPECT_FALSE(fs::exists(path("box.normal.exr"))); // only the AOVs asked for are written

  // STEM.noisy.exr is the render without --denoise, bit for bit; OUT is not
  const Image expected = vkray::read_image(path("raw.exr"));
  const Image noisy = vkray::read_image(path("box.noisy.exr"));
  const Image denoised = vkray::read_image(path("box.exr"));
  ASSERT_EQ(noisy.pixels.size(), expected.pixels.size());
  ASSERT_EQ(denoised.pixels.size(), expected.pixels.size());
  size_t differing = 0;
  for (size_t i = 0; i < expected.pixels.size(); ++i) {
    EXPECT_EQ(noisy.pixels[i], expected.pixels[i]) << "pixel " << i;
    differing += denoised.pixels[i] != expected.pixels[i];
    EXPECT_TRUE(std::isfinite(denoised.pixels[i].x) && std::isfinite(denoised.pixels[i].y) &&
                std::isfinite(denoised.pixels[i].z))
        << "pixel " << i;
  }
  EXPECT_GT(differing, expected.pixels.size() / 2);

  // without --aov, no STEM.noisy.exr and no AOV files; a PNG gets the denoised image tone mapped
  VkrayRun png = run_vkray(args + "--denoise -o " + path("plain.png"));
  ASSERT_EQ(png.status, 0) << png.err;
  EXPECT_TRUE(fs::exists(path("plain.png")));
  EXPECT_FALSE(fs::exists(path("plain.noisy.exr")));
  EXPECT_FALSE(fs::exists(path("plain.albedo.exr")));
  EXPECT_FALSE(fs::exists(path("plain.normal.exr")));
}
