// cpu_renderer.cpp — see cpu_renderer.h.
#include "cpu/cpu_renderer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <string_view>
#include <thread>
#include <vector>

#include "core/error.h"
#include "cpu/sample_pixel.h"

namespace vkray::cpu {

namespace {

IntegrateFn integrate_for(const KernelSpec& spec) {
  std::string_view name(spec.kernel);
  if (name == "debug") return debug;
  if (name == "path") return path;
  return whitted;
}

} // namespace

CpuRenderer::CpuRenderer(SceneBuffers scene, const RenderConfig& config, uint32_t threads)
    : scene_(std::move(scene)), integrator_(config.settings.integrator),
      options_(kernel_options(config)),
      threads_(threads ? threads : std::max(1u, std::thread::hardware_concurrency())),
      region_(render_region(config)), film_(scene_.width(), scene_.height(), options_.aovs) {
  check_focus_resolved(scene_);
}

void CpuRenderer::render_samples(uint32_t count) {
  render_bands(count, std::span<const PixelRegion>(&region_, 1));
  finish_pass(count);
}

void CpuRenderer::render_bands(uint32_t count, std::span<const PixelRegion> bands) {
  auto start = std::chrono::steady_clock::now();
  std::atomic<uint32_t> nonfinite{0};
  Kernel kernel{scene_, options_, kernel_spec(integrator_), &nonfinite};
  IntegrateFn integrate = integrate_for(kernel.spec);
  uint32_t first = next_sample_;

  // the work: row segments, handed out through an atomic counter; a row
  // each, or shorter segments when there are too few rows to keep every
  // thread busy (a piece of a pass may be a few dozen pixels of one row)
  uint64_t pixels = 0, rows = 0;
  for (const PixelRegion& band : bands) {
    pixels += uint64_t(band.width()) * band.height();
    rows += band.height();
  }
  const uint32_t wanted = 4 * threads_;
  const uint32_t segment =
      rows >= wanted ? UINT32_MAX : uint32_t(std::max<uint64_t>(1, (pixels + wanted - 1) / wanted));
  std::vector<PixelRegion> work_items;
  for (const PixelRegion& band : bands)
    for (uint32_t y = band.y0; y < band.y1; ++y)
      for (uint32_t x = band.x0; x < band.x1; x += std::min(segment, band.x1 - x))
        work_items.push_back({x, y, x + std::min(segment, band.x1 - x), y + 1});

  std::atomic<size_t> next_item{0};
  auto work = [&] {
    for (size_t k; (k = next_item.fetch_add(1)) < work_items.size();) {
      const PixelRegion& item = work_items[k];
      for (uint32_t x = item.x0; x < item.x1; ++x) {
        size_t i = size_t(item.y0) * film_.width + x;
        glm::vec4* aov_sums = film_.has_aovs() ? &film_.aov_sums[AOV_FILM_STRIDE * i] : nullptr;
        film_.sums[i] =
            sample_pixel(kernel, integrate, {x, item.y0}, first, count, film_.sums[i], aov_sums);
      }
    }
  };
  const uint32_t helpers = uint32_t(std::min<size_t>(threads_, work_items.size()));
  std::vector<std::jthread> pool;
  for (uint32_t i = 1; i < helpers; ++i) pool.emplace_back(work);
  work();
  pool.clear();

  stats_.nonfinite_samples += nonfinite.load();
  stats_.samples += uint64_t(count) * pixels;
  stats_.wall_ms +=
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void CpuRenderer::reset() {
  film_ = Film(film_.width, film_.height, options_.aovs);
  next_sample_ = 0;
  stats_ = {};
}

void CpuRenderer::restore(const Film& film, uint32_t next_sample) {
  if (film.width != film_.width || film.height != film_.height || film.has_aovs() != film_.has_aovs())
    throw RuntimeError("restore: the film is not of this render's size or AOVs");
  film_ = film;
  next_sample_ = next_sample;
}

std::string CpuRenderer::device_description() const {
  return "cpu reference (" + std::to_string(threads_) + " threads)";
}

} // namespace vkray::cpu
