// texture_table_test.cpp — TextureTable (host/render/texture_table.h): PNG,
// 16-bit PNG, PPM P3 and P6, EXR, HDR and JPEG files written into a fresh
// directory load to exact linear texels (8-bit codes sRGB-decoded, float
// files as they are), flipped so that uv (0, 0) is the bottom-left texel of
// the file; a file added twice is read once; bad files and bad parameters
// throw InputError naming the file.
#include "render/texture_table.h"

#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "core/color.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/textures.h"

namespace vkray {
namespace {

namespace fs = std::filesystem;

/// The 8-bit RGB codes of a 2 x 2 test file, top row first: (x, y) at 3 (2 y + x).
const std::vector<uint8_t> codes = {
    188, 0,   255, /**/ 10, 20, 30,  // top row: (0, 0), (1, 0)
    255, 128, 1,   /**/ 64, 3,  250, // bottom row: (0, 1), (1, 1)
};

/// The decoded colour of file pixel (x, y) (y = 0 the top row).
glm::vec4 decoded(int x, int y, bool srgb = true) {
  glm::vec4 c(1);
  for (int k = 0; k < 3; ++k) {
    float code = float(codes[size_t(3 * (2 * y + x) + k)]) / 255.0f;
    c[k] = srgb ? srgb_decode(code) : code;
  }
  return c;
}

class TextureTableTest : public ::testing::Test {
protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir = fs::temp_directory_path() /
          ("vkray_texture_table_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }

  /// Writes `data` (w x h, `channels` per pixel, top row first) with OpenImageIO.
  fs::path write_oiio(const std::string& name, int w, int h, int channels, OIIO::TypeDesc type,
                      const void* data) {
    const fs::path path = dir / name;
    auto out = OIIO::ImageOutput::create(path.string());
    EXPECT_TRUE(out) << OIIO::geterror();
    OIIO::ImageSpec spec(w, h, channels, type);
    spec.attribute("oiio:UnassociatedAlpha", 1); // write the codes as given
    EXPECT_TRUE(out->open(path.string(), spec)) << out->geterror();
    EXPECT_TRUE(out->write_image(type, data)) << out->geterror();
    EXPECT_TRUE(out->close());
    return path;
  }

  fs::path write_bytes(const std::string& name, const std::string& bytes) {
    const fs::path path = dir / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }

  /// The four texels of the 2 x 2 texture `index`, checked against the file.
  void expect_flipped_codes(const TextureTable& table, uint32_t index, bool srgb = true) {
    const TextureData& t = table.textures()[index];
    ASSERT_EQ(t.width, 2u);
    ASSERT_EQ(t.height, 2u);
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) {
        // texel row j counts from the bottom: file row 1 - j
        EXPECT_EQ(table.texels()[t.first_texel + 2 * j + i], decoded(i, 1 - j, srgb))
            << "texel " << i << "," << j;
      }
    // uv (0, 0) side: the bottom-left texel of the file, at its centre
    const glm::vec4 bottom_left = cpu::evaluate_texture(index, {0.25f, 0.25f}, glm::vec3(0),
                                                        table.textures(), table.texels());
    EXPECT_EQ(bottom_left, decoded(0, 1, srgb));
    const glm::vec4 top_right = cpu::evaluate_texture(index, {0.75f, 0.75f}, glm::vec3(0),
                                                      table.textures(), table.texels());
    EXPECT_EQ(top_right, decoded(1, 0, srgb));
  }

  fs::path dir;
};

std::string ppm_p3() {
  std::string s = "P3\n# a comment\n2 2\n255\n";
  for (size_t i = 0; i < codes.size(); ++i)
    s += std::to_string(codes[i]) + (i % 3 == 2 ? "\n" : " ");
  return s;
}

std::string ppm_p6() {
  std::string s = "P6\n2 2\n255\n";
  s.append(codes.begin(), codes.end());
  return s;
}

// ---- Formats --------------------------------------------------------------------

TEST_F(TextureTableTest, PngCodesDecodeExactlyAndFlip) {
  const fs::path png = write_oiio("a.png", 2, 2, 3, OIIO::TypeDesc::UINT8, codes.data());
  TextureTable table;
  const uint32_t index = table.add_image(png, WRAP_REPEAT, FILTER_NEAREST);
  expect_flipped_codes(table, index);
  // byte 188 -> srgb_decode(188 / 255) = 0.5029...: file pixel (0, 0) is texel (0, 1)
  EXPECT_EQ(table.texels()[2].x, srgb_decode(188.0f / 255.0f));
  EXPECT_NEAR(table.texels()[2].x, 0.50289f, 1e-5f);
}

TEST_F(TextureTableTest, PngWithoutSrgbKeepsCodeOverMax) {
  const fs::path png = write_oiio("a.png", 2, 2, 3, OIIO::TypeDesc::UINT8, codes.data());
  TextureTable table;
  expect_flipped_codes(table, table.add_image(png, WRAP_REPEAT, FILTER_NEAREST, false), false);
}

TEST_F(TextureTableTest, PpmAsciiAndBinary) {
  TextureTable table;
  expect_flipped_codes(table, table.add_image(write_bytes("p3.ppm", ppm_p3())));
  expect_flipped_codes(table, table.add_image(write_bytes("p6.ppm", ppm_p6())));
  EXPECT_EQ(table.files_loaded(), 2u);
  EXPECT_EQ(table.texels().size(), 8u);
  EXPECT_EQ(table.textures()[1].first_texel, 4u); // the second image follows the first
}

TEST_F(TextureTableTest, SixteenBitGreyAndAlpha) {
  const std::vector<uint16_t> grey = {40000, 0, 65535, 257}; // 2 x 2, one channel
  TextureTable table;
  const TextureData t = table.textures()[table.add_image(
      write_oiio("g.png", 2, 2, 1, OIIO::TypeDesc::UINT16, grey.data()))];
  const float c = srgb_decode(40000.0f / 65535.0f);
  EXPECT_EQ(table.texels()[t.first_texel + 2], glm::vec4(c, c, c, 1)); // file (0, 0): texel (0, 1)
  EXPECT_EQ(table.texels()[t.first_texel + 1].x, srgb_decode(257.0f / 65535.0f));
  // RGBA 8-bit: alpha is coverage, never decoded, and the colour is not multiplied by it
  const std::vector<uint8_t> rgba = {188, 188, 188, 51};
  const TextureData a = table.textures()[table.add_image(
      write_oiio("a.png", 1, 1, 4, OIIO::TypeDesc::UINT8, rgba.data()))];
  EXPECT_EQ(table.texels()[a.first_texel],
            glm::vec4(glm::vec3(srgb_decode(188.0f / 255.0f)), 51.0f / 255.0f));
}

TEST_F(TextureTableTest, ExrAndHdrStayLinear) {
  Image image(2, 2);
  image.at(0, 0) = {0.25f, 2.5f, -1.0f, 0.5f}; // top left
  image.at(1, 0) = {1e3f, 0.0f, 0.125f, 1.0f};
  image.at(0, 1) = {0.7f, 0.1f, 3.0f, 1.0f}; // bottom left
  image.at(1, 1) = {0.0f, 0.0f, 1.0f, 0.0f};
  write_image(dir / "a.exr", image);
  TextureTable table;
  const TextureData t = table.textures()[table.add_image(dir / "a.exr")];
  EXPECT_EQ(table.texels()[t.first_texel + 0], image.at(0, 1)); // bottom row first
  EXPECT_EQ(table.texels()[t.first_texel + 1], image.at(1, 1));
  EXPECT_EQ(table.texels()[t.first_texel + 2], image.at(0, 0));
  EXPECT_EQ(table.texels()[t.first_texel + 3], image.at(1, 0));
  // Radiance RGBE: these values share exponents, so they survive exactly
  const std::vector<float> hdr = {0.5f, 1.0f, 2.0f, 0.25f, 4.0f, 0.125f}; // 2 x 1
  const TextureData h = table.textures()[table.add_image(
      write_oiio("a.hdr", 2, 1, 3, OIIO::TypeDesc::FLOAT, hdr.data()))];
  EXPECT_EQ(table.texels()[h.first_texel], glm::vec4(0.5f, 1.0f, 2.0f, 1.0f));
  EXPECT_EQ(table.texels()[h.first_texel + 1], glm::vec4(0.25f, 4.0f, 0.125f, 1.0f));
}

TEST_F(TextureTableTest, JpegLoadsApproximately) {
  write_image(dir / "a.jpg", Image(8, 8, glm::vec4(0.2f, 0.5f, 0.8f, 1.0f)));
  TextureTable table;
  const TextureData t = table.textures()[table.add_image(dir / "a.jpg")];
  ASSERT_EQ(t.width, 8u);
  const glm::vec4 c = table.texels()[t.first_texel + 27];
  EXPECT_NEAR(srgb_encode(c.x), srgb_encode(0.2f), 2.0f / 255);
  EXPECT_NEAR(srgb_encode(c.y), srgb_encode(0.5f), 2.0f / 255);
  EXPECT_NEAR(srgb_encode(c.z), srgb_encode(0.8f), 2.0f / 255);
}

// ---- Sharing --------------------------------------------------------------------

TEST_F(TextureTableTest, AFileUsedTwiceIsLoadedOnce) {
  const fs::path png = write_oiio("a.png", 2, 2, 3, OIIO::TypeDesc::UINT8, codes.data());
  fs::create_directories(dir / "sub");
  TextureTable table;
  const uint32_t a = table.add_image(png, WRAP_REPEAT, FILTER_BILINEAR);
  const uint32_t b =
      table.add_image(dir / "sub" / ".." / "." / "a.png", WRAP_REPEAT, FILTER_BILINEAR);
  EXPECT_EQ(a, b);
  const uint32_t clamped = table.add_image(png, WRAP_CLAMP, FILTER_NEAREST);
  EXPECT_NE(clamped, a);
  EXPECT_EQ(table.files_loaded(), 1u);
  EXPECT_EQ(table.texels().size(), 4u);
  EXPECT_EQ(table.textures()[clamped].first_texel, table.textures()[a].first_texel);
  EXPECT_EQ(cpu::texture_wrap(table.textures()[clamped]), WRAP_CLAMP);
  EXPECT_EQ(cpu::texture_filter(table.textures()[clamped]), FILTER_NEAREST);
  // another decode is another file
  const uint32_t raw = table.add_image(png, WRAP_REPEAT, FILTER_BILINEAR, false);
  EXPECT_EQ(table.files_loaded(), 2u);
  EXPECT_EQ(table.texels().size(), 8u);
  expect_flipped_codes(table, raw, false);
  EXPECT_EQ(table.size(), 3u);
}

// ---- Procedural entries ---------------------------------------------------------

TEST_F(TextureTableTest, ProceduralEntries) {
  TextureTable table;
  const glm::vec4 red(1, 0, 0, 1), blue(0, 0, 1, 1);
  const uint32_t c = table.add_checker(
      {.scale = 4, .color_a = red, .color_b = blue, .space = TEXTURE_SPACE_OBJECT});
  const uint32_t n =
      table.add_noise({.mode = NOISE_VEIN, .scale = 2, .octaves = 5, .vein_strength = 7});
  const TextureData& tc = table.textures()[c];
  EXPECT_EQ(cpu::texture_kind(tc), TEXTURE_CHECKER);
  EXPECT_EQ(cpu::texture_space(tc), TEXTURE_SPACE_OBJECT);
  EXPECT_EQ(tc.scale, 4.0f);
  EXPECT_EQ(tc.color_a, red);
  EXPECT_EQ(tc.color_b, blue);
  const TextureData& tn = table.textures()[n];
  EXPECT_EQ(cpu::texture_kind(tn), TEXTURE_NOISE);
  EXPECT_EQ(cpu::texture_noise(tn), NOISE_VEIN);
  EXPECT_EQ(cpu::texture_space(tn), TEXTURE_SPACE_OBJECT);
  EXPECT_EQ(glm::vec3(tn.scale, tn.octaves, tn.vein_strength), glm::vec3(2, 5, 7));
  EXPECT_TRUE(table.texels().empty());
  // (0.3, 0.1, 0.1) * 4 is cell (1, 0, 0): odd
  EXPECT_EQ(
      cpu::evaluate_texture(c, glm::vec2(0), {0.3f, 0.1f, 0.1f}, table.textures(), table.texels()),
      blue);
}

TEST_F(TextureTableTest, ImagePixelsInMemory) {
  Image image(1, 2);
  image.at(0, 0) = glm::vec4(1); // top
  image.at(0, 1) = glm::vec4(0.5f);
  TextureTable table;
  const TextureData t = table.textures()[table.add_image_pixels("mem", image, WRAP_MIRROR)];
  EXPECT_EQ(table.texels()[t.first_texel], glm::vec4(0.5f));
  EXPECT_EQ(cpu::texture_wrap(t), WRAP_MIRROR);
}

// ---- Errors ---------------------------------------------------------------------

/// The message of the InputError that `f` throws ("" if none).
template <typename F> std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_F(TextureTableTest, BadFilesNameTheFile) {
  TextureTable table;
  const fs::path missing = dir / "missing.png";
  std::string m = input_error([&] { table.add_image(missing); });
  EXPECT_NE(m.find(missing.string()), std::string::npos) << m;
  EXPECT_NE(m.find("no such file"), std::string::npos) << m;
  const fs::path junk = write_bytes("junk.png", "this is not a PNG");
  m = input_error([&] { table.add_image(junk); });
  EXPECT_NE(m.find(junk.string()), std::string::npos) << m;
  const fs::path truncated = write_bytes("short.ppm", "P6\n4 4\n255\nabc");
  m = input_error([&] { table.add_image(truncated); });
  EXPECT_NE(m.find(truncated.string()), std::string::npos) << m;
  m = input_error([&] { table.add_image(dir); });
  EXPECT_NE(m.find("directory"), std::string::npos) << m;
  EXPECT_TRUE(table.empty());
  EXPECT_TRUE(table.texels().empty());
}

TEST_F(TextureTableTest, BadParametersThrow) {
  const fs::path png = write_bytes("p6.ppm", ppm_p6());
  TextureTable table;
  std::string m = input_error([&] { table.add_image(png, 3, FILTER_NEAREST); });
  EXPECT_NE(m.find("wrap"), std::string::npos) << m;
  EXPECT_NE(m.find(png.string()), std::string::npos) << m;
  EXPECT_NE(input_error([&] { table.add_image(png, WRAP_CLAMP, 2); }).find("filter"),
            std::string::npos);
  EXPECT_NE(input_error([&] { table.add_checker({.scale = 0}); }).find("scale"), std::string::npos);
  EXPECT_NE(input_error([&] { table.add_checker({.space = 2}); }).find("space"), std::string::npos);
  EXPECT_NE(input_error([&] { table.add_noise({.mode = 3}); }).find("mode"), std::string::npos);
  EXPECT_NE(input_error([&] { table.add_noise({.octaves = 0}); }).find("octaves"),
            std::string::npos);
  EXPECT_NE(
      input_error([&] { table.add_noise({.octaves = MAX_NOISE_OCTAVES + 1}); }).find("octaves"),
      std::string::npos);
  EXPECT_NE(input_error([&] { table.add_noise({.scale = NAN}); }).find("scale"), std::string::npos);
  EXPECT_TRUE(table.empty());
}

} // namespace
} // namespace vkray
