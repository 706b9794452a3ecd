// fuzz_image.cpp — the image reader (core/image_io.h read_image, through
// OpenImageIO, with the pixel-count limit checked before allocating) on any
// bytes, written to a .png file: OpenImageIO picks the reader by the bytes'
// magic number where the extension's reader refuses them, so PNG, JPEG,
// EXR and PPM headers are all reached.
#include "core/image_io.h"
#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  static const vkray::fuzz::InputFile file("image", "png");
  return vkray::fuzz::fuzz_importer([&] { vkray::read_image(file.write(data, size)); });
}
