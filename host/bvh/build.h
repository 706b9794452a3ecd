// build.h — a binned SAH BVH builder over bounding boxes and centroids only.
//
// Wald, "On fast Construction of SAH-based Bounding Volume Hierarchies",
// IEEE Symposium on Interactive Ray Tracing 2007: at each node, centroids are
// binned along each axis and the split of least surface area heuristic cost
// (Goldsmith and Salmon 1987; MacDonald and Booth 1990) is taken. Large
// subtrees are built on separate threads.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "bvh/bounds.h"

namespace vkray::bvh {

/// Builder settings; costs are relative to one primitive intersection.
struct BuildOptions {
  uint32_t max_leaf_size = 4;  ///< a leaf never holds more primitives
  uint32_t bins = 16;          ///< SAH bins per axis
  float traversal_cost = 1.0f; ///< cost of visiting an inner node
  uint32_t threads = 0;        ///< 0: every hardware thread
};

/// A node of the built tree. Inner nodes have `count` 0 and children at
/// `first` and `first + 1`; leaves hold primitives order[first .. first + count).
struct BuildNode {
  Bounds3 bounds;
  uint32_t first = 0;
  uint32_t count = 0;
  bool leaf() const { return count > 0; }
};

/// The tree: nodes[0] is the root; `order` lists primitive indices in leaf order.
struct Bvh {
  std::vector<BuildNode> nodes;
  std::vector<uint32_t> order;
  uint32_t depth = 0; ///< levels, a lone leaf root counting 1
};

/// Builds a BVH over primitives with the given bounds. An empty input gives an
/// empty tree (no nodes).
Bvh build_bvh(const std::vector<Bounds3>& primitive_bounds, const BuildOptions& options = {});

/// The same tree as build_bvh over the triangles' boxes (each the Bounds3
/// grown by its three positions), which it computes on the builder's threads
/// straight into its working copy instead of taking them in a list. Every
/// index must be below positions.size().
Bvh build_triangle_bvh(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                       const BuildOptions& options = {});

/// The tree's SAH cost: sum over nodes of area / root area times
/// traversal_cost (inner) or primitive count (leaves).
double sah_cost(const Bvh& bvh, float traversal_cost = 1.0f);

/// How many leaves hold 1, 2, ... primitives (index = size).
std::vector<uint32_t> leaf_size_histogram(const Bvh& bvh);

} // namespace vkray::bvh
