// image.h — an in-memory image: linear RGBA float pixels, row-major.
//
// What the film resolves to and what image_io.h reads and writes. Pixels are
// linear (not sRGB-encoded), row-major, top row first, so pixel (x, y) is
// pixels[y * width + x] and y = 0 is the top of the picture.
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace vkray {

/// A width x height image of linear RGBA float pixels, top row first.
struct Image {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<glm::vec4> pixels; ///< linear RGBA, row-major, top row first

  /// An empty 0 x 0 image.
  Image() = default;

  /// A width x height image with every pixel set to `fill`.
  Image(uint32_t w, uint32_t h, const glm::vec4& fill = glm::vec4(0, 0, 0, 1))
      : width(w), height(h), pixels(size_t(w) * size_t(h), fill) {}

  /// Number of pixels, width * height.
  size_t pixel_count() const { return size_t(width) * size_t(height); }

  /// True for an image with no pixels.
  bool empty() const { return pixel_count() == 0; }

  /// Index of pixel (x, y) in `pixels`.
  size_t index(uint32_t x, uint32_t y) const {
    assert(x < width && y < height);
    return size_t(y) * size_t(width) + size_t(x);
  }

  /// Pixel (x, y); y = 0 is the top row.
  glm::vec4& at(uint32_t x, uint32_t y) { return pixels[index(x, y)]; }

  /// Pixel (x, y); y = 0 is the top row.
  const glm::vec4& at(uint32_t x, uint32_t y) const { return pixels[index(x, y)]; }
};

} // namespace vkray
