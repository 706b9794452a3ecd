// texture_table.cpp — image files and procedural textures -> TextureData and texel words.
//
// 8- and 16-bit files are read here through OpenImageIO (its module,
// core/image_codec.h) in their own type:
// 8-bit codes are kept as they are (one word a texel), the kernel and the
// C++ twin dividing by 255 (unpackUnorm4x8) or looking the code up in the
// sRGB decode table of exactly srgb_decode(c / 255.0f); 16-bit codes are
// divided by 65535 in float (then sRGB-decoded). OpenImageIO's own conversion
// to float (which read_image uses) is off by one ulp for about half the
// 8-bit codes. Float files (EXR, HDR) go through read_image, which takes them
// as linear.
#include "render/texture_table.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <system_error>

#include "core/captured_stderr.h"
#include "core/color.h"
#include "core/error.h"
#include "core/file.h"
#include "core/image_codec.h"
#include "core/image_io.h"
#include "core/limits.h"

namespace vkray {

// The layout is std430 in GLSL; this size is what the shaders see.

namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& s) {
  std::string q = "'";
  q += s;
  q += '\'';
  return q;
}

std::string lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

/// OpenImageIO's message, or a fallback when it left none: its first line
/// only (libpng gives four for one truncated file), cut to 200 characters.
std::string or_unknown(std::string message) {
  message = message.substr(0, message.find('\n'));
  while (!message.empty() && message.back() == ' ')
    message.pop_back();
  if (message.size() > 200) message = message.substr(0, 200) + "...";
  return message.empty() ? "unknown OpenImageIO error" : message;
}

/// The 8-bit pixels of an open file as one word a texel (r | g << 8 | b << 16
/// | a << 24, a grey file's code in r, g and b, alpha 255 where the file has
/// none), TEXEL_FORMAT_SRGB8_ALPHA8 when `decode` is set, else
/// TEXEL_FORMAT_RGBA8.
TexelImage pack_8bit_pixels(ImageReader& in, const std::string& what, bool decode) {
  const ImageHeader& spec = in.header();
  const int channels = spec.channels;
  std::vector<uint8_t> data(size_t(spec.width) * size_t(spec.height) * size_t(channels));
  if (std::string error = in.read(SampleType::uint8, data.data()); !error.empty())
    throw InputError(what + or_unknown(error));
  const int alpha = spec.alpha_channel; // -1 when the file has none
  const bool grey = channels < 3;
  TexelImage image{uint32_t(spec.width), uint32_t(spec.height),
                   decode ? TEXEL_FORMAT_SRGB8_ALPHA8 : TEXEL_FORMAT_RGBA8, {}};
  image.words.resize(size_t(image.width) * size_t(image.height));
  for (size_t i = 0; i < image.words.size(); ++i) {
    const uint8_t* p = &data[i * size_t(channels)];
    const uint32_t r = p[0], g = grey ? p[0] : p[1], b = grey ? p[0] : p[2];
    const uint32_t a = alpha >= 0 && alpha < channels ? p[alpha] : 255u;
    image.words[i] = r | g << 8 | b << 16 | a << 24;
  }
  return image;
}

/// The 16-bit pixels of an open file as linear RGBA float: code / 65535, the
/// colour channels sRGB-decoded when `decode` is set.
TexelImage decode_16bit_pixels(ImageReader& in, const std::string& what, bool decode) {
  const ImageHeader& spec = in.header();
  const int channels = spec.channels;
  std::vector<uint16_t> data(size_t(spec.width) * size_t(spec.height) * size_t(channels));
  if (std::string error = in.read(SampleType::uint16, data.data()); !error.empty())
    throw InputError(what + or_unknown(error));

  auto linear = [&](uint16_t code) { return float(code) / 65535.0f; };
  auto colour = [&](uint16_t code) { return decode ? srgb_decode(linear(code)) : linear(code); };
  const int alpha = spec.alpha_channel; // -1 when the file has none
  const bool grey = channels < 3;
  Image image(uint32_t(spec.width), uint32_t(spec.height));
  for (size_t i = 0; i < image.pixel_count(); ++i) {
    const uint16_t* p = &data[i * size_t(channels)];
    const glm::vec3 rgb =
        grey ? glm::vec3(colour(p[0])) : glm::vec3(colour(p[0]), colour(p[1]), colour(p[2]));
    const float a = alpha >= 0 && alpha < channels ? linear(p[alpha]) : 1.0f;
    image.pixels[i] = glm::vec4(rgb, a);
  }
  return float_texels(image);
}

void check_wrap_filter(const std::string& name, uint32_t wrap, uint32_t filter) {
  if (wrap != WRAP_REPEAT && wrap != WRAP_CLAMP && wrap != WRAP_MIRROR)
    throw InputError("texture " + quoted(name) + ": unknown wrap mode " + std::to_string(wrap) +
                     " (WRAP_REPEAT, WRAP_CLAMP or WRAP_MIRROR)");
  if (filter != FILTER_NEAREST && filter != FILTER_BILINEAR)
    throw InputError("texture " + quoted(name) + ": unknown filter " + std::to_string(filter) +
                     " (FILTER_NEAREST or FILTER_BILINEAR)");
}

void check_space(const char* what, uint32_t space) {
  if (space != TEXTURE_SPACE_UV && space != TEXTURE_SPACE_OBJECT)
    throw InputError(std::string(what) + " texture: unknown space " + std::to_string(space) +
                     " (TEXTURE_SPACE_UV or TEXTURE_SPACE_OBJECT)");
}

void check_scale(const char* what, float scale) {
  if (!(std::isfinite(scale) && scale > 0))
    throw InputError(std::string(what) + " texture: scale " + std::to_string(scale) +
                     " is not a finite positive number");
}

uint32_t image_flags(uint32_t wrap, uint32_t wrap_v, uint32_t filter) {
  return TEXTURE_IMAGE << TEXTURE_KIND_SHIFT | wrap << TEXTURE_WRAP_SHIFT |
         (wrap_v == WRAP_AS_U ? wrap : wrap_v) << TEXTURE_WRAP_V_SHIFT |
         filter << TEXTURE_FILTER_SHIFT;
}

} // namespace

// ---- Reading files ---------------------------------------------------------------

namespace {

/// The pixels of an opened image `in` (read_texture_image's rules); `float_file`
/// reads a float image, which OpenImageIO's conversion takes as linear. The
/// callers open it with straight alpha: colour kept as stored, as PNG and
/// glTF mean it, not multiplied by alpha.
template <typename ReadFloat>
TexelImage read_opened_texture(std::unique_ptr<ImageReader> in, const std::string& open_error,
                               const std::string& what, bool srgb, ReadFloat float_file) {
  if (!in) throw InputError(what + or_unknown(open_error));
  const ImageHeader& spec = in->header();
  if (spec.width <= 0 || spec.height <= 0 || spec.channels <= 0 || spec.depth > 1)
    throw InputError(what + "not a 2D image with pixels");
  // before the pixels are allocated: a small file may declare 100000 x 100000
  check_image_size(uint64_t(spec.width), uint64_t(spec.height), uint64_t(spec.channels),
                   what.substr(0, what.size() - 2));
  if (spec.type == SampleType::float32) {
    in.reset();
    return float_texels(float_file()); // linear as it is
  }
  const std::string colorspace = lowercase(in->attribute("oiio:ColorSpace"));
  const bool decode = srgb && colorspace != "linear";
  if (spec.type == SampleType::uint8) return pack_8bit_pixels(*in, what, decode);
  return decode_16bit_pixels(*in, what, decode);
}

} // namespace

uint64_t max_texel_bytes() {
  return std::min<uint64_t>(max_memory_bytes(), ((uint64_t(1) << 32) - 4) * 4);
}

TexelImage float_texels(const Image& image) {
  TexelImage t{image.width, image.height, TEXEL_FORMAT_RGBA32F, {}};
  t.words.reserve(4 * image.pixels.size());
  for (const glm::vec4& c : image.pixels)
    for (int k = 0; k < 4; ++k) t.words.push_back(std::bit_cast<uint32_t>(c[k]));
  return t;
}

TexelImage read_texture_image(const fs::path& path, bool srgb) {
  const std::string what = "cannot read texture " + quoted(path.string()) + ": ";
  std::error_code ec;
  if (!fs::exists(path, ec) && ec.value() != ELOOP) throw InputError(what + "no such file");
  if (fs::is_directory(path, ec)) throw InputError(what + "it is a directory");
  check_input_file(path, what.substr(0, what.size() - 2)); // regular: a FIFO must not block
  const ImageCodec& codec = image_codec(); // loaded before stderr is captured
  CapturedStderr decoder; // libpng's own error lines: vkray's message says it once
  std::string error;
  std::unique_ptr<ImageReader> in = codec.open_file(path.string(), true, error);
  TexelImage image =
      read_opened_texture(std::move(in), error, what, srgb, [&] { return read_image(path); });
  decoder.pass_on();
  return image;
}

TexelImage read_texture_bytes(const std::string& name, const std::vector<unsigned char>& bytes,
                              bool srgb) {
  const std::string what = "cannot read texture " + quoted(name) + ": ";
  // OpenImageIO picks its reader by the file name: name the format the bytes start with
  const bool png = bytes.size() >= 8 && bytes[0] == 0x89 && bytes[1] == 'P' && bytes[2] == 'N' &&
                   bytes[3] == 'G';
  const bool jpeg = bytes.size() >= 3 && bytes[0] == 0xff && bytes[1] == 0xd8 && bytes[2] == 0xff;
  if (!png && !jpeg) throw InputError(what + "the embedded image is neither PNG nor JPEG");
  const ImageCodec& codec = image_codec(); // loaded before stderr is captured
  CapturedStderr decoder; // libpng's own error lines: vkray's message says it once
  std::string error;
  std::unique_ptr<ImageReader> in = codec.open_memory(png ? "embedded.png" : "embedded.jpg",
                                                      bytes.data(), bytes.size(), true, error);
  TexelImage image = read_opened_texture(std::move(in), error, what, srgb, [&]() -> Image {
    throw InputError(what + "an embedded image must have 8- or 16-bit channels");
  });
  decoder.pass_on();
  return image;
}

// ---- TextureTable ----------------------------------------------------------------

uint32_t TextureTable::add_image(const fs::path& path, uint32_t wrap, uint32_t filter, bool srgb,
                                 uint32_t wrap_v) {
  check_wrap_filter(path.string(), wrap, filter);
  if (wrap_v != WRAP_AS_U) check_wrap_filter(path.string(), wrap_v, filter);
  std::error_code ec;
  fs::path canonical = fs::canonical(path, ec);
  if (ec) { // missing or unreachable: the reader says why (or reads it after all)
    read_texture_image(path, srgb);
    canonical = fs::absolute(path, ec).lexically_normal();
  }
  const std::string key = canonical.string();
  const uint32_t flags = image_flags(wrap, wrap_v, filter);
  if (auto it = entries_.find({key, srgb, flags}); it != entries_.end()) return it->second;

  auto file = files_.find({key, srgb});
  if (file == files_.end()) {
    const TexelImage image = read_texture_image(path, srgb);
    file = files_.emplace(std::make_pair(key, srgb), append_pixels(path.string(), image)).first;
  }
  const uint32_t index = push(image_data(file->second, flags));
  entries_.emplace(std::make_tuple(key, srgb, flags), index);
  return index;
}

uint32_t TextureTable::add_image_bytes(const std::string& name,
                                       const std::vector<unsigned char>& bytes, uint32_t wrap,
                                       uint32_t filter, bool srgb, uint32_t wrap_v) {
  check_wrap_filter(name, wrap, filter);
  if (wrap_v != WRAP_AS_U) check_wrap_filter(name, wrap_v, filter);
  const std::string key = "embedded:" + name;
  const uint32_t flags = image_flags(wrap, wrap_v, filter);
  if (auto it = entries_.find({key, srgb, flags}); it != entries_.end()) return it->second;
  auto file = files_.find({key, srgb});
  if (file == files_.end())
    file = files_.emplace(std::make_pair(key, srgb),
                          append_pixels(name, read_texture_bytes(name, bytes, srgb))).first;
  const uint32_t index = push(image_data(file->second, flags));
  entries_.emplace(std::make_tuple(key, srgb, flags), index);
  return index;
}

uint32_t TextureTable::add_image_pixels(const std::string& name, const Image& image, uint32_t wrap,
                                        uint32_t filter) {
  check_wrap_filter(name, wrap, filter);
  if (image.empty() || image.pixels.size() != image.pixel_count())
    throw InputError("texture " + quoted(name) + ": the image has no pixels or the wrong count");
  return push(image_data(append_pixels(name, float_texels(image)), image_flags(wrap, WRAP_AS_U, filter)));
}

uint32_t TextureTable::add_checker(const CheckerDesc& desc) {
  check_scale("checker", desc.scale);
  check_space("checker", desc.space);
  const uint32_t flags = TEXTURE_CHECKER << TEXTURE_KIND_SHIFT | desc.space << TEXTURE_SPACE_SHIFT;
  return push({0, 0, 0, flags, desc.scale, 0, 0, 0, desc.color_a, desc.color_b});
}

uint32_t TextureTable::add_noise(const NoiseDesc& desc) {
  if (desc.mode != NOISE_PERLIN && desc.mode != NOISE_TURBULENCE && desc.mode != NOISE_VEIN)
    throw InputError("noise texture: unknown mode " + std::to_string(desc.mode) +
                     " (NOISE_PERLIN, NOISE_TURBULENCE or NOISE_VEIN)");
  check_scale("noise", desc.scale);
  check_space("noise", desc.space);
  if (desc.octaves < 1 || desc.octaves > MAX_NOISE_OCTAVES)
    throw InputError("noise texture: " + std::to_string(desc.octaves) + " octaves (1 to " +
                     std::to_string(MAX_NOISE_OCTAVES) + ")");
  if (!std::isfinite(desc.vein_strength))
    throw InputError("noise texture: vein strength is not finite");
  const uint32_t flags = TEXTURE_NOISE << TEXTURE_KIND_SHIFT | desc.space << TEXTURE_SPACE_SHIFT |
                         desc.mode << TEXTURE_NOISE_SHIFT;
  return push({0, 0, 0, flags, desc.scale, float(desc.octaves), desc.vein_strength, 0,
               desc.color_a, desc.color_b});
}

TextureData TextureTable::image_data(const Pixels& p, uint32_t flags) {
  return {p.offset, p.width, p.height, flags | p.format << TEXTURE_FORMAT_SHIFT, 0, 0, 0,
          p.decode_table, {}, {}};
}

TextureTable::Pixels TextureTable::append_pixels(const std::string& name, const TexelImage& image) {
  const size_t texels = size_t(image.width) * size_t(image.height);
  if (texels == 0 || image.words.size() != texels * image.words_per_texel())
    throw InputError("texture " + quoted(name) + ": the image has no pixels or the wrong count");
  const bool srgb = image.format == TEXEL_FORMAT_SRGB8_ALPHA8;
  const bool float_format = image.format == TEXEL_FORMAT_RGBA32F;
  const size_t table = srgb && srgb_table_ < 0 ? SRGB_DECODE_TABLE_SIZE : 0;
  const size_t start = float_format ? (texels_.size() + 3) / 4 * 4 : texels_.size() + table;
  const uint64_t total = uint64_t(start) + image.words.size();
  if (total * 4 > max_texel_bytes())
    throw InputError("texture " + quoted(name) + " (" + std::to_string(image.width) + " x " +
                     std::to_string(image.height) + ") takes the texels to " +
                     format_bytes(total * 4) + ", over the limit of " +
                     format_bytes(max_texel_bytes()) + " " + raise_memory_hint());
  if (table != 0) { // the exact decode of each 8-bit code, once per table
    srgb_table_ = int64_t(texels_.size());
    for (uint32_t c = 0; c < SRGB_DECODE_TABLE_SIZE; ++c)
      texels_.push_back(std::bit_cast<uint32_t>(srgb_decode(float(c) / 255.0f)));
  }
  texels_.resize(start, 0); // a float image from a multiple of 4 words
  const Pixels p{uint32_t(start), image.width, image.height, image.format,
                 srgb ? uint32_t(srgb_table_) : 0u};
  texels_.reserve(total);
  const size_t row_words = size_t(image.width) * image.words_per_texel();
  for (uint32_t row = 0; row < image.height; ++row) { // bottom row first
    const auto first = image.words.begin() + ptrdiff_t(size_t(image.height - 1 - row) * row_words);
    texels_.insert(texels_.end(), first, first + ptrdiff_t(row_words));
  }
  return p;
}

uint32_t TextureTable::push(const TextureData& data) {
  textures_.push_back(data);
  return uint32_t(textures_.size() - 1);
}

} // namespace vkray
