// image_module_test.cpp — OpenImageIO in its module (core/image_codec.h): vkray
// starts without it, a PNG render never loads it, an EXR needs it and says
// where it looked when it cannot load; PNG through libpng reads back exactly.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>
#include <OpenImageIO/imageio.h>

#include "app/run_vkray.h"
#include "core/image_codec.h"
#include "core/image_io.h"

namespace fs = std::filesystem;

namespace {

using vkray::test::run_vkray;

class ImageModule : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vkray-image-module-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

const std::string scenes = VKRAY_SOURCE_DIR "/scenes/";
const std::string missing_module = "VKRAY_IMAGE_MODULE=/nonexistent/libvkray_oiio.so";

} // namespace

TEST_F(ImageModule, VkrayStartsWithoutOpenImageIO) {
  // the dynamic loader lists what it loads at start, and exits
  vkray::test::VkrayRun listing = run_vkray("--version", {}, "LD_TRACE_LOADED_OBJECTS=1");
  EXPECT_EQ(listing.status, 0);
  EXPECT_NE(listing.out.find("libvulkan"), std::string::npos) << listing.out;
  EXPECT_EQ(listing.out.find("libOpenImageIO"), std::string::npos) << listing.out;
  EXPECT_EQ(listing.out.find("libvkray_oiio"), std::string::npos) << listing.out;
}

TEST_F(ImageModule, APngRenderNeverLoadsItAndAnExrSaysWhereItLooked) {
  const fs::path png = dir_ / "spheres.png", exr = dir_ / "spheres.exr";
  const std::string render = "render " + scenes + "spheres.json --device cpu --width 24 --height 16 --spp 1 -o ";
  vkray::test::VkrayRun ok = run_vkray(render + png.string(), {}, missing_module);
  ASSERT_EQ(ok.status, 0) << ok.err;
  const vkray::Image image = vkray::read_image(png); // this process loads the module
  EXPECT_EQ(image.width, 24u);
  EXPECT_EQ(image.height, 16u);

  vkray::test::VkrayRun failed = run_vkray(render + exr.string(), {}, missing_module);
  EXPECT_EQ(failed.status, 1);
  EXPECT_NE(failed.err.find("vkray: error: cannot load vkray's image module (OpenImageIO) from "
                            "$VKRAY_IMAGE_MODULE:\n  VKRAY_IMAGE_MODULE: /nonexistent/libvkray_oiio.so: "),
            std::string::npos)
      << failed.err;
  EXPECT_FALSE(fs::exists(exr));
  EXPECT_EQ(std::vector<fs::path>(fs::directory_iterator(dir_), {}), std::vector<fs::path>{png});
}

TEST_F(ImageModule, WritingAPngLeavesItUnloadedAndReadingLoadsIt) {
  if (vkray::image_codec_loaded())
    GTEST_SKIP() << "an earlier test of this process loaded the module (ctest runs each test alone)";
  vkray::Image image(3, 2);
  for (size_t i = 0; i < image.pixel_count(); ++i)
    image.pixels[i] = glm::vec4(float(i) / 5.0f, 0.5f, 1.0f - float(i) / 5.0f, 1.0f);
  const fs::path png = dir_ / "small.png";
  vkray::write_image(png, image);
  EXPECT_FALSE(vkray::image_codec_loaded());
  vkray::write_display_image(dir_ / "display.png", image);
  EXPECT_FALSE(vkray::image_codec_loaded());
  vkray::read_image(png);
  EXPECT_TRUE(vkray::image_codec_loaded());
}

TEST_F(ImageModule, LibpngsPngIsEightBitSrgbRgbWithTheExactCodes) {
  vkray::Image display(4, 3);
  std::vector<uint8_t> expected;
  for (size_t i = 0; i < display.pixel_count(); ++i) {
    const uint8_t r = uint8_t(i * 20), g = uint8_t(255 - i * 7), b = uint8_t(i * i);
    display.pixels[i] = glm::vec4(float(r) / 255.0f, float(g) / 255.0f, float(b) / 255.0f, 0.25f);
    expected.insert(expected.end(), {r, g, b});
  }
  const fs::path png = dir_ / "codes.png";
  vkray::write_display_image(png, display);
  auto in = OIIO::ImageInput::open(png.string());
  ASSERT_TRUE(in) << OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.width, 4);
  EXPECT_EQ(spec.height, 3);
  EXPECT_EQ(spec.nchannels, 3); // alpha is dropped
  EXPECT_EQ(spec.format, OIIO::TypeDesc::UINT8);
  EXPECT_EQ(spec.get_string_attribute("oiio:ColorSpace"), "sRGB");
  std::vector<uint8_t> codes(expected.size());
  ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, codes.data())) << in->geterror();
  EXPECT_EQ(codes, expected);
}
