// gpu_layout.cpp — see gpu_layout.h.
#include "bvh/gpu_layout.h"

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

BvhChild left_child(const BvhNode& node) {
  return {node.left_min, node.left_max, node.left_index, node.left_count};
}
BvhChild right_child(const BvhNode& node) {
  return {node.right_min, node.right_max, node.right_index, node.right_count};
}

} // namespace vkray::bvh
