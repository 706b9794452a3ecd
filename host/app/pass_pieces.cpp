// pass_pieces.cpp — see pass_pieces.h.
#include "app/pass_pieces.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace vkray::app {

std::vector<uint32_t> interleaved_rows(uint32_t rows) {
  // the van der Corput sequence in base 2 over the next power of two,
  // skipping the indices past the last row
  std::vector<uint32_t> order;
  order.reserve(rows);
  if (rows == 0) return order;
  const uint32_t bits = uint32_t(std::bit_width(rows - 1));
  for (uint64_t i = 0; i < (uint64_t(1) << bits); ++i) {
    uint32_t reversed = 0;
    for (uint32_t b = 0; b < bits; ++b)
      if (i & (uint64_t(1) << b)) reversed |= 1u << (bits - 1 - b);
    if (reversed < rows) order.push_back(reversed);
  }
  return order;
}

void PieceSizer::record(uint64_t pixels, double seconds) {
  if (pixels == 0) return;
  recent_[count_++ % recent_.size()] = std::max(seconds, 0.0) / double(pixels);
  const double per_pixel = *std::max_element(recent_.begin(), recent_.end());
  const double fit = per_pixel > 0 ? target_s_ / per_pixel : INFINITY;
  // the last piece's size bounds the growth, not the next piece's estimate:
  // a piece that ran too long makes the next one as much smaller at once
  const double most = double(pixels) * most_growth;
  pixels_ = uint64_t(std::clamp(std::floor(std::min(fit, most)), double(min_pixels), 1e18));
}

PassCursor::PassCursor(const PixelRegion& region)
    : region_(region), rows_(interleaved_rows(region.empty() ? 0 : region.height())),
      cells_per_row_((region.width() + cell_pixels - 1) / cell_pixels) {
  for (uint32_t j : interleaved_rows(group_rows))
    offsets_.push_back(uint32_t(uint64_t(j) * cells_per_row_ / group_rows));
}

std::vector<PixelRegion> PassCursor::next(uint64_t pixels) {
  if (done()) return {};
  const uint64_t width = region_.width();
  if (group_.empty() && pixels >= width * group_rows) return next_rows(pixels / width);
  if (group_.empty()) {
    const size_t count = std::min<size_t>(group_rows, rows_.size() - next_row_);
    group_.assign(rows_.begin() + long(next_row_), rows_.begin() + long(next_row_ + count));
    next_row_ += count;
    group_cell_ = 0;
  }
  return next_cells(std::max<uint64_t>(pixels / cell_pixels, 1));
}

std::vector<PixelRegion> PassCursor::next_rows(uint64_t count) {
  // whole rows, each a region (rows next to each other in the image too make one)
  std::vector<PixelRegion> piece;
  count = std::min<uint64_t>(count, rows_.size() - next_row_);
  for (size_t i = 0; i < count; ++i) {
    const uint32_t y = region_.y0 + rows_[next_row_ + i];
    if (!piece.empty() && piece.back().y1 == y) piece.back().y1 = y + 1;
    else piece.push_back({region_.x0, y, region_.x1, y + 1});
  }
  next_row_ += count;
  pixels_done_ += count * region_.width();
  return piece;
}

std::vector<PixelRegion> PassCursor::next_cells(uint64_t cells) {
  // cell k of the group is the (k / rows)th cell of row k % rows; row j's
  // cells start at column cell offset(j) and wrap around
  const uint32_t rows = uint32_t(group_.size());
  const uint64_t total = uint64_t(rows) * cells_per_row_;
  const uint64_t begin = group_cell_, end = std::min(total, begin + cells);
  std::vector<PixelRegion> piece;
  for (uint32_t j = 0; j < rows; ++j) {
    // this row's cells in [begin, end): indices c with c * rows + j in it
    const uint64_t c0 = (begin + rows - 1 - j) / rows, c1 = (end + rows - 1 - j) / rows;
    if (c1 <= c0) continue;
    const uint32_t offset = offsets_[j];
    const uint32_t y = region_.y0 + group_[j];
    // [c0, c1) rotated by offset: one run of cells, or two where it wraps
    const uint64_t a = (c0 + offset) % cells_per_row_, n = c1 - c0;
    auto add = [&](uint64_t first_cell, uint64_t cell_count) {
      const uint32_t x0 = region_.x0 + uint32_t(first_cell * cell_pixels);
      const uint64_t end_column = (first_cell + cell_count) * cell_pixels;
      const uint32_t x1 = region_.x0 + uint32_t(std::min<uint64_t>(region_.width(), end_column));
      piece.push_back({x0, y, x1, y + 1});
      pixels_done_ += x1 - x0;
    };
    if (a + n <= cells_per_row_) {
      add(a, n);
    } else {
      add(a, cells_per_row_ - a);
      add(0, a + n - cells_per_row_);
    }
  }
  group_cell_ = end;
  if (group_cell_ == total) group_.clear();
  return piece;
}

} // namespace vkray::app
