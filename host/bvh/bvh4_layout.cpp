// bvh4_layout.cpp — see bvh4_layout.h.
#include "bvh/bvh4_layout.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <string>

#include "core/error.h"

namespace vkray::bvh {

namespace {

constexpr uint32_t no_child = 0xffffffffu;

/// Build node `node`'s children, opened largest surface area first until
/// there are four or only leaves are left (Wald et al. 2008); they stay in
/// the binary tree's left-to-right order. A leaf `node` (a lone leaf root)
/// is its own one child. Unused slots are no_child.
std::array<uint32_t, 4> gather_children(const std::vector<BuildNode>& nodes, uint32_t node) {
  std::array<uint32_t, 4> kids{no_child, no_child, no_child, no_child};
  if (nodes[node].leaf()) {
    kids[0] = node;
    return kids;
  }
  kids[0] = nodes[node].first;
  kids[1] = nodes[node].first + 1;
  uint32_t n = 2;
  while (n < 4) {
    int best = -1;
    float best_area = -1;
    for (uint32_t i = 0; i < n; ++i) {
      const BuildNode& c = nodes[kids[i]];
      if (c.leaf()) continue;
      float a = c.bounds.area();
      if (a > best_area) best_area = a, best = int(i);
    }
    if (best < 0) break;
    const uint32_t open = kids[uint32_t(best)];
    for (uint32_t i = n; i > uint32_t(best) + 1; --i) kids[i] = kids[i - 1];
    kids[uint32_t(best)] = nodes[open].first;
    kids[uint32_t(best) + 1] = nodes[open].first + 1;
    ++n;
  }
  return kids;
}

/// A leaf's ref; throws where it does not fit.
uint32_t leaf_ref(const BuildNode& leaf, uint32_t leaf_offset) {
  const uint64_t first = uint64_t(leaf.first) + leaf_offset;
  if (leaf.count > BVH4_COUNT_MASK)
    throw RuntimeError("BVH4 layout: a leaf of " + std::to_string(leaf.count) +
                       " triangles; a 4-wide node holds at most " +
                       std::to_string(BVH4_COUNT_MASK) + " in a leaf");
  if (first + leaf.count - 1 > BVH4_FIRST_MASK)
    throw RuntimeError("BVH4 layout: the scene has more than " +
                       std::to_string(uint64_t(BVH4_FIRST_MASK) + 1) + " triangles");
  return BVH4_LEAF_BIT | leaf.count << BVH4_COUNT_SHIFT | uint32_t(first);
}

/// Slot `slot` of `out`: the box of build node `c` (FLT_MAX for an empty one) and `ref`.
void set_slot(Bvh4Node& out, glm::length_t slot, const Bounds3* box, uint32_t ref) {
  const glm::vec3 lo = box ? box->min : glm::vec3(FLT_MAX), hi = box ? box->max : glm::vec3(FLT_MAX);
  out.min_x[slot] = lo.x, out.max_x[slot] = hi.x;
  out.min_y[slot] = lo.y, out.max_y[slot] = hi.y;
  out.min_z[slot] = lo.z, out.max_z[slot] = hi.z;
  out.child[slot] = ref;
}

/// to_bvh4_layout's recursion: node `node`'s wide node, then its inner children's.
uint32_t write_recursive(const std::vector<BuildNode>& nodes, uint32_t node, std::vector<Bvh4Node>& out) {
  const auto index = uint32_t(out.size());
  out.emplace_back();
  const std::array<uint32_t, 4> kids = gather_children(nodes, node);
  Bvh4Node wide{};
  for (glm::length_t s = 0; s < 4; ++s) {
    const uint32_t k = kids[size_t(s)];
    if (k == no_child) {
      set_slot(wide, s, nullptr, BVH4_EMPTY);
    } else if (nodes[k].leaf()) {
      set_slot(wide, s, &nodes[k].bounds, leaf_ref(nodes[k], 0));
    } else {
      set_slot(wide, s, &nodes[k].bounds, write_recursive(nodes, k, out));
    }
  }
  out[index] = wide;
  return index;
}

uint32_t depth_from(const std::vector<Bvh4Node>& nodes, uint32_t node) {
  uint32_t deepest = 0;
  for (glm::length_t s = 0; s < 4; ++s)
    if ((nodes[node].child[s] & BVH4_LEAF_BIT) == 0)
      deepest = std::max(deepest, depth_from(nodes, nodes[node].child[s]));
  return 1 + deepest;
}

} // namespace

std::vector<Bvh4Node> to_bvh4_layout(const Bvh& bvh) {
  std::vector<Bvh4Node> out;
  if (bvh.nodes.empty()) return out;
  write_recursive(bvh.nodes, 0, out);
  return out;
}

uint32_t bvh4_depth(const std::vector<Bvh4Node>& nodes, uint32_t root) {
  return nodes.empty() ? 0 : depth_from(nodes, root);
}

Bvh4LayoutWriter::Bvh4LayoutWriter(const Bvh& bvh, uint32_t block_shift)
    : bvh_(bvh), block_shift_(block_shift) {}

uint32_t Bvh4LayoutWriter::blocks() const {
  return uint32_t((size_ + (size_t(1) << block_shift_) - 1) >> block_shift_);
}

void Bvh4LayoutWriter::number() {
  const std::vector<BuildNode>& nodes = bvh_.nodes;
  size_ = 0;
  depth_ = 0;
  slots_.clear();
  if (nodes.empty()) return;
  wide_index_ = std::make_unique_for_overwrite<uint32_t[]>(nodes.size());
  // preorder with an explicit stack: a node's number when it is taken, its
  // inner children pushed last to first so that the first comes next
  // (to_bvh4_layout's recursion order); at most 3 entries per level
  slots_.reserve(nodes.size() + 4); // (about 4 slots per 4.5 build nodes)
  std::vector<std::pair<uint32_t, uint32_t>> stack{{0u, 1u}}; // build node, level
  while (!stack.empty()) {
    const auto [node, level] = stack.back();
    stack.pop_back();
    wide_index_[node] = uint32_t(size_++);
    depth_ = std::max(depth_, level);
    const std::array<uint32_t, 4> kids = gather_children(nodes, node);
    slots_.insert(slots_.end(), kids.begin(), kids.end());
    for (size_t s = 4; s-- > 0;)
      if (kids[s] != no_child && !nodes[kids[s]].leaf()) stack.emplace_back(kids[s], level + 1);
  }
}

void Bvh4LayoutWriter::write(uint32_t block, Bvh4Node* out, uint32_t node_offset,
                             uint32_t leaf_offset) const {
  const std::vector<BuildNode>& nodes = bvh_.nodes;
  const size_t begin = size_t(block) << block_shift_;
  const size_t end = std::min(size_, begin + (size_t(1) << block_shift_));
  for (size_t w = begin; w < end; ++w) {
    Bvh4Node wide{};
    for (glm::length_t s = 0; s < 4; ++s) {
      const uint32_t k = slots_[4 * w + size_t(s)];
      if (k == no_child) {
        set_slot(wide, s, nullptr, BVH4_EMPTY);
      } else if (nodes[k].leaf()) {
        set_slot(wide, s, &nodes[k].bounds, leaf_ref(nodes[k], leaf_offset));
      } else {
        set_slot(wide, s, &nodes[k].bounds, wide_index_[k] + node_offset);
      }
    }
    out[w] = wide;
  }
}

} // namespace vkray::bvh
