// png_file.cpp — see png_file.h. libpng reports errors by longjmp to the
// setjmp of encode_png_rows, whose frame holds no C++ object that needs
// destroying (libpng's manual, "Setting up error handling").
#include "core/png_file.h"

#include <csetjmp>
#include <cstring>
#include <new>

#include <png.h>

namespace vkray {

namespace {

struct PngSink {
  std::vector<unsigned char>* bytes;
  bool out_of_memory;
  char error[200];
};

void append_bytes(png_structp png, png_bytep data, png_size_t size) {
  auto* sink = static_cast<PngSink*>(png_get_io_ptr(png));
  if (sink->out_of_memory) return;
  try {
    sink->bytes->insert(sink->bytes->end(), data, data + size);
  } catch (const std::bad_alloc&) { // no C++ exception through libpng's C frames
    sink->out_of_memory = true;
  }
}

void flush_nothing(png_structp) {}

void keep_error(png_structp png, png_const_charp message) {
  auto* sink = static_cast<PngSink*>(png_get_error_ptr(png));
  std::strncpy(sink->error, message ? message : "unknown libpng error", sizeof sink->error - 1);
  sink->error[sizeof sink->error - 1] = '\0';
  png_longjmp(png, 1);
}

void ignore_warning(png_structp, png_const_charp) {}

/// Encodes the rows; false with sink.error set when libpng failed. Only
/// plain C objects live in this frame (longjmp skips destructors).
bool encode_png_rows(PngSink& sink, png_bytep const* rows, uint32_t width, uint32_t height) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, keep_error, ignore_warning);
  if (!png) {
    std::strcpy(sink.error, "libpng could not start (out of memory)");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    if (!info) std::strcpy(sink.error, "libpng could not start (out of memory)");
    png_destroy_write_struct(&png, info ? &info : nullptr);
    return false;
  }
  png_set_write_fn(png, &sink, append_bytes, flush_nothing);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  png_write_image(png, const_cast<png_bytepp>(rows));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

} // namespace

std::string encode_png(const std::vector<uint8_t>& rgb, uint32_t width, uint32_t height,
                       std::vector<unsigned char>& bytes) {
  if (rgb.size() != size_t(width) * height * 3) return "the pixels are not width x height x 3 bytes";
  std::vector<png_bytep> rows(height);
  for (uint32_t y = 0; y < height; ++y)
    rows[y] = const_cast<png_bytep>(rgb.data() + size_t(y) * width * 3);
  PngSink sink{&bytes, false, {}};
  if (!encode_png_rows(sink, rows.data(), width, height)) return sink.error;
  return sink.out_of_memory ? "out of memory for the encoded file" : "";
}

} // namespace vkray
