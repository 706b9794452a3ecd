// render_loop.h — a render as a job: batches sized by measured time, the
// progress bar, --time-limit, Ctrl-C / SIGTERM and periodic checkpoints.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>

#include "app/progress.h"
#include "render/renderer.h"

namespace vkray::app {

/// Batch sizes from measured time: the first batch is one spp, in pieces
/// (app/pass_pieces.h), each next one as many spp as the smoothed time per
/// spp says fit in `target_s` (at most four times the last, so that a
/// misjudged first batch cannot make a long one), and never more than a time
/// limit leaves; while one spp takes longer than `target_s`, every pass is
/// cut into pieces.
class BatchSizer {
public:
  explicit BatchSizer(double target_s = 0.35) : target_s_(target_s) {}
  /// The next batch's spp, at most `remaining` and, when `time_left_s` is
  /// finite, what fits in it (0: stop now, the next spp would pass it).
  uint32_t next(uint32_t remaining, double time_left_s) const;
  /// Whether the next pass of one spp is cut into pieces: before anything
  /// is measured, and while one spp takes longer than the target.
  bool pieces() const { return per_spp_ <= 0 || per_spp_ > target_s_; }
  /// Records that `spp` samples per pixel took `seconds`.
  void record(uint32_t spp, double seconds);
  double target_s() const { return target_s_; }
  /// The smoothed seconds per spp (0 before the first batch).
  double seconds_per_spp() const { return per_spp_; }

private:
  double target_s_;
  double per_spp_ = 0;
  uint32_t last_ = 0;
};

/// How the loop runs. The first spp, and each spp while one takes longer
/// than a batch should (a large image on a slow device, a costly object),
/// is a pass cut into pieces of about a batch's time (app/pass_pieces.h), so
/// that a stop (a signal, the time limit) takes effect within a piece; a
/// stop mid-pass leaves the pieces done with one sample more.
struct RenderLoopOptions {
  uint32_t first_sample = 0; ///< the film holds samples up to this one (a resume, --samples FIRST)
  uint32_t end_sample = 1;   ///< render up to this sample index
  double time_limit_s = 0;   ///< 0: none
  double checkpoint_s = 0;   ///< 0: none
  /// Called every checkpoint_s seconds with the samples reached (writes the film file).
  std::function<void(uint32_t reached)> checkpoint;
  ProgressStyle progress = ProgressStyle::lines;
  /// Keep a copy of the film at the start of each pass cut into pieces, so
  /// that a stop mid-pass still has a film of whole spp (for a film file).
  bool keep_pass_film = false;
  PixelRegion region;        ///< the render's region (what the pieces cover)
};

/// What the loop reached.
struct RenderLoopResult {
  uint32_t reached = 0;     ///< the film holds samples first_sample .. reached - 1
  int signal = 0;           ///< SIGINT or SIGTERM when one stopped it, else 0
  bool time_limit = false;  ///< --time-limit stopped it
  double seconds = 0;       ///< time in the loop
  uint32_t batches = 0;
  double first_batch_s = 0; ///< how long the first batch took (the first progress update)
  /// A stop mid-pass: `partial_pixels` pixels of the region (whole rows and
  /// a segment of one, in PassCursor's order) hold sample `reached` too;
  /// `pass_start_film` (with keep_pass_film) is the film before it.
  uint64_t partial_pixels = 0;
  uint32_t pieces = 0;      ///< pieces of passes rendered (each a renderer call)
  double longest_piece_s = 0; ///< the longest a piece (or a batch) took: how long a stop may wait
  std::optional<Film> pass_start_film;
};

/// Renders batches onto `renderer`'s film (which holds options.first_sample
/// samples already) until options.end_sample is reached, a signal arrives or
/// the time limit passes; the batch or piece in flight is always finished.
RenderLoopResult run_render_loop(Renderer& renderer, const RenderLoopOptions& options,
                                 uint64_t pixels);

} // namespace vkray::app
