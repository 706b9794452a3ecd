// prim_ref.h — the builder's working copy of a primitive: its box in two
// 4-float vectors, so that growing a box, taking a centroid and binning all
// three axes are one vector operation each (the layout of Embree's PrimRef;
// Wald, "On fast Construction of SAH-based Bounding Volume Hierarchies", 2007,
// bins all axes in one pass over such references).
//
// The vectors are GCC/Clang vector extensions: SSE on x86-64, NEON on ARM,
// scalar code elsewhere. Lane 3 of a box is 0 (masked), so that no arithmetic
// ever sees the primitive index stored there in a PrimRef.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>

#include "bvh/bounds.h"

namespace vkray::bvh {

typedef float Float4 __attribute__((vector_size(16)));
typedef int32_t Int4 __attribute__((vector_size(16)));

inline Float4 min4(Float4 a, Float4 b) { return a < b ? a : b; }
inline Float4 max4(Float4 a, Float4 b) { return a > b ? a : b; }

/// x, y, z of a box corner with lane 3 cleared.
inline Float4 xyz(Float4 v) {
  const Int4 mask = {-1, -1, -1, 0};
  return Float4(Int4(v) & mask);
}

/// An axis-aligned box in vectors; default-constructed it is empty.
struct Box4 {
  Float4 lo = {std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
               std::numeric_limits<float>::max(), 0};
  Float4 hi = {-std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(),
               -std::numeric_limits<float>::max(), 0};

  void grow(Float4 l, Float4 h) {
    lo = min4(lo, l);
    hi = max4(hi, h);
  }
  void grow(const Box4& b) { grow(b.lo, b.hi); }
  bool empty() const {
    Int4 inverted = lo > hi;
    return inverted[0] || inverted[1] || inverted[2];
  }
  /// Surface area; 0 for an empty box. The arithmetic of Bounds3::area().
  float area() const {
    if (empty()) return 0;
    Float4 e = hi - lo;
    return 2 * (e[0] * e[1] + e[1] * e[2] + e[2] * e[0]);
  }
  /// The same box as Bounds3 (exactly: min and max only copy floats).
  Bounds3 bounds() const {
    Bounds3 b;
    b.min = glm::vec3(lo[0], lo[1], lo[2]);
    b.max = glm::vec3(hi[0], hi[1], hi[2]);
    return b;
  }
};

/// One primitive: its box with the primitive's index in lane 3 of `lo`.
struct alignas(32) PrimRef {
  Float4 lo, hi;

  static PrimRef make(const Bounds3& b, uint32_t id) {
    return {Float4{b.min.x, b.min.y, b.min.z, std::bit_cast<float>(id)},
            Float4{b.max.x, b.max.y, b.max.z, 0}};
  }
  uint32_t id() const { return std::bit_cast<uint32_t>(lo[3]); }
  Float4 box_lo() const { return xyz(lo); }
  /// 0.5 (min + max), as Bounds3::centroid() computes it.
  Float4 centroid() const { return Float4{0.5f, 0.5f, 0.5f, 0.5f} * (xyz(lo) + hi); }
};

/// Maps a centroid to its bin on each axis, as
/// min(uint(bins * (c - cmin) / extent), bins - 1) (the division kept, so that
/// every bin is the one a scalar builder picks).
struct BinMapper {
  Float4 cmin{}, extent{};
  float scale = 0, last = 0;

  BinMapper(const Box4& centroids, uint32_t bins) : scale(float(bins)), last(float(bins - 1)) {
    cmin = xyz(centroids.lo);
    Float4 e = xyz(centroids.hi) - cmin;
    // a flat axis (never split on) gets extent 1, so that no lane divides by 0
    extent = e > Float4{0, 0, 0, 0} ? e : Float4{1, 1, 1, 1};
  }
  Int4 bins_of(Float4 centroid) const {
    Float4 f = (scale * (centroid - cmin)) / extent;
    f = f > Float4{0, 0, 0, 0} ? f : Float4{0, 0, 0, 0};
    const Float4 top = {last, last, last, last};
    f = f < top ? f : top;
    return __builtin_convertvector(f, Int4);
  }
};

} // namespace vkray::bvh
