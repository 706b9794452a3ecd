// image_quality.h — full-reference image metrics for the denoiser's quality
// test, on display values (tone mapped and encoded, each channel in [0, 1]):
//  - PSNR = 10 log10(1 / MSE) over the RGB channels;
//  - SSIM of the luminance (Rec. 709 weights), Wang, Bovik, Sheikh and
//    Simoncelli 2004, "Image Quality Assessment: From Error Visibility to
//    Structural Similarity" (IEEE TIP 13(4)), eq. 13, with their 11x11
//    Gaussian window (sigma 1.5), K1 = 0.01, K2 = 0.03, L = 1, averaged over
//    the windows that lie inside the image.
#pragma once

#include <cassert>
#include <cmath>
#include <vector>

#include "core/image.h"

namespace vkray::test {

/// PSNR in dB of `image` against `reference` (same size), peak 1.
inline double psnr_db(const Image& image, const Image& reference) {
  assert(image.pixel_count() == reference.pixel_count());
  double sum = 0;
  for (size_t i = 0; i < image.pixel_count(); ++i)
    for (int c = 0; c < 3; ++c) {
      double d = double(image.pixels[i][c]) - reference.pixels[i][c];
      sum += d * d;
    }
  double mse = sum / (3.0 * image.pixel_count());
  return mse > 0 ? 10 * std::log10(1 / mse) : 99.0;
}

/// Mean SSIM of the luminance of `image` against `reference` (same size).
inline double ssim(const Image& image, const Image& reference) {
  assert(image.width == reference.width && image.height == reference.height);
  constexpr int radius = 5;
  constexpr double sigma = 1.5, c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
  double weights[2 * radius + 1][2 * radius + 1];
  double total = 0;
  for (int y = -radius; y <= radius; ++y)
    for (int x = -radius; x <= radius; ++x)
      total += weights[y + radius][x + radius] = std::exp(-(x * x + y * y) / (2 * sigma * sigma));
  auto luminance = [](const glm::vec4& p) { return 0.2126 * p.x + 0.7152 * p.y + 0.0722 * p.z; };
  const int w = int(image.width), h = int(image.height);
  double sum = 0;
  size_t windows = 0;
  for (int cy = radius; cy < h - radius; ++cy)
    for (int cx = radius; cx < w - radius; ++cx) {
      double mx = 0, my = 0, xx = 0, yy = 0, xy = 0;
      for (int y = -radius; y <= radius; ++y)
        for (int x = -radius; x <= radius; ++x) {
          double k = weights[y + radius][x + radius] / total;
          double a = luminance(image.at(uint32_t(cx + x), uint32_t(cy + y)));
          double b = luminance(reference.at(uint32_t(cx + x), uint32_t(cy + y)));
          mx += k * a, my += k * b, xx += k * a * a, yy += k * b * b, xy += k * a * b;
        }
      double vx = xx - mx * mx, vy = yy - my * my, cov = xy - mx * my;
      sum += (2 * mx * my + c1) * (2 * cov + c2) / ((mx * mx + my * my + c1) * (vx + vy + c2));
      ++windows;
    }
  return windows ? sum / double(windows) : 1.0;
}

} // namespace vkray::test
