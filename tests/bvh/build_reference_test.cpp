// build_reference_test.cpp — the vectorized, parallel builder builds exactly
// the tree of a plain scalar binned SAH builder (Wald 2007), written here the
// simple way: node bounds by a pass, each axis binned by its own pass through
// an index array, std::partition on the indices, std::unique_ptr nodes
// flattened depth first. Same nodes, same boxes, same leaf order, so that
// images rendered over either tree are the same.
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "bvh/build.h"

using namespace vkray::bvh;

namespace {

struct RefNode {
  Bounds3 bounds;
  uint32_t first = 0, count = 0;
  std::unique_ptr<RefNode> child[2];
};

class ReferenceBuilder {
public:
  ReferenceBuilder(const std::vector<Bounds3>& boxes, const BuildOptions& o)
      : boxes_(boxes), o_(o), order_(boxes.size()) {
    for (uint32_t i = 0; i < boxes.size(); ++i) order_[i] = i;
  }

  Bvh build() {
    std::unique_ptr<RefNode> root = node(0, uint32_t(boxes_.size()));
    Bvh out;
    out.nodes.resize(1);
    flatten(*root, 0, 1, out);
    out.order = order_;
    return out;
  }

private:
  uint32_t bin_of(glm::vec3 c, int axis, const Bounds3& cb) const {
    float extent = cb.max[axis] - cb.min[axis];
    auto b = uint32_t(float(o_.bins) * (c[axis] - cb.min[axis]) / extent);
    return std::min(b, o_.bins - 1);
  }

  std::unique_ptr<RefNode> node(uint32_t begin, uint32_t end) {
    auto n = std::make_unique<RefNode>();
    Bounds3 cb;
    for (uint32_t i = begin; i < end; ++i) {
      n->bounds.grow(boxes_[order_[i]]);
      cb.grow(boxes_[order_[i]].centroid());
    }
    uint32_t count = end - begin;
    n->first = begin;
    n->count = count;
    if (count == 1) return n;
    int best_axis = -1;
    uint32_t best_bin = 0;
    float best_cost = std::numeric_limits<float>::max();
    for (int axis = 0; axis < 3; ++axis) {
      if (!(cb.max[axis] > cb.min[axis])) continue;
      std::vector<Bounds3> bin(o_.bins);
      std::vector<uint32_t> bin_count(o_.bins, 0);
      for (uint32_t i = begin; i < end; ++i) {
        uint32_t b = bin_of(boxes_[order_[i]].centroid(), axis, cb);
        bin[b].grow(boxes_[order_[i]]);
        ++bin_count[b];
      }
      for (uint32_t split = 0; split + 1 < o_.bins; ++split) {
        Bounds3 l, r;
        uint32_t nl = 0, nr = 0;
        for (uint32_t b = 0; b < o_.bins; ++b) {
          (b <= split ? l : r).grow(bin[b]);
          (b <= split ? nl : nr) += bin_count[b];
        }
        if (nl == 0 || nr == 0) continue;
        float cost = o_.traversal_cost +
                     (l.area() * float(nl) + r.area() * float(nr)) / n->bounds.area();
        if (cost < best_cost) {
          best_cost = cost;
          best_axis = axis;
          best_bin = split;
        }
      }
    }
    uint32_t mid;
    if (best_axis >= 0 && (best_cost < float(count) || count > o_.max_leaf_size)) {
      auto it = std::partition(order_.begin() + begin, order_.begin() + end, [&](uint32_t p) {
        return bin_of(boxes_[p].centroid(), best_axis, cb) <= best_bin;
      });
      mid = uint32_t(it - order_.begin());
    } else if (count > o_.max_leaf_size) {
      mid = begin + count / 2;
    } else {
      return n;
    }
    if (mid == begin || mid == end) mid = begin + count / 2;
    n->count = 0;
    n->child[0] = node(begin, mid);
    n->child[1] = node(mid, end);
    return n;
  }

  static void flatten(const RefNode& n, uint32_t index, uint32_t level, Bvh& out) {
    out.depth = std::max(out.depth, level);
    out.nodes[index].bounds = n.bounds;
    out.nodes[index].first = n.first;
    out.nodes[index].count = n.count;
    if (!n.child[0]) return;
    auto first = uint32_t(out.nodes.size());
    out.nodes.resize(first + 2);
    out.nodes[index].first = first;
    flatten(*n.child[0], first, level + 1, out);
    flatten(*n.child[1], first + 1, level + 1, out);
  }

  const std::vector<Bounds3>& boxes_;
  BuildOptions o_;
  std::vector<uint32_t> order_;
};

/// Boxes of a height field's triangles: the two of a grid cell share their
/// box, so many nodes have flat centroid axes and equal centroids.
std::vector<Bounds3> terrain_boxes(uint32_t n) {
  std::vector<Bounds3> out;
  auto h = [](float x, float z) { return 0.1f * std::sin(7 * x) * std::cos(5 * z); };
  for (uint32_t j = 0; j + 1 < n; ++j) {
    for (uint32_t i = 0; i + 1 < n; ++i) {
      float x0 = float(i) / float(n), x1 = float(i + 1) / float(n);
      float z0 = float(j) / float(n), z1 = float(j + 1) / float(n);
      glm::vec3 a(x0, h(x0, z0), z0), b(x1, h(x1, z0), z0), c(x0, h(x0, z1), z1),
          d(x1, h(x1, z1), z1);
      Bounds3 t0, t1;
      for (glm::vec3 p : {a, c, b}) t0.grow(p);
      for (glm::vec3 p : {b, c, d}) t1.grow(p);
      out.push_back(t0);
      out.push_back(t1);
    }
  }
  return out;
}

std::vector<Bounds3> random_boxes(uint32_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<Bounds3> boxes(n);
  for (auto& b : boxes) {
    glm::vec3 c(u(rng), u(rng), u(rng));
    if (u(rng) < 0.5f) c *= 0.01f; // a dense cluster
    if (u(rng) < 0.1f) c = glm::vec3(0.5f); // duplicates
    glm::vec3 e = glm::vec3(u(rng), u(rng), u(rng)) * 0.02f;
    b.grow(c - e);
    b.grow(c + e);
  }
  return boxes;
}

void expect_same_tree(const Bvh& got, const Bvh& want) {
  ASSERT_EQ(got.nodes.size(), want.nodes.size());
  EXPECT_EQ(got.depth, want.depth);
  EXPECT_EQ(got.order, want.order);
  for (size_t i = 0; i < got.nodes.size(); ++i) {
    const BuildNode& g = got.nodes[i];
    const BuildNode& w = want.nodes[i];
    ASSERT_EQ(g.first, w.first) << "node " << i;
    ASSERT_EQ(g.count, w.count) << "node " << i;
    ASSERT_EQ(g.bounds.min, w.bounds.min) << "node " << i;
    ASSERT_EQ(g.bounds.max, w.bounds.max) << "node " << i;
  }
}

} // namespace

TEST(BvhBuildReference, SameTreeAsTheScalarBuilder) {
  struct Case {
    std::vector<Bounds3> boxes;
    BuildOptions options;
  };
  std::vector<Case> cases = {
      {random_boxes(3, 1), {}},
      {random_boxes(100, 2), {.max_leaf_size = 1}},
      {random_boxes(5000, 3), {.max_leaf_size = 8, .bins = 7}},
      {random_boxes(3000, 6), {.bins = 100}}, // more bins than the occupancy mask holds
      {random_boxes(3000, 6), {.bins = 16}},  // then fewer, on the same thread
      {random_boxes(90000, 4), {.threads = 1}},
      {random_boxes(90000, 4), {.threads = 3}},
      {random_boxes(20000, 5), {.max_leaf_size = 2, .bins = 40, .traversal_cost = 0.3f}},
      {terrain_boxes(180), {.threads = 2}},
      {terrain_boxes(60), {.max_leaf_size = 8, .bins = 2}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(testing::Message() << c.boxes.size() << " boxes, leaves <= "
                                    << c.options.max_leaf_size << ", " << c.options.bins
                                    << " bins, " << c.options.threads << " threads");
    expect_same_tree(build_bvh(c.boxes, c.options), ReferenceBuilder(c.boxes, c.options).build());
  }
}
