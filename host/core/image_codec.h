// image_codec.h — the part of OpenImageIO that vkray calls, behind an
// interface that a module loaded at run time implements
// (host/oiio/oiio_codec.cpp, built as libvkray_oiio.so beside the vkray
// executable).
//
// Why a module: Debian 12's OpenImageIO 2.4 pulls in 261 shared libraries
// (OpenCV, GDCM, FFmpeg, OpenBLAS, ...). Linked into vkray, the dynamic loader
// spent 0.25-0.3 CPU s binding their symbols at every start, before main():
// more than the rest of a warm `vkray render --spp 1`, and the same again
// for `vkray --help` or each of the tests' hundreds of runs of the binary
// (bench/README.md, "Process start"). Now OpenImageIO loads the first time
// an image is read, or written in a format other than PNG (core/png_file.h
// writes PNG through libpng): a render to PNG of a scene without image
// textures never loads it.
//
// The module is looked for, first to last:
//   1. $VKRAY_IMAGE_MODULE (the module's path; set, it must load),
//   2. beside the running executable (/proc/self/exe's folder),
//   3. the build folder it was built in (tests and benchmarks run from
//      folders of their own).
// Errors cross the boundary as strings, never as exceptions: the callers
// (core/image_io.cpp, render/texture_table.cpp, render/film_file.cpp) throw
// vkray's own, naming the file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace vkray {

/// Named string attributes of an image file's header ({"vkray:spp", "64"}).
using ImageAttributes = std::vector<std::pair<std::string, std::string>>;

/// The type of one channel value.
enum class SampleType : uint32_t {
  uint8,   ///< 8-bit unsigned integer codes
  uint16,  ///< 16-bit unsigned integer codes (a file's other integer types read as these)
  float32, ///< 32-bit float (a file's half and double read as these)
};

/// What an image file's header says (OpenImageIO's ImageSpec, the fields
/// vkray reads or writes).
struct ImageHeader {
  int width = 0, height = 0, depth = 1, channels = 0;
  SampleType type = SampleType::float32; ///< reading: the file's; writing: the pixels'
  int alpha_channel = -1;                ///< -1: none (writing too: set it for RGBA)
  std::vector<std::string> channel_names; ///< empty when writing: R, G, B, A
  int x = 0, y = 0;                       ///< the data window's origin
  int full_x = 0, full_y = 0;             ///< the display window; width 0 when writing:
  int full_width = 0, full_height = 0;    ///<   the data window's
};

/// An open image file or image in memory.
class ImageReader {
public:
  virtual ~ImageReader() = default;
  virtual const ImageHeader& header() const = 0;
  /// The header's string attribute `name` ("" when it has none).
  virtual std::string attribute(const std::string& name) const = 0;
  /// Reads every channel of every pixel, top row first, as `type` into
  /// `pixels` (width * height * channels values); "" or the reader's error.
  virtual std::string read(SampleType type, void* pixels) = 0;
};

/// How to encode an image (ImageCodec::encode).
struct ImageEncoding {
  std::string format;  ///< OpenImageIO's writer: "png", "jpeg", "openexr", "pnm"
  ImageHeader header;  ///< header.type is the pixels'
  ImageAttributes attributes;                          ///< string attributes
  std::vector<std::pair<std::string, int>> integers;   ///< integer attributes ("pnm:binary")
};

/// The module's functions.
class ImageCodec {
public:
  virtual ~ImageCodec() = default;
  /// Opens the image file at `path`, its colour kept as stored when it has
  /// alpha and `straight_alpha` is set (else OpenImageIO multiplies it by
  /// alpha); nullptr, with `error` set, when it cannot.
  virtual std::unique_ptr<ImageReader> open_file(const std::string& path, bool straight_alpha,
                                                 std::string& error) const = 0;
  /// As open_file for an image in memory (the bytes outlive the reader),
  /// the reader chosen by the extension of `name` ("embedded.png").
  virtual std::unique_ptr<ImageReader> open_memory(const std::string& name, const unsigned char* bytes,
                                                   size_t size, bool straight_alpha,
                                                   std::string& error) const = 0;
  /// Encodes `pixels` (header's width * height * channels values of
  /// header.type, top row first) into `bytes`; "" or the writer's error.
  virtual std::string encode(const ImageEncoding& encoding, const void* pixels,
                             std::vector<unsigned char>& bytes) const = 0;
  /// Whether this OpenImageIO has a writer for `format`.
  virtual bool can_write(const std::string& format) const = 0;
};

/// The module's entry point, `extern "C"`, by this name: the codec for
/// IMAGE_CODEC_ABI, or nullptr when the module was built for another.
inline constexpr const char* IMAGE_CODEC_ENTRY = "vkray_image_codec";
inline constexpr uint32_t IMAGE_CODEC_ABI = 1;
using ImageCodecEntry = const ImageCodec* (*)(uint32_t abi);

/// The module's codec, loaded on the first call (any thread; later calls
/// wait for it). Throws RuntimeError naming each place looked in and why
/// the module did not load there.
const ImageCodec& image_codec();

/// Whether the module is loaded (tests: a PNG render must not load it).
bool image_codec_loaded();

} // namespace vkray
