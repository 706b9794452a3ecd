// image_compare.h — DESIGN.md's same-samples parity rule, and the files a
// failing comparison leaves for a person to look at.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/image.h"

namespace vkray::test {

/// Outcome of comparing two renders of the same samples.
struct SameSamplesResult {
  size_t pixels = 0;
  size_t differing = 0;            ///< pixels with some |a - b| > tolerance
  size_t non_finite = 0;           ///< pixels with a NaN or Inf in either image
  float max_difference = 0;
  std::vector<glm::uvec2> where;   ///< the first differing pixels
  double agreeing_fraction() const { return pixels ? 1.0 - double(differing) / pixels : 0; }
  /// Rule 1: |a - b| <= 1e-3 on >= 99.5% of pixels, no NaN or Inf anywhere.
  bool passes() const { return non_finite == 0 && agreeing_fraction() >= 0.995; }
  std::string summary() const;
};

inline constexpr float same_samples_tolerance = 1e-3f;

SameSamplesResult compare_same_samples(const Image& a, const Image& b,
                                       float tolerance = same_samples_tolerance);

/// Writes NAME-gpu.exr, NAME-cpu.exr and NAME-diff.png (|a - b| x 100) into
/// $VKRAY_TEST_OUTPUT/parity (or ./test-output/parity); returns the folder.
std::string write_parity_artifacts(const std::string& name, const Image& gpu, const Image& cpu);

/// Mean of the rgb channels over the image.
double mean_value(const Image& image);

} // namespace vkray::test
