// gpu_layout.h — converts a built BVH into the GPU node layout of
// shaders/shared/scene_layout.h (BvhNode: both children's bounds in the
// parent, after Aila and Laine 2009 and tinybvh's BVH_GPU).
#pragma once

#include <vector>

#include "bvh/build.h"
#include "shared/scene_layout.h"

namespace vkray::bvh {

/// One BvhNode per inner node of `bvh`, the root first. A tree whose root is
/// a leaf becomes one node with that leaf on the left and, on the right, a
/// placeholder leaf that no ray reaches (so traversal needs no special case). Leaf
/// indices refer to `bvh.order` positions: permute primitives into leaf order.
std::vector<BvhNode> to_gpu_layout(const Bvh& bvh);

/// Decoded child slot of a BvhNode (for the CPU reference and tests).
struct BvhChild {
  glm::vec3 min, max;
  uint32_t index; ///< inner node, or first primitive of a leaf
  uint32_t count; ///< 0 for an inner node
};
BvhChild left_child(const BvhNode& node);
BvhChild right_child(const BvhNode& node);

} // namespace vkray::bvh
