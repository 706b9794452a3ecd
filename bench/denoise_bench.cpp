// denoise_bench.cpp — see denoise_bench.h.
#include "denoise_bench.h"

#include <cstdio>

#include "bench_common.h"
#include "render/denoise.h"

namespace vkray::bench {

namespace {

using json = nlohmann::ordered_json;

/// Grey 0.5 with +-0.4 noise from a PCG hash (O'Neill 2014), the same on every run.
Image noisy_image(uint32_t w, uint32_t h) {
  Image image(w, h);
  for (size_t i = 0; i < image.pixel_count(); ++i) {
    uint32_t x = uint32_t(i) * 747796405u + 2891336453u;
    x = ((x >> ((x >> 28u) + 4u)) ^ x) * 277803737u;
    x = (x >> 22u) ^ x;
    image.pixels[i] = glm::vec4(glm::vec3(0.1f + 0.8f * float(x) / 4294967296.0f), 1);
  }
  return image;
}

/// Fastest and median seconds of `repetitions` timed calls after one warm-up.
json time_denoise(const Denoiser& denoiser, const Image& color, const Image* albedo,
                  const Image* normal, uint32_t repetitions) {
  denoiser.denoise(color, albedo, normal);
  std::vector<double> seconds;
  for (uint32_t r = 0; r < repetitions; ++r) {
    auto start = Clock::now();
    denoiser.denoise(color, albedo, normal);
    seconds.push_back(ms_since(start) / 1000);
  }
  double fastest = *std::min_element(seconds.begin(), seconds.end());
  return {{"seconds", fastest},
          {"median_seconds", median(seconds)},
          {"all_seconds", seconds},
          {"mpixels_per_s", double(color.pixel_count()) / fastest / 1e6}};
}

} // namespace

json bench_denoise(const DenoiseBenchOptions& options) {
  if (auto why = oidn_unavailable_reason()) return {{"skipped", *why}};
  auto setup_start = Clock::now();
  Denoiser denoiser;
  json result;
  result["denoiser"] = denoiser.description();
  result["library"] = load_oidn().path;
  result["device_setup_s"] = ms_since(setup_start) / 1000;
  result["filter"] = "RT, hdr; with_aux: albedo and normal prefiltered by RT filters of their own, "
                     "then cleanAux";
  json sizes = json::array();
  for (auto [w, h] : options.sizes) {
    std::fprintf(stderr, "vkray_bench: denoise %ux%u\n", w, h);
    const Image color = noisy_image(w, h);
    const Image albedo(w, h, glm::vec4(0.5f, 0.5f, 0.5f, 1));
    const Image normal(w, h, glm::vec4(0, 0, 1, 1));
    sizes.push_back({{"width", w},
                     {"height", h},
                     {"with_aux", time_denoise(denoiser, color, &albedo, &normal, options.repetitions)},
                     {"color_only", time_denoise(denoiser, color, nullptr, nullptr, options.repetitions)}});
  }
  result["sizes"] = sizes;
  return result;
}

} // namespace vkray::bench
