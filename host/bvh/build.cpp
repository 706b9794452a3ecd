// build.cpp — see build.h.
#include "bvh/build.h"

#include <algorithm>
#include <atomic>
#include <future>
#include <memory>
#include <thread>

namespace vkray::bvh {

namespace {

/// A subtree while it is built; flattened into Bvh::nodes at the end.
struct TempNode {
  Bounds3 bounds;
  uint32_t first = 0, count = 0; // leaf range in `order` when count > 0
  std::unique_ptr<TempNode> child[2];
};

struct Bin {
  Bounds3 bounds;
  uint32_t count = 0;
};

class Builder {
public:
  Builder(const std::vector<Bounds3>& bounds, const BuildOptions& options)
      : bounds_(bounds), options_(options), order_(bounds.size()), centroids_(bounds.size()) {
    for (uint32_t i = 0; i < bounds.size(); ++i) {
      order_[i] = i;
      centroids_[i] = bounds[i].centroid();
    }
    uint32_t threads = options.threads ? options.threads : std::thread::hardware_concurrency();
    spare_threads_ = int(std::max(1u, threads)) - 1;
  }

  std::unique_ptr<TempNode> build(uint32_t begin, uint32_t end) {
    auto node = std::make_unique<TempNode>();
    Bounds3 centroid_bounds;
    for (uint32_t i = begin; i < end; ++i) {
      node->bounds.grow(bounds_[order_[i]]);
      centroid_bounds.grow(centroids_[order_[i]]);
    }
    uint32_t count = end - begin;
    node->first = begin;
    node->count = count;
    if (count == 1) return node;

    // find the cheapest binned split
    float leaf_cost = float(count);
    Split split = find_split(begin, end, centroid_bounds, node->bounds.area());
    uint32_t mid;
    if (split.axis >= 0 && (split.cost < leaf_cost || count > options_.max_leaf_size)) {
      mid = partition(begin, end, split, centroid_bounds);
    } else if (count > options_.max_leaf_size) {
      // every centroid the same (or no useful bin): split by index
      mid = begin + count / 2;
    } else {
      return node; // a leaf is cheapest
    }
    if (mid == begin || mid == end) mid = begin + count / 2;

    // children; a large subtree on its own thread while threads remain
    node->count = 0;
    constexpr uint32_t parallel_threshold = 1u << 14;
    if (count > parallel_threshold && spare_threads_.fetch_sub(1) > 0) {
      auto left = std::async(std::launch::async, [&, begin, mid] { return build(begin, mid); });
      node->child[1] = build(mid, end);
      node->child[0] = left.get();
      spare_threads_.fetch_add(1);
    } else {
      if (count > parallel_threshold) spare_threads_.fetch_add(1);
      node->child[0] = build(begin, mid);
      node->child[1] = build(mid, end);
    }
    return node;
  }

  std::vector<uint32_t>& order() { return order_; }

private:
  struct Split {
    int axis = -1;
    uint32_t bin = 0; // primitives in bins [0, bin] go left
    float cost = 0;
  };

  uint32_t bin_of(glm::vec3 c, int axis, const Bounds3& cb) const {
    float extent = cb.max[axis] - cb.min[axis];
    auto b = uint32_t(float(options_.bins) * (c[axis] - cb.min[axis]) / extent);
    return std::min(b, options_.bins - 1);
  }

  Split find_split(uint32_t begin, uint32_t end, const Bounds3& cb, float node_area) const {
    Split best;
    best.cost = std::numeric_limits<float>::max();
    const uint32_t n = options_.bins;
    std::vector<Bin> bins(n);
    std::vector<float> right_area(n), right_count(n);
    for (int axis = 0; axis < 3; ++axis) {
      if (!(cb.max[axis] > cb.min[axis])) continue;
      std::fill(bins.begin(), bins.end(), Bin{});
      for (uint32_t i = begin; i < end; ++i) {
        Bin& b = bins[bin_of(centroids_[order_[i]], axis, cb)];
        b.bounds.grow(bounds_[order_[i]]);
        ++b.count;
      }
      // sweep from the right, then from the left
      Bounds3 acc;
      uint32_t acc_count = 0;
      for (uint32_t i = n - 1; i > 0; --i) {
        acc.grow(bins[i].bounds);
        acc_count += bins[i].count;
        right_area[i] = acc.area();
        right_count[i] = float(acc_count);
      }
      acc = {};
      acc_count = 0;
      for (uint32_t i = 0; i + 1 < n; ++i) {
        acc.grow(bins[i].bounds);
        acc_count += bins[i].count;
        if (acc_count == 0 || right_count[i + 1] == 0) continue;
        float cost = options_.traversal_cost +
                     (acc.area() * float(acc_count) + right_area[i + 1] * right_count[i + 1]) /
                         node_area;
        if (cost < best.cost) best = {axis, i, cost};
      }
    }
    return best;
  }

  uint32_t partition(uint32_t begin, uint32_t end, const Split& split, const Bounds3& cb) {
    auto it = std::partition(order_.begin() + begin, order_.begin() + end, [&](uint32_t p) {
      return bin_of(centroids_[p], split.axis, cb) <= split.bin;
    });
    return uint32_t(it - order_.begin());
  }

  const std::vector<Bounds3>& bounds_;
  BuildOptions options_;
  std::vector<uint32_t> order_;
  std::vector<glm::vec3> centroids_;
  std::atomic<int> spare_threads_{0};
};

/// Depth-first flattening: children of a node are stored next to each other.
void flatten(const TempNode& node, uint32_t index, uint32_t level, Bvh& out) {
  out.depth = std::max(out.depth, level);
  out.nodes[index].bounds = node.bounds;
  if (!node.child[0]) {
    out.nodes[index].first = node.first;
    out.nodes[index].count = node.count;
    return;
  }
  auto first = uint32_t(out.nodes.size());
  out.nodes.resize(out.nodes.size() + 2);
  out.nodes[index].first = first;
  out.nodes[index].count = 0;
  flatten(*node.child[0], first, level + 1, out);
  flatten(*node.child[1], first + 1, level + 1, out);
}

} // namespace

Bvh build_bvh(const std::vector<Bounds3>& primitive_bounds, const BuildOptions& options) {
  Bvh bvh;
  if (primitive_bounds.empty()) return bvh;
  BuildOptions o = options;
  o.max_leaf_size = std::max(1u, o.max_leaf_size);
  o.bins = std::max(2u, o.bins);
  Builder builder(primitive_bounds, o);
  std::unique_ptr<TempNode> root = builder.build(0, uint32_t(primitive_bounds.size()));
  bvh.nodes.resize(1);
  flatten(*root, 0, 1, bvh);
  bvh.order = std::move(builder.order());
  return bvh;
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
