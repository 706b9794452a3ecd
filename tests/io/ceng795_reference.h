// ceng795_reference.h — the course scenes in ../shared/scenes/external/ceng795/ (external_scenes.h)
// (read in place, never copied) and the criterion their renders must meet
// against the course's reference PNGs: PSNR >= 40 dB and >= 99% of pixels
// within 2/255 in every channel, on the 8-bit images as written.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "core/image.h"
#include "external_scenes.h"
#include "render/tonemap.h"
#include "scene/scene.h"

namespace vkray::test {

inline std::filesystem::path ceng795_dir() {
  return external_scene("ceng795");
}

/// 8-bit RGB, top row first.
struct Bytes {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgb;
};

/// The PNG's bytes as stored (no decoding).
inline Bytes read_png8(const std::filesystem::path& path) {
  Bytes b;
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) return b;
  const OIIO::ImageSpec& spec = in->spec();
  b.width = uint32_t(spec.width);
  b.height = uint32_t(spec.height);
  std::vector<uint8_t> all(size_t(spec.width) * spec.height * spec.nchannels);
  in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, all.data());
  for (size_t i = 0; i < size_t(spec.width) * spec.height; ++i)
    for (int c = 0; c < 3; ++c)
      b.rgb.push_back(all[i * spec.nchannels + std::min(c, spec.nchannels - 1)]);
  return b;
}

/// A film as `vkray render -o x.png` writes it: the scene's tone mapping,
/// then clamped and rounded to 8 bits.
inline Bytes display_bytes(const Image& film, const Scene& scene) {
  Image display = tone_map(film, scene.settings.tone_map);
  Bytes b{display.width, display.height, {}};
  for (const glm::vec4& p : display.pixels)
    for (int c = 0; c < 3; ++c)
      b.rgb.push_back(uint8_t(std::clamp(std::round((p[c] > 0 ? p[c] : 0.0f) * 255.0f), 0.0f, 255.0f)));
  return b;
}

struct ReferenceMatch {
  double psnr_db = 0;
  double within_fraction = 0; ///< pixels with every channel within 2/255
  int max_difference = 0;
  bool passes() const { return psnr_db >= 40 && within_fraction >= 0.99; }
  std::string summary() const {
    std::ostringstream s;
    s << "PSNR " << psnr_db << " dB, " << 100 * within_fraction
      << "% of pixels within 2/255, largest difference " << max_difference << "/255";
    return s.str();
  }
};

inline ReferenceMatch compare_with_reference(const Bytes& a, const Bytes& b) {
  ReferenceMatch m;
  if (a.width != b.width || a.height != b.height || a.rgb.size() != b.rgb.size()) return m;
  double squared = 0;
  size_t within = 0, pixels = a.rgb.size() / 3;
  for (size_t i = 0; i < pixels; ++i) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      int d = std::abs(int(a.rgb[3 * i + c]) - int(b.rgb[3 * i + c]));
      squared += double(d) * d;
      worst = std::max(worst, d);
    }
    m.max_difference = std::max(m.max_difference, worst);
    if (worst <= 2) ++within;
  }
  double mse = squared / double(a.rgb.size());
  m.psnr_db = mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse) : 99.0;
  m.within_fraction = double(within) / double(pixels);
  return m;
}

/// Writes NAME.png (the render) beside nothing else, into $VKRAY_TEST_OUTPUT/ceng795.
inline std::string write_bytes_png(const std::string& name, const Bytes& b) {
  const char* root = std::getenv("VKRAY_TEST_OUTPUT");
  std::filesystem::path dir = std::filesystem::path(root ? root : "test-output") / "ceng795";
  std::filesystem::create_directories(dir);
  std::filesystem::path path = dir / (name + ".png");
  auto out = OIIO::ImageOutput::create(path.string());
  OIIO::ImageSpec spec(int(b.width), int(b.height), 3, OIIO::TypeDesc::UINT8);
  if (out && out->open(path.string(), spec)) {
    out->write_image(OIIO::TypeDesc::UINT8, b.rgb.data());
    out->close();
  }
  return path.string();
}

} // namespace vkray::test
