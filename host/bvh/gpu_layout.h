// gpu_layout.h — converts a built BVH into the GPU node layout of
// shaders/shared/scene_layout.h (BvhNode: both children's bounds in the
// parent, after Aila and Laine 2009 and tinybvh's BVH_GPU).
#pragma once

#include <memory>
#include <vector>

#include "bvh/build.h"
#include "shared/scene_layout.h"

namespace vkray::bvh {

/// One BvhNode per inner node of `bvh`, the root first. A tree whose root is
/// a leaf becomes one node with that leaf on the left and, on the right, a
/// placeholder leaf that no ray reaches (so traversal needs no special case). Leaf
/// indices refer to `bvh.order` positions: permute primitives into leaf order.
std::vector<BvhNode> to_gpu_layout(const Bvh& bvh);

/// to_gpu_layout's nodes, and the statistics of bench/README.md's BLAS rows,
/// in pieces that threads can share (compile_scene's BLAS build): number()
/// once, one pass over the nodes in order that gives each inner node its GPU
/// index (the count of inner nodes before it, as to_gpu_layout numbers them)
/// and sums sah_cost and leaf_size_histogram on the way (same operations, same
/// order: the same bits); then write(block) for each block of nodes, in any
/// order and on any thread, each into BvhNodes of its own. The output is
/// to_gpu_layout's byte for byte, its indices offset as a BLAS in a scene's
/// arrays (inner nodes by node_offset, leaves by leaf_offset).
class GpuLayoutWriter {
public:
  /// `block_shift`: a block holds 2^block_shift build nodes.
  explicit GpuLayoutWriter(const Bvh& bvh, float traversal_cost = 1.0f, uint32_t block_shift = 15);
  /// BvhNodes written: every inner node, or 1 for a lone leaf root, 0 if empty.
  size_t size() const { return size_; }
  uint32_t blocks() const;
  void number();
  /// Writes the block's inner nodes to out[their GPU index]; number() first.
  void write(uint32_t block, BvhNode* out, uint32_t node_offset, uint32_t leaf_offset) const;
  double sah_cost() const { return sah_cost_; }
  const std::vector<uint32_t>& leaf_sizes() const { return leaf_sizes_; }

private:
  const Bvh& bvh_;
  float traversal_cost_;
  uint32_t block_shift_;
  size_t size_ = 0;
  std::unique_ptr<uint32_t[]> gpu_index_; ///< per build node, inner nodes' GPU index
  double sah_cost_ = 0;
  std::vector<uint32_t> leaf_sizes_;
};

/// Decoded child slot of a BvhNode (for the CPU reference and tests).
struct BvhChild {
  glm::vec3 min, max;
  uint32_t index; ///< inner node, or first primitive of a leaf
  uint32_t count; ///< 0 for an inner node
};
BvhChild left_child(const BvhNode& node);
BvhChild right_child(const BvhNode& node);

} // namespace vkray::bvh
