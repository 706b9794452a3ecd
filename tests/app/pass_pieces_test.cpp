// pass_pieces_test.cpp — a pass cut into pieces (app/pass_pieces.h): the
// interleaved row order, piece sizes from measured time, and a cursor that
// covers every pixel of a region exactly once.
#include "app/pass_pieces.h"

#include <algorithm>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

namespace vkray::app {
namespace {

TEST(InterleavedRows, IsTheBitReversedOrder) {
  EXPECT_EQ(interleaved_rows(8), (std::vector<uint32_t>{0, 4, 2, 6, 1, 5, 3, 7}));
  EXPECT_EQ(interleaved_rows(5), (std::vector<uint32_t>{0, 4, 2, 1, 3})); // 0 4 2 6 1 5 3 7 less 6, 5, 7
  EXPECT_EQ(interleaved_rows(1), (std::vector<uint32_t>{0}));
  EXPECT_TRUE(interleaved_rows(0).empty());
}

TEST(InterleavedRows, VisitsEveryRowOnce) {
  for (uint32_t rows : {2u, 3u, 7u, 100u, 256u, 257u, 1000u, 2160u}) {
    std::vector<uint32_t> order = interleaved_rows(rows);
    std::sort(order.begin(), order.end());
    std::vector<uint32_t> all(rows);
    std::iota(all.begin(), all.end(), 0u);
    EXPECT_EQ(order, all) << rows << " rows";
  }
}

// what keeps pieces even: 16 consecutive entries of 256 rows are one row of
// each band of 16, so a piece of them costs the image's average, not a band's
TEST(InterleavedRows, EachRunOfSixteenOf256RowsHasOneRowInEachSixteenthOfTheImage) {
  const std::vector<uint32_t> order = interleaved_rows(256);
  for (size_t run = 0; run < 256; run += 16) {
    std::vector<uint32_t> bands;
    for (size_t i = run; i < run + 16; ++i) bands.push_back(order[i] / 16);
    std::sort(bands.begin(), bands.end());
    std::vector<uint32_t> each(16);
    std::iota(each.begin(), each.end(), 0u);
    EXPECT_EQ(bands, each) << "run from " << run;
  }
}

// (a target of 0.5 s and powers of two keep the arithmetic exact)
TEST(PieceSizer, StartsSmallAndAtMostDoublesWhileCheap) {
  PieceSizer sizer(0.5);
  EXPECT_EQ(sizer.next(), 32u);
  sizer.record(32, 1e-7);
  EXPECT_EQ(sizer.next(), 64u);
  sizer.record(64, 2e-7);
  EXPECT_EQ(sizer.next(), 128u);
}

TEST(PieceSizer, AimsAtTheTargetFromTheTimePerPixel) {
  PieceSizer sizer(0.5);
  sizer.record(256, 0.125); // 1024 would fit, doubling allows 512
  EXPECT_EQ(sizer.next(), 512u);
  PieceSizer other(0.5);
  other.record(4096, 1.0); // 2048 fit
  EXPECT_EQ(other.next(), 2048u);
}

TEST(PieceSizer, APieceThatRanLongShrinksTheNextAtOnceAndACheapOneAfterItDoesNotUndoThat) {
  PieceSizer sizer(0.5);
  sizer.record(1024, 4.0); // eight times the target: an eighth of the pixels
  EXPECT_EQ(sizer.next(), 128u);
  sizer.record(128, 1e-5); // cheap now, but the worst of the last pieces still holds
  EXPECT_EQ(sizer.next(), 128u);
  for (int i = 0; i < 3; ++i) sizer.record(128, 1e-5); // four cheap pieces since: growth again
  EXPECT_EQ(sizer.next(), 256u);
}

TEST(PieceSizer, NeverBelowTheSmallestPiece) {
  PieceSizer sizer(0.5);
  sizer.record(8, 100.0);
  EXPECT_EQ(sizer.next(), PieceSizer::min_pixels);
}

/// Runs a cursor over `region` with piece sizes from `sizes` (cycled) and
/// counts how often each pixel is covered.
std::vector<int> coverage(const PixelRegion& region, uint32_t width, uint32_t height,
                          const std::vector<uint64_t>& sizes, uint32_t& pieces) {
  std::vector<int> hits(size_t(width) * height, 0);
  PassCursor cursor(region);
  pieces = 0;
  while (!cursor.done()) {
    const uint64_t before = cursor.pixels_done();
    const std::vector<PixelRegion> piece = cursor.next(sizes[pieces++ % sizes.size()]);
    uint64_t pixels = 0;
    for (const PixelRegion& r : piece) {
      EXPECT_FALSE(r.empty());
      EXPECT_TRUE(region.contains(r.x0, r.y0) && region.contains(r.x1 - 1, r.y1 - 1));
      for (uint32_t y = r.y0; y < r.y1; ++y)
        for (uint32_t x = r.x0; x < r.x1; ++x) ++hits[size_t(y) * width + x];
      pixels += uint64_t(r.width()) * r.height();
    }
    EXPECT_EQ(cursor.pixels_done() - before, pixels);
    EXPECT_LE(pixels, std::max<uint64_t>(sizes[(pieces - 1) % sizes.size()], PassCursor::cell_pixels));
    EXPECT_LE(piece.size(), std::max<uint64_t>(2 * PassCursor::group_rows, pixels / region.width()));
    EXPECT_GE(pixels, 1u);
  }
  EXPECT_EQ(cursor.pixels_done(), cursor.pixels());
  return hits;
}

TEST(PassCursor, CoversEveryPixelOfTheRegionOnceWhateverThePieceSizes) {
  std::mt19937 random(16);
  std::uniform_int_distribution<uint64_t> size(0, 3000);
  std::vector<uint64_t> sizes(97);
  for (uint64_t& s : sizes) s = size(random);
  const PixelRegion region{3, 5, 103, 70}; // 100 x 65 inside 110 x 80
  uint32_t pieces = 0;
  const std::vector<int> hits = coverage(region, 110, 80, sizes, pieces);
  for (uint32_t y = 0; y < 80; ++y)
    for (uint32_t x = 0; x < 110; ++x)
      ASSERT_EQ(hits[size_t(y) * 110 + x], region.contains(x, y) ? 1 : 0) << x << ", " << y;
  EXPECT_GT(pieces, 5u);
}

// the first pieces of a pass are a few pixels each: they come from rows and
// columns all over the image, not from the top left corner
TEST(PassCursor, TheFirstSmallPiecesSampleRowsAndColumnsAllOverTheImage) {
  PassCursor cursor({0, 0, 256, 256});
  std::vector<PixelRegion> piece = cursor.next(32); // four cells of 8 pixels
  ASSERT_EQ(piece.size(), 4u);
  EXPECT_EQ(piece[0], (PixelRegion{0, 0, 8, 1}));
  EXPECT_EQ(piece[1], (PixelRegion{128, 128, 136, 129}));
  EXPECT_EQ(piece[2], (PixelRegion{64, 64, 72, 65}));
  EXPECT_EQ(piece[3], (PixelRegion{192, 192, 200, 193}));
  piece = cursor.next(32); // the same cell of the group's other four rows
  ASSERT_EQ(piece.size(), 4u);
  EXPECT_EQ(piece[0], (PixelRegion{32, 32, 40, 33}));
  EXPECT_EQ(piece[3], (PixelRegion{224, 224, 232, 225}));
  piece = cursor.next(3); // at least a cell: the next cell of the group's first row
  ASSERT_EQ(piece.size(), 1u);
  EXPECT_EQ(piece[0], (PixelRegion{8, 0, 16, 1}));
  EXPECT_EQ(cursor.pixels_done(), 72u);
}

TEST(PassCursor, ACellPieceWrapsAroundTheRowAndPiecesOfEightRowsAreWholeRows) {
  PassCursor cursor({0, 0, 20, 16}); // cells of 8, 8 and 4 pixels a row
  std::vector<PixelRegion> piece = cursor.next(160); // eight whole rows: 0 8 4 12 2 10 6 14
  ASSERT_EQ(piece.size(), 8u);
  EXPECT_EQ(piece[1], (PixelRegion{0, 8, 20, 9}));
  piece = cursor.next(159); // 19 cells of the group of rows 1 9 5 13 3 11 7 15
  // seven of the cells are the 4-pixel last cell of a row
  EXPECT_EQ(cursor.pixels_done(), 160u + 19 * 8 - 7 * 4);
  // row 9 (second of the group) starts at cell 4 * 3 / 8 = 1 and wraps: cells 1, 2, then 0
  EXPECT_NE(std::find(piece.begin(), piece.end(), PixelRegion{8, 9, 20, 10}), piece.end());
  EXPECT_NE(std::find(piece.begin(), piece.end(), PixelRegion{0, 9, 8, 10}), piece.end());
  cursor.next(1000);
  EXPECT_TRUE(cursor.done());
  EXPECT_EQ(cursor.pixels_done(), 320u);
  EXPECT_TRUE(cursor.next(10).empty());
}

TEST(PassCursor, AnEmptyRegionIsDoneAtOnce) {
  PassCursor cursor({4, 4, 4, 9});
  EXPECT_TRUE(cursor.done());
  EXPECT_EQ(cursor.pixels(), 0u);
}

} // namespace
} // namespace vkray::app
