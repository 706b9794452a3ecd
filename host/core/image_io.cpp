// image_io.cpp — PNG, JPEG, EXR and PPM output and input: PNG written through
// libpng (core/png_file.h), the rest and all reading through OpenImageIO in
// its module (core/image_codec.h), loaded the first time it is needed.
//
// OpenImageIO's PNM writer writes P3 only when "pnm:binary" is 0.
#include "core/image_io.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <string>
#include <system_error>
#include <vector>

#include "core/captured_stderr.h"
#include "core/color.h"
#include "core/error.h"
#include "core/file.h"
#include "core/image_codec.h"
#include "core/limits.h"
#include "core/png_file.h"

namespace vkray {
namespace {

namespace fs = std::filesystem;

std::string lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

/// The OpenImageIO plugin name for a format.
const char* oiio_format_name(ImageFormat format) {
  switch (format) {
  case ImageFormat::png: return "png";
  case ImageFormat::jpeg: return "jpeg";
  case ImageFormat::exr: return "openexr";
  case ImageFormat::ppm_binary:
  case ImageFormat::ppm_ascii: return "pnm";
  }
  return "";
}

/// One display-encoded channel as an 8-bit code value: clamped to [0, 1]
/// (NaN to 0), rounded to nearest.
uint8_t quantise8(float encoded) {
  if (!(encoded > 0.0f))
    return 0;
  if (encoded >= 1.0f)
    return 255;
  const float code = std::round(encoded * 255.0f);
  return uint8_t(std::clamp(code, 0.0f, 255.0f));
}

/// One channel of linear colour as an 8-bit sRGB code value: clamped to
/// [0, 1] (NaN to 0), encoded, rounded to nearest.
uint8_t to_srgb8(float linear) {
  if (!(linear > 0.0f))
    return 0;
  if (linear >= 1.0f)
    return 255;
  return quantise8(srgb_encode(linear));
}

/// The pixels as tightly packed 8-bit RGB, top row first: sRGB-encoded from
/// linear, or quantised as they are when `encoded` is set.
std::vector<uint8_t> rgb8(const Image& image, bool encoded) {
  std::vector<uint8_t> bytes(image.pixel_count() * 3);
  for (size_t i = 0; i < image.pixel_count(); ++i) {
    const glm::vec4& p = image.pixels[i];
    for (int c = 0; c < 3; ++c)
      bytes[3 * i + size_t(c)] = encoded ? quantise8(p[c]) : to_srgb8(p[c]);
  }
  return bytes;
}

// Appends rather than `"'" + s + "'"`, on which GCC 12 at -O2 gives a false
// -Wrestrict warning.
std::string quoted(const fs::path& path) {
  std::string s = "'";
  s += path.string();
  s += '\'';
  return s;
}

/// OpenImageIO's message, or a fallback when it left none.
std::string or_unknown(std::string message) {
  while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
    message.pop_back();
  return message.empty() ? "unknown OpenImageIO error" : message;
}

/// Encodes `image` in `format` into `bytes`: PNG through libpng, the others
/// through OpenImageIO writing to memory, so that every write to the file is
/// ours to check. Returns "" on success, else the error. `channels` names
/// the EXR channels to write, the first channels.size() of RGBA (empty: all
/// four, R, G, B, A).
std::string encode_image(std::vector<unsigned char>& bytes, const Image& image, ImageFormat format,
                         bool encoded, const std::vector<std::string>& channels,
                         const ImageAttributes& attributes) {
  if (format == ImageFormat::png) return encode_png(rgb8(image, encoded), image.width, image.height, bytes);

  ImageEncoding e;
  e.format = oiio_format_name(format);
  ImageHeader& h = e.header;
  h.width = int(image.width);
  h.height = int(image.height);
  const bool is_exr = format == ImageFormat::exr;
  if (!is_exr) {
    h.channels = 3;
    h.type = SampleType::uint8;
    e.attributes.push_back({"oiio:ColorSpace", "sRGB"});
    if (format == ImageFormat::jpeg) {
      e.attributes.push_back({"Compression", "jpeg:95"});
      e.attributes.push_back({"jpeg:subsampling", "4:4:4"});
    }
    if (format == ImageFormat::ppm_binary || format == ImageFormat::ppm_ascii)
      e.integers.push_back({"pnm:binary", format == ImageFormat::ppm_binary ? 1 : 0});
    return image_codec().encode(e, rgb8(image, encoded).data(), bytes);
  }
  h.channels = channels.empty() ? 4 : int(channels.size());
  h.type = SampleType::float32;
  h.channel_names = channels;
  h.alpha_channel = h.channels == 4 ? 3 : -1; // OpenImageIO's own choice for 4 channels
  e.attributes.push_back({"compression", "zip"});
  e.attributes.insert(e.attributes.end(), attributes.begin(), attributes.end());
  if (h.channels == 4) return image_codec().encode(e, image.pixels.data(), bytes);
  std::vector<float> packed(image.pixel_count() * size_t(h.channels));
  for (size_t i = 0; i < image.pixel_count(); ++i)
    for (int c = 0; c < h.channels; ++c) packed[i * size_t(h.channels) + size_t(c)] = image.pixels[i][c];
  return image_codec().encode(e, packed.data(), bytes);
}

/// The first line of OpenImageIO's message (libpng gives several for one
/// truncated file), cut to a sensible length.
std::string first_line(const std::string& message) {
  std::string line = or_unknown(message);
  line = line.substr(0, line.find('\n'));
  if (line.size() > 200) line = line.substr(0, 200) + "...";
  return line;
}

} // namespace

void check_image_size(uint64_t width, uint64_t height, uint64_t channels, const std::string& name) {
  const uint64_t texels = width * height; // both below 2^31: no overflow
  if (texels > max_texels() || channels > 64)
    throw InputError(name + ": the image is " + std::to_string(width) + " x " +
                     std::to_string(height) + " pixels, more than the " +
                     std::to_string(max_texels()) +
                     " pixels an image may have " + raise_memory_hint());
}

ImageFormat image_format_for(const fs::path& path, bool ppm_ascii) {
  const std::string ext = lowercase(path.extension().string());
  if (ext == ".png")
    return ImageFormat::png;
  if (ext == ".jpg" || ext == ".jpeg")
    return ImageFormat::jpeg;
  if (ext == ".exr")
    return ImageFormat::exr;
  if (ext == ".ppm")
    return ppm_ascii ? ImageFormat::ppm_ascii : ImageFormat::ppm_binary;
  if (ext.empty())
    throw InputError("OUT: '" + path.string() +
                     "' has no image extension (use .png, .jpg, .exr or .ppm)");
  throw InputError("OUT: unsupported image extension '" + path.extension().string() +
                   "' (use .png, .jpg, .exr or .ppm)");
}

namespace {

/// write_image, write_display_image and write_exr_channels: `encoded` says
/// the pixels are display-encoded already; `channels` as encode_image.
void write_any_image(const fs::path& path, const Image& image, bool ppm_ascii, bool encoded,
                     const std::vector<std::string>& channels = {},
                     const ImageAttributes& attributes = {}) {
  const ImageFormat format = image_format_for(path, ppm_ascii);
  const std::string what = "cannot write image " + quoted(path) + ": ";
  if (image.empty())
    throw RuntimeError(what + "the image has no pixels (" + std::to_string(image.width) + " x " +
                       std::to_string(image.height) + ")");
  if (image.pixels.size() != image.pixel_count())
    throw RuntimeError(what + "the image holds " + std::to_string(image.pixels.size()) +
                       " pixels, not " + std::to_string(image.width) + " x " +
                       std::to_string(image.height));
  if (image.width > uint32_t(INT_MAX) || image.height > uint32_t(INT_MAX))
    throw RuntimeError(what + "the image is too large");

  std::error_code ec;
  if (const fs::path parent = path.parent_path(); !parent.empty()) {
    fs::create_directories(parent, ec);
    if (ec)
      throw RuntimeError(what + "cannot create directory " + quoted(parent) + ": " + ec.message());
  }

  std::vector<unsigned char> bytes;
  const std::string error = encode_image(bytes, image, format, encoded, channels, attributes);
  if (!error.empty())
    throw RuntimeError(what + error);
  write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

} // namespace

void write_image(const fs::path& path, const Image& image, bool ppm_ascii) {
  write_any_image(path, image, ppm_ascii, false);
}

void write_image(const fs::path& path, const Image& image, bool ppm_ascii,
                 const ImageAttributes& attributes) {
  write_any_image(path, image, ppm_ascii, false, {}, attributes);
}

void write_display_image(const fs::path& path, const Image& display, bool ppm_ascii) {
  if (image_format_for(path, ppm_ascii) == ImageFormat::exr)
    throw RuntimeError("cannot write image " + quoted(path) +
                       ": EXR holds linear radiance, not display-encoded pixels (use write_image)");
  write_any_image(path, display, ppm_ascii, true);
}

void write_exr_channels(const fs::path& path, const Image& image,
                        const std::vector<std::string>& channel_names) {
  if (image_format_for(path) != ImageFormat::exr)
    throw InputError("OUT: '" + path.string() + "' is not an .exr file (channels " +
                     std::to_string(channel_names.size()) + " of linear float)");
  if (channel_names.empty() || channel_names.size() > 4)
    throw RuntimeError("cannot write image " + quoted(path) + ": " +
                       std::to_string(channel_names.size()) + " channels (1 to 4 are written)");
  write_any_image(path, image, false, false, channel_names);
}

bool can_write_exr() { return image_codec().can_write(oiio_format_name(ImageFormat::exr)); }

Image read_image(const fs::path& path) {
  const std::string what = "cannot read image " + quoted(path) + ": ";
  std::error_code ec;
  if (!fs::exists(path, ec) && ec.value() != ELOOP)
    throw InputError(what + "no such file");
  if (fs::is_directory(path, ec))
    throw InputError(what + "it is a directory");
  check_input_file(path, what.substr(0, what.size() - 2)); // a regular file: a FIFO or /dev/zero must not block
  const ImageCodec& codec = image_codec(); // loaded before stderr is captured
  CapturedStderr decoder; // libpng's own error lines: vkray's message says it once
  std::string error;
  std::unique_ptr<ImageReader> in = codec.open_file(path.string(), false, error);
  if (!in)
    throw InputError(what + first_line(error));

  const ImageHeader& spec = in->header();
  const int channels = spec.channels;
  if (spec.width <= 0 || spec.height <= 0 || channels <= 0 || spec.depth > 1)
    throw InputError(what + "not a 2D image with pixels");
  check_image_size(uint64_t(spec.width), uint64_t(spec.height), uint64_t(channels), path.string());
  std::vector<float> data(size_t(spec.width) * size_t(spec.height) * size_t(channels));
  if (error = in->read(SampleType::float32, data.data()); !error.empty())
    throw InputError(what + first_line(error));

  // Integer files hold display-referred (sRGB) values unless they say otherwise.
  const std::string colorspace = lowercase(in->attribute("oiio:ColorSpace"));
  const bool decode = spec.type != SampleType::float32 && colorspace != "linear";
  const int alpha = spec.alpha_channel; // -1 when the file has none
  const bool grey = channels < 3;

  Image image(uint32_t(spec.width), uint32_t(spec.height));
  for (size_t i = 0; i < image.pixel_count(); ++i) {
    const float* p = &data[i * size_t(channels)];
    glm::vec3 rgb = grey ? glm::vec3(p[0]) : glm::vec3(p[0], p[1], p[2]);
    if (decode)
      rgb = srgb_decode(rgb);
    const float a = alpha >= 0 && alpha < channels ? p[alpha] : 1.0f;
    image.pixels[i] = glm::vec4(rgb, a);
  }
  decoder.pass_on();
  return image;
}

} // namespace vkray
