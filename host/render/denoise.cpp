// denoise.cpp — see denoise.h. The steps follow OIDN 2's documentation
// ("Denoising with prefiltering", the C API example in its README).
#include "render/denoise.h"

#include <optional>
#include <utility>

#include "core/error.h"

namespace vkray {

namespace {

/// Throws RuntimeError with OIDN's message when the device holds an error.
void check(const OidnLibrary& lib, OIDNDevice device, const char* step) {
  const char* message = nullptr;
  if (lib.oidnGetDeviceError(device, &message) != OIDN_ERROR_NONE)
    throw RuntimeError(std::string("Open Image Denoise: ") + step + ": " +
                       (message ? message : "unknown error"));
}

/// An OIDN buffer holding an image's pixels as they lie in memory (RGBA
/// float; the filters read the RGB of each 16-byte pixel).
class ImageBuffer {
public:
  ImageBuffer(const OidnLibrary& lib, OIDNDevice device, const Image& image)
      : lib_(lib), width_(image.width), height_(image.height),
        buffer_(lib.oidnNewBuffer(device, bytes())) {
    check(lib, device, "allocating a buffer");
    lib.oidnWriteBuffer(buffer_, 0, bytes(), image.pixels.data());
  }
  ~ImageBuffer() {
    if (buffer_) lib_.oidnReleaseBuffer(buffer_);
  }
  ImageBuffer(const ImageBuffer&) = delete;
  ImageBuffer& operator=(const ImageBuffer&) = delete;

  /// Binds the buffer as the filter's image `name` ("color", "albedo",
  /// "normal", "output").
  void bind(OIDNFilter filter, const char* name) const {
    lib_.oidnSetFilterImage(filter, name, buffer_, OIDN_FORMAT_FLOAT3, width_, height_, 0,
                            sizeof(glm::vec4), sizeof(glm::vec4) * width_);
  }
  /// Copies the buffer's pixels into `image` (of the same size).
  void read(Image& image) const { lib_.oidnReadBuffer(buffer_, 0, bytes(), image.pixels.data()); }

private:
  size_t bytes() const { return sizeof(glm::vec4) * width_ * height_; }
  const OidnLibrary& lib_;
  uint32_t width_, height_;
  OIDNBuffer buffer_;
};

/// An "RT" filter, released when it goes out of scope.
class Filter {
public:
  Filter(const OidnLibrary& lib, OIDNDevice device)
      : lib_(lib), device_(device), filter_(lib.oidnNewFilter(device, "RT")) {
    check(lib, device, "creating the RT filter");
  }
  ~Filter() {
    if (filter_) lib_.oidnReleaseFilter(filter_);
  }
  Filter(const Filter&) = delete;
  Filter& operator=(const Filter&) = delete;
  OIDNFilter get() const { return filter_; }
  void set(const char* name, bool value) const { lib_.oidnSetFilterBool(filter_, name, value); }
  /// Commits and executes the filter, checking the device after each.
  void run(const char* what) const {
    lib_.oidnCommitFilter(filter_);
    check(lib_, device_, what);
    lib_.oidnExecuteFilter(filter_);
    check(lib_, device_, what);
  }

private:
  const OidnLibrary& lib_;
  OIDNDevice device_;
  OIDNFilter filter_;
};

/// Denoises the auxiliary image in `buffer` in place (`name`: "albedo" or
/// "normal"), an RT filter with only that input.
void prefilter(const OidnLibrary& lib, OIDNDevice device, const ImageBuffer& buffer,
               const char* name, const char* what) {
  Filter filter(lib, device);
  buffer.bind(filter.get(), name);
  buffer.bind(filter.get(), "output");
  filter.run(what);
}

void check_size(const Image& color, const Image& aux, const char* name) {
  if (aux.width != color.width || aux.height != color.height)
    throw InputError(std::string("the ") + name + " image is " + std::to_string(aux.width) + "x" +
                     std::to_string(aux.height) + " but the image to denoise is " +
                     std::to_string(color.width) + "x" + std::to_string(color.height));
}

const char* device_type_name(int type) {
  switch (type) {
  case OIDN_DEVICE_TYPE_CPU: return "CPU";
  case OIDN_DEVICE_TYPE_SYCL: return "SYCL";
  case OIDN_DEVICE_TYPE_CUDA: return "CUDA";
  case OIDN_DEVICE_TYPE_HIP: return "HIP";
  case OIDN_DEVICE_TYPE_METAL: return "Metal";
  default: return "unknown";
  }
}

} // namespace

Denoiser::Denoiser() : lib_(&load_oidn()), device_(lib_->oidnNewDevice(OIDN_DEVICE_TYPE_DEFAULT)) {
  if (!device_) throw RuntimeError("Open Image Denoise: no device could be created");
  lib_->oidnCommitDevice(device_);
  check(*lib_, device_, "creating the device");
}

Denoiser::~Denoiser() {
  if (device_) lib_->oidnReleaseDevice(device_);
}

Denoiser::Denoiser(Denoiser&& other) noexcept
    : lib_(other.lib_), device_(std::exchange(other.device_, nullptr)) {}

Denoiser& Denoiser::operator=(Denoiser&& other) noexcept {
  if (this != &other) {
    if (device_) lib_->oidnReleaseDevice(device_);
    lib_ = other.lib_;
    device_ = std::exchange(other.device_, nullptr);
  }
  return *this;
}

std::string Denoiser::description() const {
  int version = lib_->oidnGetDeviceInt(device_, "version"); // MAJOR * 10000 + MINOR * 100 + PATCH
  return "Intel Open Image Denoise " + std::to_string(version / 10000) + "." +
         std::to_string(version / 100 % 100) + "." + std::to_string(version % 100) + ", " +
         device_type_name(lib_->oidnGetDeviceInt(device_, "type")) + " device";
}

Image Denoiser::denoise(const Image& color, const Image* albedo, const Image* normal) const {
  if (normal && !albedo)
    throw InputError("a normal image needs an albedo image too (OIDN takes the normal only with "
                     "the albedo)");
  if (albedo) check_size(color, *albedo, "albedo");
  if (normal) check_size(color, *normal, "normal");
  if (color.empty()) return color;

  const OidnLibrary& lib = *lib_;
  ImageBuffer color_buffer(lib, device_, color);
  ImageBuffer output_buffer(lib, device_, color);
  Filter filter(lib, device_);
  color_buffer.bind(filter.get(), "color");
  output_buffer.bind(filter.get(), "output");
  filter.set("hdr", true);
  // prefilter the auxiliary images, then tell the main filter they are clean
  std::optional<ImageBuffer> albedo_buffer, normal_buffer;
  if (albedo) {
    albedo_buffer.emplace(lib, device_, *albedo);
    prefilter(lib, device_, *albedo_buffer, "albedo", "prefiltering the albedo");
    albedo_buffer->bind(filter.get(), "albedo");
  }
  if (normal) {
    normal_buffer.emplace(lib, device_, *normal);
    prefilter(lib, device_, *normal_buffer, "normal", "prefiltering the normal");
    normal_buffer->bind(filter.get(), "normal");
  }
  filter.set("cleanAux", albedo != nullptr);
  filter.run("denoising the image");

  Image out(color.width, color.height);
  output_buffer.read(out);
  for (size_t i = 0; i < out.pixels.size(); ++i) out.pixels[i].w = color.pixels[i].w;
  return out;
}

} // namespace vkray
