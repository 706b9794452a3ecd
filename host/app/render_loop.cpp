// render_loop.cpp — see render_loop.h.
#include "app/render_loop.h"

#include "app/pass_pieces.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace vkray::app {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}
} // namespace

uint32_t BatchSizer::next(uint32_t remaining, double time_left_s) const {
  if (remaining == 0) return 0;
  if (per_spp_ <= 0) return 1; // nothing measured yet: one spp, the first update comes soon
  double fit = target_s_ / per_spp_;
  if (std::isfinite(time_left_s)) {
    // within 5% of the limit: one more spp only if it ends before limit * 1.05
    // is passed (the caller gives the time left to that bound)
    fit = std::min(fit, time_left_s / per_spp_);
    if (fit < 1) return 0;
  }
  const double most = last_ ? 4.0 * last_ : 1.0;
  return uint32_t(std::clamp(std::floor(std::min(fit, most)), 1.0, double(remaining)));
}

void BatchSizer::record(uint32_t spp, double seconds) {
  if (spp == 0) return;
  const double per = seconds / spp;
  per_spp_ = per_spp_ > 0 ? 0.5 * per + 0.5 * per_spp_ : per;
  last_ = spp;
}

namespace {

/// One spp over `region` in pieces sized by `sizer`; stops before a piece
/// when `stop()` says so (a signal, the time limit). Returns the pixels done
/// (all of the region's when the pass is complete).
uint64_t pieced_pass(Renderer& renderer, const PixelRegion& region, PieceSizer& sizer,
                     Progress& progress, uint32_t reached, RenderLoopResult& result,
                     const std::function<bool()>& stop) {
  PassCursor cursor(region);
  while (!cursor.done()) {
    if (stop()) break;
    const uint64_t before = cursor.pixels_done();
    const std::vector<PixelRegion> piece = cursor.next(sizer.next());
    const auto start = Clock::now();
    renderer.render_bands(1, piece);
    const double took = seconds_since(start);
    sizer.record(cursor.pixels_done() - before, took);
    ++result.pieces;
    result.longest_piece_s = std::max(result.longest_piece_s, took);
    progress.update(reached + double(cursor.pixels_done()) / double(cursor.pixels()));
  }
  return cursor.pixels_done();
}

} // namespace

RenderLoopResult run_render_loop(Renderer& renderer, const RenderLoopOptions& o, uint64_t pixels) {
  RenderLoopResult result;
  result.reached = o.first_sample;
  Progress progress(o.first_sample, o.end_sample, pixels, o.progress);
  BatchSizer sizer;
  PieceSizer piece_sizer(sizer.target_s());
  const auto start = Clock::now();
  auto last_checkpoint = start;
  auto past_limit = [&] { return o.time_limit_s > 0 && seconds_since(start) >= o.time_limit_s; };
  while (result.reached < o.end_sample) {
    if ((result.signal = interrupt_signal()) != 0) break;
    // the limit is met within 5%: a batch may end up to limit * 1.05
    double time_left = std::numeric_limits<double>::infinity();
    if (o.time_limit_s > 0) time_left = past_limit() ? 0 : o.time_limit_s * 1.05 - seconds_since(start);
    const bool pieces = sizer.pieces();
    uint32_t n = pieces ? 1 : sizer.next(o.end_sample - result.reached, time_left);
    if (n == 0 || (pieces && past_limit())) {
      result.time_limit = true;
      break;
    }
    const auto batch_start = Clock::now();
    if (pieces) {
      if (o.keep_pass_film) result.pass_start_film = renderer.film();
      const auto stop = [&] { return interrupt_signal() != 0 || past_limit(); };
      const uint64_t done =
          pieced_pass(renderer, o.region, piece_sizer, progress, result.reached, result, stop);
      if (done < uint64_t(o.region.width()) * o.region.height()) {
        result.partial_pixels = done;
        result.signal = interrupt_signal();
        result.time_limit = result.signal == 0;
        break;
      }
      renderer.finish_pass(1);
      result.pass_start_film.reset();
    } else {
      renderer.render_samples(n);
    }
    const double took = seconds_since(batch_start);
    sizer.record(n, took);
    if (!pieces) result.longest_piece_s = std::max(result.longest_piece_s, took);
    if (result.batches++ == 0) result.first_batch_s = took;
    result.reached += n;
    progress.update(result.reached);
    if (o.checkpoint_s > 0 && o.checkpoint && seconds_since(last_checkpoint) >= o.checkpoint_s &&
        result.reached < o.end_sample) {
      o.checkpoint(result.reached);
      last_checkpoint = Clock::now();
    }
  }
  if (result.reached >= o.end_sample) result.signal = 0;
  progress.finish();
  result.seconds = seconds_since(start);
  return result;
}

} // namespace vkray::app
