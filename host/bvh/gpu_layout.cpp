// gpu_layout.cpp — see gpu_layout.h.
#include "bvh/gpu_layout.h"

#include <algorithm>
#include <limits>

#include "core/huge_pages.h"

namespace vkray::bvh {

namespace {

void set_child(vec3& min, uint& index, vec3& max, uint& count, const BuildNode& child,
               uint32_t gpu_index) {
  min = child.bounds.min;
  index = child.leaf() ? child.first : gpu_index;
  max = child.bounds.max;
  count = child.count;
}

} // namespace

std::vector<BvhNode> to_gpu_layout(const Bvh& bvh) {
  std::vector<BvhNode> out;
  if (bvh.nodes.empty()) return out;
  const BuildNode& root = bvh.nodes[0];
  if (root.leaf()) {
    // the leaf on the left; on the right a one-primitive leaf whose box is a
    // point at FLT_MAX: every ray with t_max <= 1e30 misses it
    BvhNode node;
    set_child(node.left_min, node.left_index, node.left_max, node.left_count, root, 0);
    BuildNode placeholder;
    placeholder.bounds.min = placeholder.bounds.max = glm::vec3(std::numeric_limits<float>::max());
    placeholder.first = root.first;
    placeholder.count = 1;
    set_child(node.right_min, node.right_index, node.right_max, node.right_count, placeholder, 0);
    out.push_back(node);
    return out;
  }
  // GPU index of each inner build node, in build order (the root is 0)
  std::vector<uint32_t> gpu_index(bvh.nodes.size(), 0);
  uint32_t next = 0;
  for (size_t i = 0; i < bvh.nodes.size(); ++i)
    if (!bvh.nodes[i].leaf()) gpu_index[i] = next++;
  reserve_huge(out, next); // a large tree's nodes in huge pages (core/huge_pages.h)
  out.resize(next);
  for (size_t i = 0; i < bvh.nodes.size(); ++i) {
    const BuildNode& n = bvh.nodes[i];
    if (n.leaf()) continue;
    BvhNode& g = out[gpu_index[i]];
    const BuildNode& l = bvh.nodes[n.first];
    const BuildNode& r = bvh.nodes[n.first + 1];
    set_child(g.left_min, g.left_index, g.left_max, g.left_count, l, gpu_index[n.first]);
    set_child(g.right_min, g.right_index, g.right_max, g.right_count, r, gpu_index[n.first + 1]);
  }
  return out;
}

GpuLayoutWriter::GpuLayoutWriter(const Bvh& bvh, float traversal_cost, uint32_t block_shift)
    : bvh_(bvh), traversal_cost_(traversal_cost), block_shift_(block_shift) {
  // a full binary tree: n nodes, (n - 1) / 2 of them inner
  if (!bvh.nodes.empty()) size_ = bvh.nodes[0].leaf() ? 1 : (bvh.nodes.size() - 1) / 2;
}

uint32_t GpuLayoutWriter::blocks() const {
  return uint32_t((bvh_.nodes.size() + (size_t(1) << block_shift_) - 1) >> block_shift_);
}

void GpuLayoutWriter::number() {
  const std::vector<BuildNode>& nodes = bvh_.nodes;
  sah_cost_ = 0;
  leaf_sizes_.clear();
  if (nodes.empty()) return;
  gpu_index_ = std::make_unique_for_overwrite<uint32_t[]>(nodes.size());
  // sah_cost's and leaf_size_histogram's arithmetic, node by node in order
  const double root_area = nodes[0].bounds.area();
  const bool flat = root_area <= 0;
  double cost = 0;
  uint32_t next = 0;
  for (size_t i = 0; i < nodes.size(); ++i) {
    const BuildNode& n = nodes[i];
    gpu_index_[i] = next;
    if (n.leaf()) {
      if (leaf_sizes_.size() <= n.count) leaf_sizes_.resize(n.count + 1, 0);
      ++leaf_sizes_[n.count];
    } else {
      ++next;
    }
    if (!flat) {
      double weight = n.bounds.area() / root_area;
      cost += weight * (n.leaf() ? double(n.count) : double(traversal_cost_));
    }
  }
  sah_cost_ = flat ? double(nodes[0].count) : cost;
}

void GpuLayoutWriter::write(uint32_t block, BvhNode* out, uint32_t node_offset,
                            uint32_t leaf_offset) const {
  const std::vector<BuildNode>& nodes = bvh_.nodes;
  auto child = [&](vec3& min, uint& index, vec3& max, uint& count, const BuildNode& c, size_t at) {
    min = c.bounds.min;
    index = c.leaf() ? c.first + leaf_offset : gpu_index_[at] + node_offset;
    max = c.bounds.max;
    count = c.count;
  };
  if (nodes[0].leaf()) { // to_gpu_layout's lone leaf and placeholder, offset
    BvhNode node = to_gpu_layout(bvh_)[0];
    node.left_index += leaf_offset;
    node.right_index += leaf_offset;
    out[0] = node;
    return;
  }
  const size_t begin = size_t(block) << block_shift_;
  const size_t end = std::min(nodes.size(), begin + (size_t(1) << block_shift_));
  for (size_t i = begin; i < end; ++i) {
    const BuildNode& n = nodes[i];
    if (n.leaf()) continue;
    BvhNode& g = out[gpu_index_[i]];
    child(g.left_min, g.left_index, g.left_max, g.left_count, nodes[n.first], n.first);
    child(g.right_min, g.right_index, g.right_max, g.right_count, nodes[n.first + 1], n.first + 1);
  }
}

BvhChild left_child(const BvhNode& node) {
  return {node.left_min, node.left_max, node.left_index, node.left_count};
}
BvhChild right_child(const BvhNode& node) {
  return {node.right_min, node.right_max, node.right_index, node.right_count};
}

} // namespace vkray::bvh
