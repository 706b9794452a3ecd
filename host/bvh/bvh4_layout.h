// bvh4_layout.h — converts a built binary BVH into the renderer's 4-wide
// BLAS nodes (Bvh4Node, shaders/shared/scene_layout.h), straight from the
// build tree: each wide node takes its binary node's two children, then opens
// the inner child of largest surface area until it holds four (Wald, Benthin
// and Boulos, "Getting Rid of Packets", IRT 2008; Embree's BVH4 from BVH2).
// bench/README.md, "Wide BVH nodes for 8-wide SIMD", measured the layout.
#pragma once

#include <memory>
#include <vector>

#include "bvh/build.h"
#include "shared/scene_layout.h"

namespace vkray::bvh {

/// The wide nodes of `bvh`, root first, each node's subtree after it in
/// child order (preorder). A lone leaf root becomes a root with that leaf in
/// slot 0 and three empty slots. Leaf refs index `bvh.order` positions,
/// inner refs these nodes. Throws RuntimeError when a leaf holds more than
/// BVH4_COUNT_MASK primitives or a primitive index passes BVH4_FIRST_MASK.
/// Empty for an empty tree. The reference that Bvh4LayoutWriter matches.
std::vector<Bvh4Node> to_bvh4_layout(const Bvh& bvh);

/// to_bvh4_layout's nodes in pieces that threads can share (compile_scene's
/// BLAS build), as GpuLayoutWriter does for the binary layout: number() once
/// (one pass from the root down that picks every wide node's children and
/// numbers the nodes), then write(block) for each block of wide nodes, in
/// any order and on any thread. The output is to_bvh4_layout's byte for
/// byte, its refs offset as a BLAS in a scene's arrays (inner nodes by
/// node_offset, leaves by leaf_offset).
class Bvh4LayoutWriter {
public:
  /// `block_shift`: a block holds 2^block_shift wide nodes.
  explicit Bvh4LayoutWriter(const Bvh& bvh, uint32_t block_shift = 13);
  /// Picks the children and numbers the wide nodes; size() and depth() after it.
  void number();
  /// Wide nodes: 0 for an empty tree.
  size_t size() const { return size_; }
  /// Wide nodes on the longest root-to-leaf path (a leaf counting none).
  uint32_t depth() const { return depth_; }
  uint32_t blocks() const;
  /// Writes the block's wide nodes to out[their index]; number() first.
  /// Throws RuntimeError as to_bvh4_layout does.
  void write(uint32_t block, Bvh4Node* out, uint32_t node_offset, uint32_t leaf_offset) const;

private:
  const Bvh& bvh_;
  uint32_t block_shift_;
  size_t size_ = 0;
  uint32_t depth_ = 0;
  std::vector<uint32_t> slots_;           ///< per wide node, its 4 children's build nodes (none: empty)
  std::unique_ptr<uint32_t[]> wide_index_; ///< per build node taken as a wide node, its index
};

/// Wide nodes on the longest root-to-leaf path of `nodes` from `root`.
uint32_t bvh4_depth(const std::vector<Bvh4Node>& nodes, uint32_t root = 0);

} // namespace vkray::bvh
