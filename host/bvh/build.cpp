// build.cpp — see build.h.
//
// How the time is kept down (Wald 2007, section 4; Embree's binned builder
// works alike): the primitives are copied once into PrimRefs (prim_ref.h),
// which the builder partitions in place, so that every pass reads memory in
// order and no pass looks up a primitive through an index. Each node makes two
// passes over its primitives: one bins the centroids on all three axes at
// once, one partitions them while it gathers the children's centroid bounds;
// the children's boxes come from the bins. Large nodes bin in parallel over
// the threads that are idle, and every node is written straight into its
// place in the flattened tree (depth first, the two children of a node side by
// side), except that a large right subtree may be built on a thread of its own
// and copied in after its left sibling's.
//
// The tree is the one a plain scalar binned builder gives: the bin of a
// centroid is computed with the same arithmetic, the partition swaps the
// primitives as std::partition does, and the boxes are exact unions, so that
// thread count and vector width never change the tree or the leaf order.
#include "bvh/build.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <future>
#include <memory>
#include <thread>

#include "bvh/prim_ref.h"
#include "core/huge_pages.h"

namespace vkray::bvh {

namespace {

/// A run of PrimRefs with their box and the box of their centroids.
struct Range {
  uint32_t begin = 0, end = 0;
  Box4 bounds, centroids;
  uint32_t count() const { return end - begin; }
};

/// The SAH bins of the three axes (axis * n + bin) and the sweep's scratch.
/// Between nodes every bin is empty again (find_split empties those in use).
struct Bins {
  uint32_t n = 0;
  std::vector<Box4> boxes;
  std::vector<uint32_t> counts;
  uint64_t occupied_mask[3] = {0, 0, 0}; ///< bit b: bin b is occupied (n <= 64)
  std::vector<uint32_t> occupied;
  std::vector<Box4> right_box;
  std::vector<float> right_count;

  void reset(uint32_t bins) {
    n = bins;
    boxes.assign(3 * size_t(n), Box4{});
    counts.assign(3 * size_t(n), 0);
    std::fill(std::begin(occupied_mask), std::end(occupied_mask), 0);
    occupied.resize(n);
    right_box.resize(n);
    right_count.resize(n);
  }
  /// Grows p's bin on each axis by its box and its count by 1.
  void add(const PrimRef& p, const BinMapper& map) {
    Float4 lo = p.box_lo();
    Int4 b = map.bins_of(p.centroid());
    for (uint32_t axis = 0; axis < 3; ++axis) {
      uint32_t k = axis * n + uint32_t(b[axis]);
      boxes[k].grow(lo, p.hi);
      ++counts[k];
      occupied_mask[axis] |= uint64_t(1) << (uint32_t(b[axis]) & 63);
    }
  }
  /// Bins refs[begin, end). Neighbouring primitives mostly share their bins,
  /// so each update waits on the one before it (through memory); from 64
  /// primitives on, the two halves are binned side by side, the second into
  /// `spare` (empty, with n bins), which is merged in and emptied after.
  void add(const PrimRef* refs, uint32_t begin, uint32_t end, const BinMapper& map, Bins& spare) {
    if (end - begin < 64) {
      for (uint32_t i = begin; i < end; ++i) add(refs[i], map);
      return;
    }
    const uint32_t half = (end - begin) / 2, mid = begin + half;
    for (uint32_t i = 0; i < half; ++i) {
      add(refs[begin + i], map);
      spare.add(refs[mid + i], map);
    }
    if (mid + half < end) spare.add(refs[end - 1], map);
    merge_and_empty(spare);
  }
  /// Adds `other` (primitives after this one's) to these bins. A box grows
  /// by min and max, which keep the later of equal values (a -0 after a +0),
  /// so that merging in order gives the bits of one pass in order.
  void merge(const Bins& other) {
    for (size_t k = 0; k < boxes.size(); ++k) {
      boxes[k].grow(other.boxes[k]);
      counts[k] += other.counts[k];
    }
    for (int axis = 0; axis < 3; ++axis) occupied_mask[axis] |= other.occupied_mask[axis];
  }
  /// merge(other), then `other` emptied (both with at most 64 bins: only the
  /// occupied ones are visited).
  void merge_and_empty(Bins& other) {
    if (n > 64) {
      merge(other);
      other.reset(n);
      return;
    }
    for (uint32_t axis = 0; axis < 3; ++axis) {
      for (uint64_t bits = other.occupied_mask[axis]; bits; bits &= bits - 1) {
        uint32_t k = axis * n + uint32_t(std::countr_zero(bits));
        boxes[k].grow(other.boxes[k]);
        counts[k] += other.counts[k];
        other.boxes[k] = Box4{};
        other.counts[k] = 0;
      }
      occupied_mask[axis] |= other.occupied_mask[axis];
      other.occupied_mask[axis] = 0;
    }
  }
};

/// Scratch bins per thread, so that no node allocates: the node's and a
/// spare set for binning two runs side by side.
struct ThreadBins {
  Bins bins, spare;
};
ThreadBins& thread_bins(uint32_t n) {
  thread_local ThreadBins b;
  if (b.bins.n != n) {
    b.bins.reset(n);
    b.spare.reset(n);
  }
  return b;
}

/// A subtree in flattened order: nodes[0] is its root.
struct Subtree {
  std::vector<BuildNode> nodes;
  uint32_t depth = 0;
};

/// Runs f(0) .. f(chunks - 1), f(0) on the calling thread.
template <class F> void run_chunks(uint32_t chunks, const F& f) {
  std::vector<std::future<void>> others;
  for (uint32_t c = 1; c < chunks; ++c) others.push_back(std::async(std::launch::async, f, c));
  f(0);
  for (std::future<void>& o : others) o.get();
}

/// [begin, end) cut into `chunks` near-equal pieces: the c-th piece's start.
uint32_t chunk_start(uint32_t begin, uint32_t end, uint32_t chunks, uint32_t c) {
  return begin + uint32_t(uint64_t(end - begin) * c / chunks);
}

class Builder {
public:
  /// Over `count` primitives whose boxes are bounds_of(0 .. count - 1).
  template <class BoundsOf>
  Builder(uint32_t count, const BoundsOf& bounds_of, const BuildOptions& options)
      : options_(options), count_(count) {
    threads_ = options.threads ? options.threads : std::thread::hardware_concurrency();
    threads_ = std::max(1u, threads_);
    spare_threads_ = int(threads_) - 1;
    // left uninitialised: make_refs writes every element, on every thread
    refs_.reset(new PrimRef[count]);
    advise_huge_pages(refs_.get(), count * sizeof(PrimRef));
    root_ = make_refs(bounds_of);
  }

  Subtree build() {
    Subtree tree;
    reserve_huge(tree.nodes, 2 * size_t(root_.count()));
    tree.nodes.resize(1);
    build(tree, 0, root_, 1);
    return tree;
  }

  /// Primitive indices in leaf order.
  std::vector<uint32_t> order() const {
    std::vector<uint32_t> out(count_);
    const uint32_t n = count_;
    uint32_t chunks = n > (1u << 16) ? threads_ : 1;
    run_chunks(chunks, [&](uint32_t c) {
      for (uint32_t i = chunk_start(0, n, chunks, c); i < chunk_start(0, n, chunks, c + 1); ++i)
        out[i] = refs_[i].id();
    });
    return out;
  }

private:
  struct Split {
    int axis = -1;
    uint32_t bin = 0; // primitives in bins [0, bin] go left
    float cost = 0;
    Box4 left, right; // their boxes
  };

  static constexpr uint32_t parallel_subtree = 1u << 14; ///< a subtree this large may get a thread
  static constexpr uint32_t parallel_binning = 1u << 16; ///< a node this large bins in parallel

  /// Takes up to `wanted` idle threads; returns how many it got.
  int take_threads(int wanted) {
    int spare = spare_threads_.load();
    while (spare > 0) {
      int got = std::min(spare, wanted);
      if (spare_threads_.compare_exchange_weak(spare, spare - got)) return got;
    }
    return 0;
  }
  void give_threads(int count) { spare_threads_.fetch_add(count); }

  template <class BoundsOf> Range make_refs(const BoundsOf& bounds_of) {
    const uint32_t n = count_;
    uint32_t chunks = n > parallel_binning ? threads_ : 1;
    std::vector<Range> parts(chunks);
    run_chunks(chunks, [&](uint32_t c) {
      Range& part = parts[c];
      for (uint32_t i = chunk_start(0, n, chunks, c); i < chunk_start(0, n, chunks, c + 1); ++i) {
        refs_[i] = PrimRef::make(bounds_of(i), i);
        part.bounds.grow(refs_[i].box_lo(), refs_[i].hi);
        Float4 c4 = refs_[i].centroid();
        part.centroids.grow(c4, c4);
      }
    });
    Range all;
    all.end = n;
    for (const Range& part : parts) {
      all.bounds.grow(part.bounds);
      all.centroids.grow(part.centroids);
    }
    return all;
  }

  /// The box and centroid box of [begin, end), by a pass over it.
  Range measure(uint32_t begin, uint32_t end) const {
    Range r;
    r.begin = begin;
    r.end = end;
    for (uint32_t i = begin; i < end; ++i) {
      r.bounds.grow(refs_[i].box_lo(), refs_[i].hi);
      Float4 c = refs_[i].centroid();
      r.centroids.grow(c, c);
    }
    return r;
  }

  /// Bins the range's centroids, in parallel over idle threads if it is large.
  void bin(const Range& r, const BinMapper& map, ThreadBins& scratch) {
    Bins& bins = scratch.bins;
    int extra = r.count() >= parallel_binning ? take_threads(int(threads_) - 1) : 0;
    if (extra == 0) {
      bins.add(refs_.get(), r.begin, r.end, map, scratch.spare);
      return;
    }
    auto chunks = uint32_t(extra + 1);
    std::vector<Bins> parts(chunks - 1);
    run_chunks(chunks, [&](uint32_t c) {
      Bins& into = c == 0 ? bins : parts[c - 1];
      if (c > 0) into.reset(bins.n);
      ThreadBins& mine = thread_bins(bins.n); // this thread's spare set
      into.add(refs_.get(), chunk_start(r.begin, r.end, chunks, c),
               chunk_start(r.begin, r.end, chunks, c + 1), map, mine.spare);
    });
    give_threads(extra);
    for (const Bins& part : parts) bins.merge(part);
  }

  /// The split of least SAH cost over the bins (Wald 2007): a sweep from the
  /// right, then from the left. Only occupied bins are visited: a split after
  /// an empty bin costs exactly what the split after the occupied bin before
  /// it costs, and the first of equal costs wins, so the choice is the one a
  /// sweep over every bin makes. The split's two boxes come with it, and the
  /// bins are left empty for the next node.
  Split find_split(Bins& bins, const Box4& centroids, float node_area) const {
    Split best;
    best.cost = std::numeric_limits<float>::max();
    const uint32_t n = bins.n;
    uint32_t* occupied = bins.occupied.data();
    Box4* right_box = bins.right_box.data();
    float* right_count = bins.right_count.data();
    for (int axis = 0; axis < 3; ++axis) {
      Box4* boxes = &bins.boxes[size_t(axis) * n];
      uint32_t* counts = &bins.counts[size_t(axis) * n];
      if (!(centroids.hi[axis] > centroids.lo[axis])) {
        // one centroid coordinate: every primitive is in bin 0
        boxes[0] = Box4{};
        counts[0] = 0;
        bins.occupied_mask[axis] = 0;
        continue;
      }
      uint32_t m = 0;
      if (n <= 64) {
        for (uint64_t bits = bins.occupied_mask[axis]; bits; bits &= bits - 1)
          occupied[m++] = uint32_t(std::countr_zero(bits));
        bins.occupied_mask[axis] = 0;
      } else {
        for (uint32_t i = 0; i < n; ++i) {
          occupied[m] = i;
          m += counts[i] != 0;
        }
        bins.occupied_mask[axis] = 0; // meaningless past 64 bins
      }
      Box4 acc;
      uint32_t acc_count = 0;
      for (uint32_t t = m - 1; t > 0 && t < m; --t) {
        acc.grow(boxes[occupied[t]]);
        acc_count += counts[occupied[t]];
        right_box[t] = acc;
        right_count[t] = float(acc_count);
      }
      acc = {};
      acc_count = 0;
      for (uint32_t t = 0; t + 1 < m; ++t) {
        acc.grow(boxes[occupied[t]]);
        acc_count += counts[occupied[t]];
        float cost = options_.traversal_cost +
                     (acc.area() * float(acc_count) + right_box[t + 1].area() * right_count[t + 1]) /
                         node_area;
        if (cost < best.cost) best = {axis, occupied[t], cost, acc, right_box[t + 1]};
      }
      for (uint32_t t = 0; t < m; ++t) {
        boxes[occupied[t]] = Box4{};
        counts[occupied[t]] = 0;
      }
    }
    return best;
  }

  /// Moves the primitives of bins [0, split.bin] to the front, swapping them
  /// as std::partition does (libstdc++'s bidirectional version), and gathers
  /// each side's centroid box on the way: every primitive is tested once.
  uint32_t partition(const Range& r, const Split& split, const BinMapper& map, Box4& left,
                     Box4& right) {
    PrimRef* first = refs_.get() + r.begin;
    PrimRef* last = refs_.get() + r.end;
    const int axis = split.axis;
    const auto bin = int32_t(split.bin);
    // the two centroid boxes in registers, not through a reference picked
    // per primitive
    Box4 lbox = left, rbox = right;
    auto goes_left = [&](const PrimRef& p) {
      Float4 c = p.centroid();
      bool to_left = map.bins_of(c)[axis] <= bin;
      if (to_left) lbox.grow(c, c);
      else rbox.grow(c, c);
      return to_left;
    };
    auto done = [&] {
      left = lbox;
      right = rbox;
      return uint32_t(first - refs_.get());
    };
    for (;;) {
      for (;;) {
        if (first == last) return done();
        if (!goes_left(*first)) break;
        ++first;
      }
      --last;
      for (;;) {
        if (first == last) return done();
        if (goes_left(*last)) break;
        --last;
      }
      std::swap(*first, *last);
      ++first;
    }
  }

  /// Builds the subtree of `r` into tree.nodes[index] and what follows it.
  void build(Subtree& tree, uint32_t index, const Range& r, uint32_t level) {
    const uint32_t count = r.count();
    const Bounds3 bounds = r.bounds.bounds();
    tree.depth = std::max(tree.depth, level);
    tree.nodes[index] = {bounds, r.begin, count};
    if (count == 1) return;

    // find the cheapest binned split
    ThreadBins& scratch = thread_bins(options_.bins);
    Bins& bins = scratch.bins;
    BinMapper map(r.centroids, options_.bins);
    bin(r, map, scratch);
    float leaf_cost = float(count);
    Split split = find_split(bins, r.centroids, bounds.area());
    Range left, right;
    uint32_t mid;
    if (split.axis >= 0 && (split.cost < leaf_cost || count > options_.max_leaf_size)) {
      left.bounds = split.left;
      right.bounds = split.right;
      mid = partition(r, split, map, left.centroids, right.centroids);
    } else if (count > options_.max_leaf_size) {
      // every centroid the same (or no useful bin): split by index
      mid = r.begin;
    } else {
      return; // a leaf is cheapest
    }
    if (mid == r.begin || mid == r.end) {
      mid = r.begin + count / 2;
      left = measure(r.begin, mid);
      right = measure(mid, r.end);
    }
    left.begin = r.begin;
    left.end = right.begin = mid;
    right.end = r.end;

    // children side by side; a large subtree on its own thread while threads remain
    auto first = uint32_t(tree.nodes.size());
    tree.nodes[index].first = first;
    tree.nodes[index].count = 0;
    tree.nodes.resize(first + 2);
    if (count > parallel_subtree && take_threads(1) > 0) {
      // the right subtree on a thread of its own, into a tree of its own; a
      // thread that is done or waits counts as idle at once, so that the
      // threads still building can hand work to it
      auto right_tree = std::async(std::launch::async, [&] {
        Subtree s;
        reserve_huge(s.nodes, 2 * size_t(right.count()));
        s.nodes.resize(1);
        build(s, 0, right, level + 1);
        give_threads(1);
        return s;
      });
      build(tree, first, left, level + 1);
      give_threads(1);
      Subtree right_done = right_tree.get();
      spare_threads_.fetch_sub(1);
      append(tree, first + 1, right_done);
    } else {
      build(tree, first, left, level + 1);
      build(tree, first + 1, right, level + 1);
    }
  }

  /// Places a subtree built apart at tree.nodes[index], its descendants
  /// after the last node of `tree`.
  static void append(Subtree& tree, uint32_t index, const Subtree& sub) {
    // the subtree's node k > 0 goes to base + k - 1; its links shift alike
    auto base = uint32_t(tree.nodes.size());
    auto moved = [base](BuildNode node) {
      if (!node.leaf()) node.first += base - 1;
      return node;
    };
    tree.nodes[index] = moved(sub.nodes[0]);
    tree.nodes.reserve(tree.nodes.size() + sub.nodes.size() - 1);
    for (size_t k = 1; k < sub.nodes.size(); ++k) tree.nodes.push_back(moved(sub.nodes[k]));
    tree.depth = std::max(tree.depth, sub.depth);
  }

  BuildOptions options_;
  uint32_t threads_ = 1;
  uint32_t count_ = 0;
  std::unique_ptr<PrimRef[]> refs_;
  Range root_;
  std::atomic<int> spare_threads_{0};
};

/// The tree over `count` primitives whose boxes are bounds_of(i).
template <class BoundsOf>
Bvh build_over(uint32_t count, const BoundsOf& bounds_of, const BuildOptions& options) {
  Bvh bvh;
  if (count == 0) return bvh;
  BuildOptions o = options;
  o.max_leaf_size = std::max(1u, o.max_leaf_size);
  o.bins = std::max(2u, o.bins);
  Builder builder(count, bounds_of, o);
  Subtree tree = builder.build();
  bvh.nodes = std::move(tree.nodes);
  bvh.depth = tree.depth;
  bvh.order = builder.order();
  return bvh;
}

} // namespace

Bvh build_bvh(const std::vector<Bounds3>& primitive_bounds, const BuildOptions& options) {
  return build_over(uint32_t(primitive_bounds.size()),
                    [&](uint32_t i) -> const Bounds3& { return primitive_bounds[i]; }, options);
}

Bvh build_triangle_bvh(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                       const BuildOptions& options) {
  return build_over(
      uint32_t(triangles.size()),
      [&](uint32_t i) {
        Bounds3 b;
        for (int k = 0; k < 3; ++k) b.grow(positions[triangles[i][k]]);
        return b;
      },
      options);
}

double sah_cost(const Bvh& bvh, float traversal_cost) {
  if (bvh.nodes.empty()) return 0;
  double root_area = bvh.nodes[0].bounds.area();
  if (root_area <= 0) return bvh.nodes[0].count;
  double cost = 0;
  for (const BuildNode& n : bvh.nodes) {
    double weight = n.bounds.area() / root_area;
    cost += weight * (n.leaf() ? double(n.count) : double(traversal_cost));
  }
  return cost;
}

std::vector<uint32_t> leaf_size_histogram(const Bvh& bvh) {
  std::vector<uint32_t> histogram;
  for (const BuildNode& n : bvh.nodes) {
    if (!n.leaf()) continue;
    if (histogram.size() <= n.count) histogram.resize(n.count + 1, 0);
    ++histogram[n.count];
  }
  return histogram;
}

} // namespace vkray::bvh
