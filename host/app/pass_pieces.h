// pass_pieces.h — one sample per pixel cut into pieces that each take about
// a target time, however unevenly the cost is spread over the image.
//
// A pass whose spp takes longer than a batch should (a large image, or a
// scene whose cost sits in a few pixels: 200,000 spheres at one place, where
// a pixel of the blob costs ~10^4 times a pixel beside it) is rendered as a
// sequence of pieces, with a stop (a signal, the time limit) checked between
// two. Two things keep each piece near the target:
//  - the rows are visited in an interleaved order (bit-reversed, the van der
//    Corput sequence), so that a run of consecutive pieces samples the whole
//    image, not a band of cheap rows above an expensive object;
//  - each piece's size in pixels comes from the time per pixel of the last
//    few pieces (the largest of them, so that one cheap piece between two
//    expensive ones does not double the next), growing at most twofold a
//    piece and shrinking at once; the first piece of a render is small.
// A piece smaller than a row is a segment of one row.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "render/render_config.h"

namespace vkray::app {

/// The numbers 0 .. rows - 1 in bit-reversed order (0, half, a quarter,
/// three quarters, ...): each run of n consecutive entries is spread over
/// the whole range at a spacing of about rows / n.
std::vector<uint32_t> interleaved_rows(uint32_t rows);

/// Pixels per piece from measured time.
class PieceSizer {
public:
  explicit PieceSizer(double target_s) : target_s_(target_s) {}
  /// The next piece's pixels (at least min_pixels).
  uint64_t next() const { return pixels_; }
  /// Records that a piece of `pixels` took `seconds`.
  void record(uint64_t pixels, double seconds);
  /// The first piece of a render: the time per pixel is not known yet.
  static constexpr uint64_t first_pixels = 32; ///< four cells of PassCursor
  static constexpr uint64_t min_pixels = 8;
  static constexpr double most_growth = 2;

private:
  double target_s_;
  uint64_t pixels_ = first_pixels;
  std::array<double, 4> recent_{}; ///< seconds per pixel of the last pieces (0: none)
  uint32_t count_ = 0;
};

/// Walks one pass over `region`: its rows in interleaved_rows() order.
/// A piece of at least group_rows whole rows' pixels is whole rows; a
/// smaller one is cut across a group of the next group_rows rows of that
/// order (rows spread over the image): the group is walked in cells of
/// cell_pixels of a row, taking the same column cell of each of its rows in
/// turn, each row's cells starting at its own column (spread over the
/// width). So even the first small pieces of a pass sample the image all
/// over, and an object that costs far more than its surroundings shows in
/// the time of the first pieces instead of ambushing one grown on cheap
/// pixels.
class PassCursor {
public:
  explicit PassCursor(const PixelRegion& region);
  bool done() const { return next_row_ >= rows_.size() && group_.empty(); }
  /// The next piece of at most `pixels` pixels (at least a cell, or what is
  /// left), and moves past it.
  std::vector<PixelRegion> next(uint64_t pixels);
  /// Pixels of the region covered so far.
  uint64_t pixels_done() const { return pixels_done_; }
  uint64_t pixels() const { return uint64_t(region_.width()) * region_.height(); }

  static constexpr uint32_t group_rows = 8;
  static constexpr uint32_t cell_pixels = 8;

private:
  std::vector<PixelRegion> next_cells(uint64_t cells);
  std::vector<PixelRegion> next_rows(uint64_t count);

  PixelRegion region_;
  std::vector<uint32_t> rows_; ///< region rows, relative to region_.y0, in visiting order
  size_t next_row_ = 0;        ///< index into rows_ of the next row not in a piece or group
  std::vector<uint32_t> group_; ///< the rows (relative) being walked in cells; empty: none
  uint64_t group_cell_ = 0;     ///< cells of the group done
  uint32_t cells_per_row_ = 0;
  std::vector<uint32_t> offsets_; ///< the first cell of the jth row of a group, spread over the width
  uint64_t pixels_done_ = 0;
};

} // namespace vkray::app
