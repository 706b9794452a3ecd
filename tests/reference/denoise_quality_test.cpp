// denoise_quality_test.cpp — Open Image Denoise on the path-traced Cornell box
// (scenes/cornell-box.json, 128x128, the CPU reference tracer, which is faster
// than lavapipe here): 16 spp denoised with its albedo and normal AOVs must be
// closer to a 4096 spp render than the raw 16 spp by >= 8 dB PSNR and closer
// than the raw 256 spp, and keep the edges (SSIM against the 4096 spp render,
// printed and bounded: >= 0.97). Metrics on the tone-mapped image (clamp, sRGB), as a
// viewer sees it: tests/reference/image_quality.h. Label "reference"; skipped,
// saying why, without OIDN (scripts/install-deps.sh installs it).
//
// The 4096 spp render takes some 18 minutes on the 2-core development machine,
// so it is kept in tests/reference/data/cornell-box-128-4096spp.exr, made with
//   vkray render scenes/cornell-box.json --width 128 --height 128 --spp 4096
//     --seed 4096 --device cpu -o tests/reference/data/cornell-box-128-4096spp.exr
// (a seed of its own, so its noise is independent of the renders here). Render
// it again when the Cornell box's image changes: the test checks that the
// 256 spp mean agrees with it.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "app/make_renderer.h"
#include "render/render_config.h"
#include "core/image_io.h"
#include "io/load_scene.h"
#include "reference/image_quality.h"
#include "render/denoise.h"
#include "render/scene_buffers.h"
#include "render/tonemap.h"

using namespace vkray;

namespace {

const std::filesystem::path reference_file =
    VKRAY_SOURCE_DIR "/tests/reference/data/cornell-box-128-4096spp.exr";

/// The display image: the default tone map (clamp, sRGB).
Image display(const Image& linear) { return tone_map(linear, ToneMapSettings{}); }

glm::dvec3 mean_rgb(const Image& image) {
  glm::dvec3 sum(0);
  for (const glm::vec4& p : image.pixels) sum += glm::dvec3(p);
  return sum / double(image.pixel_count());
}

} // namespace

TEST(DenoiseQuality, CornellBox16sppDenoisedBeats256sppRaw) {
  if (auto why = oidn_unavailable_reason())
    GTEST_SKIP() << "Open Image Denoise is not installed (scripts/install-deps.sh): " << *why;
  ASSERT_TRUE(std::filesystem::exists(reference_file)) << reference_file << " is missing";
  const Image reference = read_image(reference_file);
  ASSERT_EQ(reference.width, 128u);
  ASSERT_EQ(reference.height, 128u);

  Scene scene = load_scene(VKRAY_SOURCE_DIR "/scenes/cornell-box.json");
  ASSERT_EQ(scene.settings.integrator, Integrator::path);
  // as `vkray render --spp N` renders: the pixel's strata are laid out for N
  auto render = [&](uint32_t spp, AovImages* aovs) {
    RenderConfig config = scene_render_config(scene);
    config.settings.width = config.settings.height = 128;
    config.settings.spp = spp;
    config.settings.seed = 0;
    config.denoise = aovs != nullptr; // the film keeps the albedo and normal AOVs
    SceneBuffers buffers = compile_scene(scene, config);
    auto renderer = app::make_renderer(buffers, config, {"cpu", false, false});
    renderer->render_samples(spp);
    if (aovs) *aovs = renderer->film().resolve_aovs();
    return renderer->film().resolve();
  };
  AovImages aovs;
  const Image raw16 = render(16, &aovs);
  const Image raw256 = render(256, nullptr);

  Denoiser denoiser;
  const Image denoised = denoiser.denoise(raw16, &aovs.albedo, &aovs.normal);

  // the reference is still the scene's image: the means agree within 1%
  glm::dvec3 ref_mean = mean_rgb(reference), mean256 = mean_rgb(raw256);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(mean256[c], ref_mean[c], 0.01 * ref_mean[c])
        << "channel " << c << ": the Cornell box's image has changed; render " << reference_file
        << " again (see this file's comment)";

  const Image ref_display = display(reference);
  const double psnr16 = test::psnr_db(display(raw16), ref_display);
  const double psnr256 = test::psnr_db(display(raw256), ref_display);
  const double psnr_denoised = test::psnr_db(display(denoised), ref_display);
  const double ssim16 = test::ssim(display(raw16), ref_display);
  const double ssim256 = test::ssim(display(raw256), ref_display);
  const double ssim_denoised = test::ssim(display(denoised), ref_display);
  std::printf("Cornell box 128x128 against 4096 spp (%s):\n"
              "  raw 16 spp:       PSNR %.2f dB, SSIM %.4f\n"
              "  raw 256 spp:      PSNR %.2f dB, SSIM %.4f\n"
              "  denoised 16 spp:  PSNR %.2f dB, SSIM %.4f (%+.2f dB over raw 16 spp)\n",
              denoiser.description().c_str(), psnr16, ssim16, psnr256, ssim256, psnr_denoised,
              ssim_denoised, psnr_denoised - psnr16);
  EXPECT_GE(psnr_denoised, psnr16 + 8);
  EXPECT_GT(psnr_denoised, psnr256);
  // edges kept: the structure closer to the reference than raw 256 spp's
  // (measured: 0.990 denoised, 0.951 raw 256 spp, 0.652 raw 16 spp)
  EXPECT_GE(ssim_denoised, 0.97);
  EXPECT_GT(ssim_denoised, ssim16);

  // left for a person to look at: the three renders beside the reference
  const char* out = std::getenv("VKRAY_TEST_OUTPUT");
  std::filesystem::path dir = std::filesystem::path(out ? out : "test-output") / "denoise";
  write_image(dir / "cornell-16spp.png", raw16);
  write_image(dir / "cornell-16spp-denoised.png", denoised);
  write_image(dir / "cornell-256spp.png", raw256);
  write_image(dir / "cornell-4096spp.png", reference);
}
