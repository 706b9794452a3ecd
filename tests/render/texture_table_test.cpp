// texture_table_test.cpp — TextureTable (host/render/texture_table.h): PNG,
// 16-bit PNG, PPM P3 and P6, EXR, HDR and JPEG files written into a fresh
// directory load to exact linear texels (8-bit codes sRGB-decoded, float
// files as they are), flipped so that uv (0, 0) is the bottom-left texel of
// the file; a file added twice is read once; bad files and bad parameters
// throw InputError naming the file.
#include "render/texture_table.h"

#include <bit>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "core/color.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/limits.h"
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

  /// Texel i of image t, decoded as the kernels decode it.
  static glm::vec4 texel(const TextureTable& table, const TextureData& t, uint32_t i) {
    return cpu::load_texel(table.texels(), t, i);
  }

  /// The four texels of the 2 x 2 texture `index`, checked against the file.
  void expect_flipped_codes(const TextureTable& table, uint32_t index, bool srgb = true) {
    const TextureData& t = table.textures()[index];
    ASSERT_EQ(t.width, 2u);
    ASSERT_EQ(t.height, 2u);
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) {
        // texel row j counts from the bottom: file row 1 - j
        EXPECT_EQ(texel(table, t, 2 * j + i), decoded(i, 1 - j, srgb))
            << "texel " << i << "," << j;
      }
    // uv (0, 0) side: the bottom-left texel of the file, at its centre
    const glm::vec4 bottom_left = cpu::evaluate_texture(table.textures(), table.texels(),
                                                        index, {0.25f, 0.25f}, glm::vec3(0));
    EXPECT_EQ(bottom_left, decoded(0, 1, srgb));
    const glm::vec4 top_right = cpu::evaluate_texture(table.textures(), table.texels(),
                                                      index, {0.75f, 0.75f}, glm::vec3(0));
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
  const TextureData& t = table.textures()[index];
  EXPECT_EQ(cpu::texture_format(t), TEXEL_FORMAT_SRGB8_ALPHA8);
  EXPECT_EQ(texel(table, t, 2).x, srgb_decode(188.0f / 255.0f));
  EXPECT_NEAR(texel(table, t, 2).x, 0.50289f, 1e-5f);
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
  // the sRGB decode table once, then one word a texel
  EXPECT_EQ(table.texels().size(), SRGB_DECODE_TABLE_SIZE + 8u);
  EXPECT_EQ(table.textures()[0].decode_table, 0u);
  EXPECT_EQ(table.textures()[1].decode_table, 0u);
  EXPECT_EQ(table.textures()[0].first_word, SRGB_DECODE_TABLE_SIZE);
  EXPECT_EQ(table.textures()[1].first_word, SRGB_DECODE_TABLE_SIZE + 4u); // after the first
}

TEST_F(TextureTableTest, SixteenBitGreyAndAlpha) {
  const std::vector<uint16_t> grey = {40000, 0, 65535, 257}; // 2 x 2, one channel
  TextureTable table;
  const TextureData t = table.textures()[table.add_image(
      write_oiio("g.png", 2, 2, 1, OIIO::TypeDesc::UINT16, grey.data()))];
  const float c = srgb_decode(40000.0f / 65535.0f);
  EXPECT_EQ(texel(table, t, 2), glm::vec4(c, c, c, 1)); // file (0, 0): texel (0, 1)
  EXPECT_EQ(texel(table, t, 1).x, srgb_decode(257.0f / 65535.0f));
  // RGBA 8-bit: alpha is coverage, never decoded, and the colour is not multiplied by it
  const std::vector<uint8_t> rgba = {188, 188, 188, 51};
  const TextureData a = table.textures()[table.add_image(
      write_oiio("a.png", 1, 1, 4, OIIO::TypeDesc::UINT8, rgba.data()))];
  EXPECT_EQ(texel(table, a, 0),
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
  EXPECT_EQ(texel(table, t, 0), image.at(0, 1)); // bottom row first
  EXPECT_EQ(texel(table, t, 1), image.at(1, 1));
  EXPECT_EQ(texel(table, t, 2), image.at(0, 0));
  EXPECT_EQ(texel(table, t, 3), image.at(1, 0));
  // Radiance RGBE: these values share exponents, so they survive exactly
  const std::vector<float> hdr = {0.5f, 1.0f, 2.0f, 0.25f, 4.0f, 0.125f}; // 2 x 1
  const TextureData h = table.textures()[table.add_image(
      write_oiio("a.hdr", 2, 1, 3, OIIO::TypeDesc::FLOAT, hdr.data()))];
  EXPECT_EQ(texel(table, h, 0), glm::vec4(0.5f, 1.0f, 2.0f, 1.0f));
  EXPECT_EQ(texel(table, h, 1), glm::vec4(0.25f, 4.0f, 0.125f, 1.0f));
}

TEST_F(TextureTableTest, JpegLoadsApproximately) {
  write_image(dir / "a.jpg", Image(8, 8, glm::vec4(0.2f, 0.5f, 0.8f, 1.0f)));
  TextureTable table;
  const TextureData t = table.textures()[table.add_image(dir / "a.jpg")];
  ASSERT_EQ(t.width, 8u);
  const glm::vec4 c = texel(table, t, 27);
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
  EXPECT_EQ(table.texels().size(), SRGB_DECODE_TABLE_SIZE + 4u);
  EXPECT_EQ(table.textures()[clamped].first_word, table.textures()[a].first_word);
  EXPECT_EQ(cpu::texture_wrap(table.textures()[clamped]), WRAP_CLAMP);
  EXPECT_EQ(cpu::texture_filter(table.textures()[clamped]), FILTER_NEAREST);
  // another decode is another file
  const uint32_t raw = table.add_image(png, WRAP_REPEAT, FILTER_BILINEAR, false);
  EXPECT_EQ(table.files_loaded(), 2u);
  EXPECT_EQ(table.texels().size(), SRGB_DECODE_TABLE_SIZE + 8u);
  EXPECT_EQ(cpu::texture_format(table.textures()[raw]), TEXEL_FORMAT_RGBA8);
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
      cpu::evaluate_texture(table.textures(), table.texels(), c, glm::vec2(0), {0.3f, 0.1f, 0.1f}),
      blue);
}

TEST_F(TextureTableTest, ImagePixelsInMemory) {
  Image image(1, 2);
  image.at(0, 0) = glm::vec4(1); // top
  image.at(0, 1) = glm::vec4(0.5f);
  TextureTable table;
  const TextureData t = table.textures()[table.add_image_pixels("mem", image, WRAP_MIRROR)];
  EXPECT_EQ(texel(table, t, 0), glm::vec4(0.5f));
  EXPECT_EQ(cpu::texture_wrap(t), WRAP_MIRROR);
}

/// The message of the InputError that `f` throws ("" if none).
template <typename F> std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// ---- Storage ------------------------------------------------------------------

TEST_F(TextureTableTest, EightBitTexelsAreOneWordOfCodes) {
  // RGBA 8-bit: r in the low byte, alpha in the high one, the codes as in the file
  const std::vector<uint8_t> rgba = {188, 7, 255, 51, /**/ 0, 128, 1, 255}; // 2 x 1
  TextureTable table;
  const TextureData t = table.textures()[table.add_image(
      write_oiio("a.png", 2, 1, 4, OIIO::TypeDesc::UINT8, rgba.data()))];
  EXPECT_EQ(cpu::texture_format(t), TEXEL_FORMAT_SRGB8_ALPHA8);
  EXPECT_EQ(t.first_word, SRGB_DECODE_TABLE_SIZE);
  EXPECT_EQ(table.texels()[t.first_word], 188u | 7u << 8 | 255u << 16 | 51u << 24);
  EXPECT_EQ(table.texels()[t.first_word + 1], 0u | 128u << 8 | 1u << 16 | 255u << 24);
  // the decode table holds srgb_decode(c / 255) of every code, as float bits
  for (uint32_t c = 0; c < SRGB_DECODE_TABLE_SIZE; ++c)
    ASSERT_EQ(std::bit_cast<float>(table.texels()[t.decode_table + c]),
              srgb_decode(float(c) / 255.0f))
        << "code " << c;
  // a grey file's code goes to r, g and b, alpha 255 (1) where the file has none
  const std::vector<uint8_t> grey = {9};
  const TextureData g = table.textures()[table.add_image(
      write_oiio("g.png", 1, 1, 1, OIIO::TypeDesc::UINT8, grey.data()), WRAP_REPEAT,
      FILTER_NEAREST, false)];
  EXPECT_EQ(cpu::texture_format(g), TEXEL_FORMAT_RGBA8);
  EXPECT_EQ(table.texels()[g.first_word], 9u | 9u << 8 | 9u << 16 | 255u << 24);
  EXPECT_EQ(texel(table, g, 0), glm::vec4(glm::vec3(9.0f / 255.0f), 1.0f));
  // unpack_unorm_4x8 is code / 255 exactly, for every code
  for (uint32_t c = 0; c < 256; ++c)
    ASSERT_EQ(cpu::unpack_unorm_4x8(c << 16).z, float(c) / 255.0f);
}

TEST_F(TextureTableTest, FloatTexelsFollowEightBitOnesAtAMultipleOfFourWords) {
  TextureTable table;
  const uint32_t png = table.add_image(write_bytes("p6.ppm", ppm_p6())); // 256 + 4 words
  const std::vector<uint8_t> one = {1, 2, 3};
  table.add_image(write_oiio("b.png", 1, 1, 3, OIIO::TypeDesc::UINT8, one.data())); // 1 word
  EXPECT_EQ(table.texels().size(), SRGB_DECODE_TABLE_SIZE + 5u);
  Image image(1, 1, glm::vec4(0.5f, -2.0f, 1e9f, 0.25f));
  const TextureData f = table.textures()[table.add_image_pixels("mem", image)];
  EXPECT_EQ(cpu::texture_format(f), TEXEL_FORMAT_RGBA32F);
  EXPECT_EQ(f.first_word, SRGB_DECODE_TABLE_SIZE + 8u); // 261 rounded up to 264
  EXPECT_EQ(table.texels().size(), SRGB_DECODE_TABLE_SIZE + 12u);
  EXPECT_EQ(texel(table, f, 0), image.pixels[0]);
  expect_flipped_codes(table, png);
}

TEST_F(TextureTableTest, TexelsAreBoundedByTheMemoryBudgetNotABinding) {
  // A 4096 x 2304 PNG: 9.4 M texels, 144 MiB at 16 bytes a texel (over one
  // 128 MiB storage buffer binding), 36 MiB at one word
  const uint32_t w = 4096, h = 2304;
  std::vector<uint8_t> grey(size_t(w) * h);
  for (size_t i = 0; i < grey.size(); ++i) grey[i] = uint8_t(i * 7 % 251);
  const fs::path big = write_oiio("big.png", int(w), int(h), 1, OIIO::TypeDesc::UINT8, grey.data());
  TextureTable table;
  const TextureData t = table.textures()[table.add_image(big, WRAP_REPEAT, FILTER_NEAREST)];
  EXPECT_EQ(table.texels().size(), SRGB_DECODE_TABLE_SIZE + size_t(w) * h);
  EXPECT_GT(size_t(w) * h * 16, size_t(128) << 20);
  // the last texel of the bottom row: file row h - 1
  const float c = srgb_decode(float(grey[size_t(h - 1) * w + w - 1]) / 255.0f);
  EXPECT_EQ(texel(table, t, w - 1), glm::vec4(c, c, c, 1));
}

TEST_F(TextureTableTest, TexelsPastTheMemoryBudgetAreRefused) {
  // with VKRAY_MAX_MEMORY at 1 MiB, four 128 x 128 float images fill the
  // texel words exactly and a fifth is refused, naming it, the total and the limit
  ASSERT_EQ(::setenv("VKRAY_MAX_MEMORY", "1M", 1), 0);
  EXPECT_EQ(max_texel_bytes(), uint64_t(1) << 20);
  TextureTable table;
  const Image image(128, 128, glm::vec4(0.5f));
  for (int k = 0; k < 4; ++k) table.add_image_pixels("fits", image);
  EXPECT_EQ(table.texels().size() * 4, size_t(1) << 20);
  const std::string m = input_error([&] { table.add_image_pixels("fifth", image); });
  ::unsetenv("VKRAY_MAX_MEMORY");
  EXPECT_EQ(m, "texture 'fifth' (128 x 128) takes the texels to 1.25 MiB, over the limit of "
               "1 MiB (set VKRAY_MAX_MEMORY to raise it)");
  EXPECT_EQ(table.size(), 4u);
  EXPECT_EQ(max_texel_bytes(), uint64_t(8) << 30);
}

// ---- Errors ---------------------------------------------------------------------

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
