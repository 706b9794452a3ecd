// image_io_test.cpp — image output and input: formats, exact 8-bit code
// values, bit-exact EXR, atomic writes and the error messages.
#include "core/image_io.h"

#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>
#include <OpenImageIO/imageio.h>

#include "core/color.h"
#include "core/error.h"

namespace vkray {
namespace {

namespace fs = std::filesystem;

constexpr float inf = std::numeric_limits<float>::infinity();
constexpr float nan = std::numeric_limits<float>::quiet_NaN();

/// A 4 x 2 image whose 8-bit sRGB codes are known (see expected_codes).
Image test_image() {
  Image image(4, 2);
  image.at(0, 0) = {0.0f, 0.5f, 1.5f, 1.0f};
  image.at(1, 0) = {-1.0f, 0.0031308f, 0.18f, 0.5f};
  image.at(2, 0) = {1.0f, 0.25f, 0.75f, 0.0f};
  image.at(3, 0) = {nan, inf, 0.001f, 1.0f};
  image.at(0, 1) = {0.01f, 0.05f, 0.9f, 1.0f};
  image.at(1, 1) = {0.5f, 0.5f, 0.5f, 0.25f};
  image.at(2, 1) = {-inf, 2.0f, 0.25f, 1.0f};
  image.at(3, 1) = {0.18f, 0.75f, 0.0f, 1.0f};
  return image;
}

/// test_image() clamped, sRGB-encoded and rounded: RGB, top row first.
const std::vector<int> expected_codes = {
    0,  188, 255, 0,   10,  118, 255, 137, 225, 0,   255, 3,   // row 0
    25, 63,  243, 188, 188, 188, 0,   255, 137, 118, 225, 0,   // row 1
};

std::string file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::set<std::string> directory_listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
    names.insert(entry.path().filename().string());
  return names;
}

/// Parses a P3 or P6 file by hand (independently of OpenImageIO).
struct Ppm {
  std::string magic;
  int width = 0, height = 0, maxval = 0;
  std::vector<int> samples;
};

Ppm parse_ppm(const std::string& bytes) {
  Ppm ppm;
  size_t pos = 0;
  auto token = [&]() {
    for (;;) {
      while (pos < bytes.size() && std::isspace((unsigned char)bytes[pos]))
        ++pos;
      if (pos < bytes.size() && bytes[pos] == '#') {
        while (pos < bytes.size() && bytes[pos] != '\n')
          ++pos;
        continue;
      }
      break;
    }
    const size_t start = pos;
    while (pos < bytes.size() && !std::isspace((unsigned char)bytes[pos]))
      ++pos;
    return bytes.substr(start, pos - start);
  };
  ppm.magic = token();
  ppm.width = std::stoi(token());
  ppm.height = std::stoi(token());
  ppm.maxval = std::stoi(token());
  const size_t count = size_t(ppm.width) * size_t(ppm.height) * 3;
  if (ppm.magic == "P6") {
    ++pos; // the single whitespace byte after maxval
    for (size_t i = 0; i < count && pos < bytes.size(); ++i)
      ppm.samples.push_back((unsigned char)bytes[pos++]);
  } else {
    for (size_t i = 0; i < count; ++i) {
      const std::string t = token();
      if (t.empty())
        break;
      ppm.samples.push_back(std::stoi(t));
    }
  }
  return ppm;
}

/// Reads a file's 8-bit RGB code values through OpenImageIO (no decoding).
std::vector<int> oiio_codes(const fs::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  EXPECT_TRUE(in) << OIIO::geterror();
  if (!in)
    return {};
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.nchannels, 3);
  EXPECT_EQ(spec.format, OIIO::TypeDesc::UINT8);
  std::vector<uint8_t> data(size_t(spec.width) * size_t(spec.height) * 3);
  EXPECT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, data.data())) << in->geterror();
  return {data.begin(), data.end()};
}

/// Checks that `read` holds exactly the decoded expected codes, alpha 1.
void expect_decoded_codes(const Image& read) {
  ASSERT_EQ(read.width, 4u);
  ASSERT_EQ(read.height, 2u);
  ASSERT_EQ(read.pixels.size(), 8u);
  for (size_t i = 0; i < 8; ++i) {
    for (int c = 0; c < 3; ++c) {
      const float expected = srgb_decode(float(expected_codes[3 * i + c]) / 255.0f);
      EXPECT_NEAR(read.pixels[i][c], expected, 1e-6f) << "pixel " << i << " channel " << c;
    }
    EXPECT_EQ(read.pixels[i].w, 1.0f) << "pixel " << i;
  }
}

class ImageIoTest : public ::testing::Test {
protected:
  void SetUp() override {
    static int counter = 0;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir = fs::temp_directory_path() / ("vkray-image-io-test-" + std::to_string(getpid()) + "-" +
                                       std::to_string(counter++) + "-" + info->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  fs::path dir;
};

TEST(ImageFormatFor, ByExtension) {
  EXPECT_EQ(image_format_for("a.png"), ImageFormat::png);
  EXPECT_EQ(image_format_for("a.jpg"), ImageFormat::jpeg);
  EXPECT_EQ(image_format_for("a.jpeg"), ImageFormat::jpeg);
  EXPECT_EQ(image_format_for("dir/a.exr"), ImageFormat::exr);
  EXPECT_EQ(image_format_for("a.ppm"), ImageFormat::ppm_binary);
  EXPECT_EQ(image_format_for("a.ppm", true), ImageFormat::ppm_ascii);
  EXPECT_EQ(image_format_for("a.png", true), ImageFormat::png);
  EXPECT_EQ(image_format_for("A.PNG"), ImageFormat::png);
  EXPECT_EQ(image_format_for("a.JPeG"), ImageFormat::jpeg);
}

TEST(ImageFormatFor, UnknownExtensionMessage) {
  try {
    image_format_for("out/render.xyz");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "OUT: unsupported image extension '.xyz' (use .png, .jpg, .exr or .ppm)");
  }
  try {
    image_format_for("render");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "OUT: 'render' has no image extension (use .png, .jpg, .exr or .ppm)");
  }
  EXPECT_THROW(image_format_for("render.tiff"), InputError);
}

TEST(ImageTest, ConstructAndAt) {
  Image image(3, 2, {0.1f, 0.2f, 0.3f, 0.4f});
  EXPECT_EQ(image.pixels.size(), 6u);
  EXPECT_EQ(image.at(2, 1), glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
  image.at(2, 0) = glm::vec4(1.0f);
  EXPECT_EQ(image.pixels[2], glm::vec4(1.0f));
  EXPECT_EQ(image.index(1, 1), 4u);
  EXPECT_TRUE(Image().empty());
  EXPECT_EQ(Image(2, 2).at(1, 1), glm::vec4(0, 0, 0, 1));
}

TEST_F(ImageIoTest, PngExactCodesAndRoundTrip) {
  const fs::path path = dir / "out.png";
  write_image(path, test_image());
  EXPECT_EQ(oiio_codes(path), expected_codes);
  expect_decoded_codes(read_image(path));
  EXPECT_EQ(directory_listing(dir), std::set<std::string>{"out.png"});
}

TEST_F(ImageIoTest, RewritingDecodedEightBitIsStable) {
  const fs::path a = dir / "a.png", b = dir / "b.png";
  write_image(a, test_image());
  write_image(b, read_image(a));
  EXPECT_FALSE(file_bytes(a).empty());
  EXPECT_EQ(oiio_codes(b), expected_codes);
}

TEST_F(ImageIoTest, PpmBinaryIsP6WithExactCodes) {
  const fs::path path = dir / "out.ppm";
  write_image(path, test_image());
  const std::string bytes = file_bytes(path);
  ASSERT_GE(bytes.size(), 2u);
  EXPECT_EQ(bytes.substr(0, 2), "P6");
  const Ppm ppm = parse_ppm(bytes);
  EXPECT_EQ(ppm.width, 4);
  EXPECT_EQ(ppm.height, 2);
  EXPECT_EQ(ppm.maxval, 255);
  EXPECT_EQ(ppm.samples, expected_codes);
  expect_decoded_codes(read_image(path));
  EXPECT_EQ(directory_listing(dir), std::set<std::string>{"out.ppm"});
}

TEST_F(ImageIoTest, PpmAsciiIsP3WithExactCodes) {
  const fs::path path = dir / "out.ppm";
  write_image(path, test_image(), /*ppm_ascii=*/true);
  const std::string bytes = file_bytes(path);
  ASSERT_GE(bytes.size(), 2u);
  EXPECT_EQ(bytes.substr(0, 2), "P3");
  const Ppm ppm = parse_ppm(bytes);
  EXPECT_EQ(ppm.width, 4);
  EXPECT_EQ(ppm.height, 2);
  EXPECT_EQ(ppm.maxval, 255);
  EXPECT_EQ(ppm.samples, expected_codes);
  expect_decoded_codes(read_image(path));
}

TEST_F(ImageIoTest, ExrIsBitExactLinearRgba) {
  Image image(3, 2);
  const float values[] = {0.0f, -0.0f, 0.5f, 1.5f, -1.0f, 1234.5678f, 1e-30f, 1e-40f /* denormal */,
                          3.0e38f, 0.1f, 0.2f, 0.3f, 0.0031308f, 65504.0f, 1e6f, -7.25f,
                          0.25f, 0.75f, 1.0f, 2.0f, 1.0f / 3.0f, 0.999f, 1e-7f, 42.0f};
  for (size_t i = 0; i < image.pixel_count(); ++i)
    image.pixels[i] = {values[4 * i], values[4 * i + 1], values[4 * i + 2], values[4 * i + 3]};
  const fs::path path = dir / "out.exr";
  write_image(path, image);
  const Image read = read_image(path);
  ASSERT_EQ(read.width, 3u);
  ASSERT_EQ(read.height, 2u);
  for (size_t i = 0; i < image.pixel_count(); ++i)
    for (int c = 0; c < 4; ++c)
      EXPECT_EQ(std::bit_cast<uint32_t>(read.pixels[i][c]),
                std::bit_cast<uint32_t>(image.pixels[i][c]))
          << "pixel " << i << " channel " << c << ": " << read.pixels[i][c] << " vs "
          << image.pixels[i][c];
  EXPECT_EQ(directory_listing(dir), std::set<std::string>{"out.exr"});

  auto in = OIIO::ImageInput::open(path.string());
  ASSERT_TRUE(in) << OIIO::geterror();
  EXPECT_EQ(in->spec().nchannels, 4);
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::FLOAT);
}

TEST_F(ImageIoTest, JpegWithinTolerance) {
  // Flat 8 x 8 blocks, so that JPEG's block transform loses almost nothing.
  Image image(16, 16);
  const glm::vec4 colours[4] = {
      {0.5f, 0.18f, 0.75f, 1},
      {0.0f, 1.0f, 0.25f, 1},
      {1.0f, 1.0f, 1.0f, 1},
      {0.05f, 0.01f, 0.9f, 1},
  };
  for (uint32_t y = 0; y < 16; ++y)
    for (uint32_t x = 0; x < 16; ++x)
      image.at(x, y) = colours[(y / 8) * 2 + x / 8];
  for (const char* name : {"out.jpg", "out.jpeg"}) {
    const fs::path path = dir / name;
    write_image(path, image);
    const Image read = read_image(path);
    ASSERT_EQ(read.width, 16u);
    ASSERT_EQ(read.height, 16u);
    for (size_t i = 0; i < read.pixel_count(); ++i) {
      const glm::vec3 want = srgb_encode(glm::vec3(image.pixels[i]));
      const glm::vec3 got = srgb_encode(glm::vec3(read.pixels[i]));
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(got[c], want[c], 3.0f / 255.0f) << name << " pixel " << i << " channel " << c;
      EXPECT_EQ(read.pixels[i].w, 1.0f);
    }
  }
  EXPECT_EQ(directory_listing(dir), (std::set<std::string>{"out.jpeg", "out.jpg"}));
}

TEST_F(ImageIoTest, CreatesMissingDirectories) {
  const fs::path path = dir / "not" / "yet" / "there" / "out.png";
  write_image(path, test_image());
  EXPECT_TRUE(fs::is_regular_file(path));
  EXPECT_EQ(directory_listing(path.parent_path()), std::set<std::string>{"out.png"});
  expect_decoded_codes(read_image(path));
}

TEST_F(ImageIoTest, ReplacesAnExistingFile) {
  const fs::path path = dir / "out.exr";
  write_image(path, Image(2, 2, glm::vec4(1.0f)));
  write_image(path, Image(2, 2, glm::vec4(0.25f)));
  EXPECT_EQ(read_image(path).at(1, 1), glm::vec4(0.25f));
  EXPECT_EQ(directory_listing(dir), std::set<std::string>{"out.exr"});
}

TEST_F(ImageIoTest, UnknownExtensionWritesNothing) {
  EXPECT_THROW(write_image(dir / "sub" / "out.xyz", test_image()), InputError);
  EXPECT_TRUE(directory_listing(dir).empty());
}

TEST_F(ImageIoTest, FailedRenameRemovesTemporaryFile) {
  // The target is a non-empty directory: the write succeeds, the rename fails.
  const fs::path path = dir / "out.png";
  fs::create_directories(path / "keep");
  try {
    write_image(path, test_image());
    FAIL() << "no RuntimeError";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(directory_listing(dir), std::set<std::string>{"out.png"});
  EXPECT_TRUE(fs::is_directory(path));
}

TEST_F(ImageIoTest, ParentIsAFile) {
  std::ofstream(dir / "file") << "x";
  const fs::path path = dir / "file" / "out.png";
  try {
    write_image(path, test_image());
    FAIL() << "no RuntimeError";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(directory_listing(dir), std::set<std::string>{"file"});
}

TEST_F(ImageIoTest, EmptyImageIsRefused) {
  EXPECT_THROW(write_image(dir / "out.png", Image()), RuntimeError);
  Image broken(2, 2);
  broken.pixels.pop_back();
  EXPECT_THROW(write_image(dir / "out.png", broken), RuntimeError);
  EXPECT_TRUE(directory_listing(dir).empty());
}

TEST_F(ImageIoTest, MissingFileIsInputError) {
  const fs::path path = dir / "missing.png";
  try {
    read_image(path);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST_F(ImageIoTest, GarbageFileIsInputError) {
  const fs::path path = dir / "garbage.png";
  std::ofstream(path) << "this is not a PNG file";
  try {
    read_image(path);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_image(dir), InputError);
}

TEST_F(ImageIoTest, ReadsGreyAndAlpha) {
  // A grey+alpha PNG written directly through OpenImageIO.
  const fs::path path = dir / "ga.png";
  {
    auto out = OIIO::ImageOutput::create(path.string());
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(2, 1, 2, OIIO::TypeDesc::UINT8);
    spec.alpha_channel = 1;
    ASSERT_TRUE(out->open(path.string(), spec)) << out->geterror();
    const uint8_t data[] = {188, 255, 0, 51};
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, data)) << out->geterror();
    ASSERT_TRUE(out->close());
  }
  const Image read = read_image(path);
  ASSERT_EQ(read.pixel_count(), 2u);
  const float grey = srgb_decode(188.0f / 255.0f);
  EXPECT_NEAR(read.at(0, 0).x, grey, 1e-6f);
  EXPECT_NEAR(read.at(0, 0).y, grey, 1e-6f);
  EXPECT_NEAR(read.at(0, 0).z, grey, 1e-6f);
  EXPECT_NEAR(read.at(0, 0).w, 1.0f, 1e-6f);
  EXPECT_EQ(read.at(1, 0).x, 0.0f);
  EXPECT_NEAR(read.at(1, 0).w, 0.2f, 1e-6f); // alpha is never decoded
}

} // namespace
} // namespace vkray
