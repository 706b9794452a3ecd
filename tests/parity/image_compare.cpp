// image_compare.cpp — see image_compare.h.
#include "parity/image_compare.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "core/image_io.h"

namespace vkray::test {

std::string SameSamplesResult::summary() const {
  std::ostringstream s;
  s << differing << " of " << pixels << " pixels differ by more than " << same_samples_tolerance
    << " (" << 100.0 * (1 - agreeing_fraction()) << "%), max difference " << max_difference
    << ", " << non_finite << " non-finite";
  if (!where.empty()) {
    s << "; first at";
    for (const glm::uvec2& p : where) s << " (" << p.x << "," << p.y << ")";
  }
  return s.str();
}

SameSamplesResult compare_same_samples(const Image& a, const Image& b, float tolerance) {
  SameSamplesResult r;
  r.pixels = a.pixels.size();
  for (uint32_t y = 0; y < a.height; ++y) {
    for (uint32_t x = 0; x < a.width; ++x) {
      glm::vec3 pa = a.at(x, y), pb = b.at(x, y);
      bool finite = true;
      float worst = 0;
      for (int c = 0; c < 3; ++c) {
        finite = finite && std::isfinite(pa[c]) && std::isfinite(pb[c]);
        worst = std::fmax(worst, std::abs(pa[c] - pb[c]));
      }
      if (!finite) ++r.non_finite;
      r.max_difference = std::fmax(r.max_difference, worst);
      if (!finite || worst > tolerance) {
        ++r.differing;
        if (r.where.size() < 10) r.where.push_back({x, y});
      }
    }
  }
  return r;
}

std::string write_parity_artifacts(const std::string& name, const Image& gpu, const Image& cpu) {
  const char* env = std::getenv("VKRAY_TEST_OUTPUT");
  std::filesystem::path dir = std::filesystem::path(env ? env : "test-output") / "parity";
  Image diff(gpu.width, gpu.height);
  for (size_t i = 0; i < diff.pixels.size(); ++i)
    diff.pixels[i] = glm::vec4(glm::abs(glm::vec3(gpu.pixels[i]) - glm::vec3(cpu.pixels[i])) * 100.0f, 1);
  write_image(dir / (name + "-gpu.exr"), gpu);
  write_image(dir / (name + "-cpu.exr"), cpu);
  write_image(dir / (name + "-diff.png"), diff);
  return dir.string();
}

double mean_value(const Image& image) {
  double sum = 0;
  for (const glm::vec4& p : image.pixels) sum += double(p.x) + p.y + p.z;
  return image.pixels.empty() ? 0 : sum / (3.0 * image.pixels.size());
}

} // namespace vkray::test
