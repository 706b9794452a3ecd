// render_loop_test.cpp — batches sized by measured time (app/render_loop.h)
// and the loop's stops, on a renderer that only counts.
#include "app/render_loop.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>
#include <limits>

#include <gtest/gtest.h>

namespace vkray::app {
namespace {

constexpr double no_limit = std::numeric_limits<double>::infinity();

TEST(BatchSizer, TheFirstBatchIsOneSpp) {
  BatchSizer sizer;
  EXPECT_EQ(sizer.next(1000, no_limit), 1u);
}

TEST(BatchSizer, BatchesAimAtTheTargetTimeGrowingAtMostFourfold) {
  BatchSizer sizer(0.4);
  sizer.record(1, 0.001); // 1 ms per spp: 400 would fit, 4 is allowed
  EXPECT_EQ(sizer.next(1000, no_limit), 4u);
  sizer.record(4, 0.004);
  EXPECT_EQ(sizer.next(1000, no_limit), 16u);
  sizer.record(16, 0.8); // slow now: per spp (0.05 + 0.001) / 2
  EXPECT_EQ(sizer.next(1000, no_limit), uint32_t(std::floor(0.4 / ((0.05 + 0.001) / 2))));
}

TEST(BatchSizer, NeverMoreThanRemainsNorThanTheTimeLeft) {
  BatchSizer sizer(0.4);
  sizer.record(1, 0.01);
  EXPECT_EQ(sizer.next(3, no_limit), 3u);
  EXPECT_EQ(sizer.next(1000, 0.025), 2u);
  EXPECT_EQ(sizer.next(1000, 0.005), 0u); // the next spp would pass the limit: stop
}

/// Counts the samples asked for; calls `during` after the nth call.
class CountingRenderer final : public Renderer {
public:
  void render_samples(uint32_t count) override {
    spp += count;
    ++calls;
  }
  const Film& film() override { return film_; }
  void render_bands(uint32_t count, std::span<const PixelRegion> bands) override {
    for (const PixelRegion& band : bands) {
      band_pixels += uint64_t(count) * band.width() * band.height();
      if (!hits.empty())
        for (uint32_t y = band.y0; y < band.y1; ++y)
          for (uint32_t x = band.x0; x < band.x1; ++x) ++hits[size_t(y) * hits_width + x];
    }
    ++calls;
  }
  void finish_pass(uint32_t count) override { spp += count; }
  void reset() override { spp = 0; }
  void set_camera(const CameraData&) override {}
  void restore(const Film&, uint32_t next) override { spp = next; }
  std::string device_description() const override { return "counting"; }
  RenderStats stats() const override { return {}; }
  uint32_t spp = 0, calls = 0;
  uint64_t band_pixels = 0;
  std::vector<int> hits; ///< how often each pixel was in a band (when sized)
  uint32_t hits_width = 0;

private:
  Film film_{1, 1};
};

TEST(RenderLoop, RendersFromTheFirstSampleToTheEndInGrowingBatches) {
  CountingRenderer renderer;
  renderer.spp = 5;
  RenderLoopOptions o{.first_sample = 5, .end_sample = 1000, .progress = ProgressStyle::none,
                      .region = {0, 0, 1, 1}};
  RenderLoopResult r = run_render_loop(renderer, o, 1);
  EXPECT_EQ(r.reached, 1000u);
  EXPECT_EQ(renderer.spp, 1000u);
  EXPECT_EQ(r.signal, 0);
  EXPECT_FALSE(r.time_limit);
  EXPECT_EQ(r.batches, renderer.calls);
  EXPECT_LT(r.batches, 20u); // 1, 4, 16, 64, ... not 995 batches of one
}

TEST(BatchSizer, PassesAreCutIntoPiecesFirstAndWhileOneSppTakesLongerThanABatch) {
  BatchSizer sizer(0.4);
  EXPECT_TRUE(sizer.pieces()); // nothing measured
  sizer.record(1, 2.0);
  EXPECT_TRUE(sizer.pieces());
  for (int i = 0; i < 3; ++i) sizer.record(1, 0.1); // smoothed: 1.05, 0.575, 0.3375 s per spp
  EXPECT_FALSE(sizer.pieces());
}

TEST(RenderLoop, TheFirstSppIsRenderedInPiecesCoveringEveryPixelOnce) {
  CountingRenderer renderer;
  renderer.hits.assign(size_t(2000) * 2000, 0);
  renderer.hits_width = 2000;
  RenderLoopOptions o{.first_sample = 0, .end_sample = 1, .progress = ProgressStyle::none,
                      .region = {0, 0, 2000, 2000}};
  RenderLoopResult r = run_render_loop(renderer, o, 2000 * 2000);
  EXPECT_EQ(r.reached, 1u);
  EXPECT_EQ(renderer.spp, 1u);
  // a first piece of PieceSizer::first_pixels, then at most twice the last
  EXPECT_GE(renderer.calls, 10u);
  EXPECT_EQ(r.pieces, renderer.calls);
  EXPECT_EQ(renderer.band_pixels, 2000u * 2000u);
  for (int h : renderer.hits) ASSERT_EQ(h, 1);
  EXPECT_EQ(r.partial_pixels, 0u);
}

/// Pixels inside `costly` take `seconds_per_pixel` each (slept), the others
/// nothing: a blob of overlapping spheres in an empty image.
class UnevenRenderer final : public Renderer {
public:
  UnevenRenderer(PixelRegion costly, double seconds_per_pixel)
      : costly_(costly), per_pixel_(seconds_per_pixel) {}
  void render_samples(uint32_t count) override { spp += count; }
  void render_bands(uint32_t, std::span<const PixelRegion> bands) override {
    uint64_t costly = 0;
    for (const PixelRegion& b : bands) {
      const uint32_t x0 = std::max(b.x0, costly_.x0), x1 = std::min(b.x1, costly_.x1);
      const uint32_t y0 = std::max(b.y0, costly_.y0), y1 = std::min(b.y1, costly_.y1);
      if (x1 > x0 && y1 > y0) costly += uint64_t(x1 - x0) * (y1 - y0);
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(double(costly) * per_pixel_));
  }
  void finish_pass(uint32_t count) override { spp += count; }
  const Film& film() override { return film_; }
  void reset() override { spp = 0; }
  void set_camera(const CameraData&) override {}
  void restore(const Film&, uint32_t next) override { spp = next; }
  std::string device_description() const override { return "uneven"; }
  RenderStats stats() const override { return {}; }
  uint32_t spp = 0;

private:
  PixelRegion costly_;
  double per_pixel_;
  Film film_{1, 1};
};

// issue 16: the cost of a pass sits in a blob in the middle of the image
// (rows above it are free): no piece runs much longer than the target, so a
// stop (here the time limit) waits for one piece, not for the pass
TEST(RenderLoop, APassWhoseCostSitsInABlobIsCutSoThatNoPieceRunsLong) {
  // 256 x 256, the middle 64 x 64 at 2 ms a pixel: 8 s a pass
  UnevenRenderer renderer({96, 96, 160, 160}, 0.002);
  RenderLoopOptions o{.first_sample = 0, .end_sample = 4, .time_limit_s = 1.5,
                      .progress = ProgressStyle::none, .region = {0, 0, 256, 256}};
  RenderLoopResult r = run_render_loop(renderer, o, 256 * 256);
  EXPECT_TRUE(r.time_limit);
  EXPECT_EQ(r.reached, 0u);
  EXPECT_GT(r.partial_pixels, 0u);
  EXPECT_LT(r.partial_pixels, 256u * 256u);
  EXPECT_LT(r.longest_piece_s, 0.8) << r.pieces << " pieces";
  EXPECT_LT(r.seconds, 1.5 + 0.8);
  std::printf("%u pieces in %.2f s, the longest %.3f s\n", r.pieces, r.seconds, r.longest_piece_s);
}

} // namespace
} // namespace vkray::app
