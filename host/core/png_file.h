// png_file.h — PNG encoding through libpng, without OpenImageIO.
//
// vkray's default output is PNG; written here, a render to PNG does not load
// the OpenImageIO module and the 261 libraries behind it (core/image_codec.h
// says why that matters). The file holds what OpenImageIO's writer put in it
// for vkray: 8-bit RGB, no interlacing, zlib's default compression, and an
// sRGB chunk (with the gAMA and cHRM chunks the PNG specification pairs with
// it), which OpenImageIO reads back as oiio:ColorSpace "sRGB".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vkray {

/// Appends the PNG file of `rgb` (width * height * 3 bytes, top row first)
/// to `bytes`. Returns "" or libpng's error.
std::string encode_png(const std::vector<uint8_t>& rgb, uint32_t width, uint32_t height,
                       std::vector<unsigned char>& bytes);

} // namespace vkray
