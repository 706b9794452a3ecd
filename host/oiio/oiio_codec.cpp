// oiio_codec.cpp — core/image_codec.h's interface over OpenImageIO 2.4, built
// as the module libvkray_oiio.so (CMakeLists.txt), the only code of vkray that
// links OpenImageIO.
//
// OpenImageIO quirks handled here: errors are per object (geterror()) or
// global (OIIO::geterror()) and are always retrieved, so that OpenImageIO does
// not print them itself at exit; with a config, ImageInput::open takes the I/O
// proxy from the config's "oiio:ioproxy", and ImageOutput::open from the
// spec's, each as the address of the pointer.
#include <memory>
#include <string>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "core/image_codec.h"

namespace vkray {
namespace {

OIIO::TypeDesc type_desc(SampleType type) {
  switch (type) {
  case SampleType::uint8: return OIIO::TypeDesc::UINT8;
  case SampleType::uint16: return OIIO::TypeDesc::UINT16;
  case SampleType::float32: return OIIO::TypeDesc::FLOAT;
  }
  return OIIO::TypeDesc::FLOAT;
}

/// The file's channel type as image_codec.h's SampleType.
SampleType sample_type(const OIIO::TypeDesc& format) {
  if (format.is_floating_point()) return SampleType::float32;
  return format.basetype == OIIO::TypeDesc::UINT8 ? SampleType::uint8 : SampleType::uint16;
}

ImageHeader header_of(const OIIO::ImageSpec& spec) {
  ImageHeader h;
  h.width = spec.width;
  h.height = spec.height;
  h.depth = spec.depth;
  h.channels = spec.nchannels;
  h.type = sample_type(spec.format);
  h.alpha_channel = spec.alpha_channel;
  h.channel_names = spec.channelnames;
  h.x = spec.x;
  h.y = spec.y;
  h.full_x = spec.full_x;
  h.full_y = spec.full_y;
  h.full_width = spec.full_width;
  h.full_height = spec.full_height;
  return h;
}

/// Keeps the colour of files with alpha as stored (straight, as PNG and glTF
/// mean it) when `straight` is set.
OIIO::ImageSpec open_config(bool straight) {
  OIIO::ImageSpec config;
  if (straight) config.attribute("oiio:UnassociatedAlpha", 1);
  return config;
}

class OiioReader final : public ImageReader {
public:
  OiioReader(std::unique_ptr<OIIO::ImageInput> in, std::unique_ptr<OIIO::Filesystem::IOMemReader> memory)
      : memory_(std::move(memory)), in_(std::move(in)), header_(header_of(in_->spec())) {}
  ~OiioReader() override {
    in_->close();
    in_->geterror();
  }

  const ImageHeader& header() const override { return header_; }
  std::string attribute(const std::string& name) const override {
    return in_->spec().get_string_attribute(name);
  }
  std::string read(SampleType type, void* pixels) override {
    const OIIO::ImageSpec& spec = in_->spec();
    const OIIO::TypeDesc want = type_desc(type);
    bool ok = false;
    if (spec.format != want && spec.channelformats.empty() && spec.tile_width == 0) {
      // read_image would convert through a buffer of at least 64 scanlines
      // whatever the image's height (OpenImageIO 2.4's read_scanlines): 7.7
      // GB for a 10000001 x 1 PPM, the fuzzer's. The file's own type read
      // instead, converted by the same convert_image: the same values.
      std::vector<unsigned char> native(spec.image_bytes(true));
      ok = in_->read_native_scanlines(0, 0, spec.y, spec.y + spec.height, 0, 0, spec.nchannels,
                                      native.data()) &&
           OIIO::convert_image(spec.nchannels, spec.width, spec.height, 1, native.data(), spec.format,
                               OIIO::AutoStride, OIIO::AutoStride, OIIO::AutoStride, pixels, want,
                               OIIO::AutoStride, OIIO::AutoStride, OIIO::AutoStride);
    } else {
      ok = in_->read_image(0, 0, 0, header_.channels, want, pixels);
    }
    if (ok) return "";
    std::string message = in_->geterror();
    return message.empty() ? "unknown OpenImageIO error" : message;
  }

private:
  std::unique_ptr<OIIO::Filesystem::IOMemReader> memory_; // outlives in_
  std::unique_ptr<OIIO::ImageInput> in_;
  ImageHeader header_;
};

std::string or_unknown(std::string message) {
  return message.empty() ? "unknown OpenImageIO error" : message;
}

class OiioCodec final : public ImageCodec {
public:
  std::unique_ptr<ImageReader> open_file(const std::string& path, bool straight_alpha,
                                         std::string& error) const override {
    // no config unless straight alpha is asked for: OpenImageIO's plain open
    const OIIO::ImageSpec config = open_config(straight_alpha);
    auto in = OIIO::ImageInput::open(path, straight_alpha ? &config : nullptr);
    if (!in) {
      error = or_unknown(OIIO::geterror());
      return nullptr;
    }
    return std::make_unique<OiioReader>(std::move(in), nullptr);
  }

  std::unique_ptr<ImageReader> open_memory(const std::string& name, const unsigned char* bytes,
                                           size_t size, bool straight_alpha,
                                           std::string& error) const override {
    auto memory = std::make_unique<OIIO::Filesystem::IOMemReader>(bytes, size);
    OIIO::ImageSpec config = open_config(straight_alpha);
    void* proxy = memory.get();
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    auto in = OIIO::ImageInput::open(name, &config);
    if (!in) {
      error = or_unknown(OIIO::geterror());
      return nullptr;
    }
    return std::make_unique<OiioReader>(std::move(in), std::move(memory));
  }

  std::string encode(const ImageEncoding& e, const void* pixels,
                     std::vector<unsigned char>& bytes) const override {
    OIIO::Filesystem::IOVecOutput memory(bytes);
    auto out = OIIO::ImageOutput::create(e.format, &memory);
    if (!out) return "no OpenImageIO writer for " + e.format + ": " + or_unknown(OIIO::geterror());
    const ImageHeader& h = e.header;
    OIIO::ImageSpec spec(h.width, h.height, h.channels, type_desc(h.type));
    if (!h.channel_names.empty()) spec.channelnames = h.channel_names;
    spec.alpha_channel = h.alpha_channel;
    spec.x = h.x;
    spec.y = h.y;
    if (h.full_width > 0) {
      spec.full_x = h.full_x;
      spec.full_y = h.full_y;
      spec.full_width = h.full_width;
      spec.full_height = h.full_height;
    }
    for (const auto& [name, value] : e.attributes) spec.attribute(name, value);
    for (const auto& [name, value] : e.integers) spec.attribute(name, value);
    void* proxy = &memory;
    spec.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    if (!out->open("memory." + e.format, spec)) return or_unknown(out->geterror());
    if (!out->write_image(type_desc(h.type), pixels)) {
      std::string message = or_unknown(out->geterror());
      out->close();
      out->geterror();
      return message;
    }
    if (!out->close()) return or_unknown(out->geterror());
    return "";
  }

  bool can_write(const std::string& format) const override {
    auto out = OIIO::ImageOutput::create(format);
    if (!out) OIIO::geterror(); // clear it: the caller reports
    return bool(out);
  }
};

} // namespace
} // namespace vkray

extern "C" __attribute__((visibility("default"))) const vkray::ImageCodec*
vkray_image_codec(uint32_t abi) {
  static const vkray::OiioCodec codec;
  return abi == vkray::IMAGE_CODEC_ABI ? &codec : nullptr;
}
