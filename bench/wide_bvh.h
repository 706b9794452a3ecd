// wide_bvh.h — wide BVHs collapsed from a mesh's binary BLAS (the BvhNode
// tree compile_scene builds), for the wide-traversal benchmark kernel
// (bench/shaders/raycast_wide.comp; formats in shaders/raycast_wide_layout.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/scene_buffers.h"
#include "shaders/raycast_wide_layout.h"

namespace vkray::bench {

/// A 4-wide tree: node 0 is the root; leaves index SceneBuffers::triangles.
struct Bvh4 {
  std::vector<Bvh4Node> nodes;
  uint32_t depth = 0; ///< nodes on the longest root-to-leaf path
};

/// A Bvh4 with quantized boxes: node i is Bvh4::nodes[i]'s.
std::vector<Bvh4QuantizedNode> quantize_bvh4(const Bvh4& tree);
/// "" when every decoded box of `quantized` holds `tree`'s float box, else what is wrong.
std::string check_bvh4_quantized(const std::vector<Bvh4QuantizedNode>& quantized, const Bvh4& tree);

/// An 8-wide compressed tree: node 0 is the root; leaves index `triangles`,
/// which holds the mesh's triangles reordered so that each node's leaf
/// triangles are contiguous; order[i] is triangles[i]'s index in
/// SceneBuffers::triangles.
struct Bvh8 {
  std::vector<Bvh8Node> nodes;
  std::vector<TriangleData> triangles;
  std::vector<uint32_t> order;
  uint32_t depth = 0;
};

/// The binary BLAS (BvhNode, bvh::to_gpu_layout; root 0) that the renderer
/// built before its BLAS went 4-wide, of the scene's one mesh: the same
/// builder and options as compile_scene, so its leaves index compile_scene's
/// SceneBuffers::triangles (the leaf order is the build's either way).
std::vector<BvhNode> binary_blas(const Scene& scene);

/// Collapses the binary tree rooted at blas[root] into 4-wide nodes: each
/// wide node takes its binary node's two children, then repeatedly opens the
/// inner child of largest surface area until it holds four (Wald, Benthin
/// and Boulos, "Getting Rid of Packets", IRT 2008; Embree's BVH4 from BVH2).
/// Throws RuntimeError when a leaf holds more than WIDE_COUNT_MASK triangles
/// or a triangle index passes WIDE_FIRST_MASK.
Bvh4 collapse_bvh4(const std::vector<BvhNode>& blas, uint32_t root);

/// The same collapse to eight children, quantized as in Ylitie, Karras and
/// Laine (HPG 2017): boxes in bytes against the node's origin and per-axis
/// power-of-two scales, rounded outwards; inner children contiguous; slots
/// assigned greedily by the octant cost of their centroids. The triangles
/// of `scene_triangles` are copied into the tree's leaf order. Throws
/// RuntimeError when a leaf holds more than 7 triangles.
Bvh8 collapse_bvh8(const std::vector<BvhNode>& blas, uint32_t root,
                   const std::vector<TriangleData>& scene_triangles);

/// Checks a tree's invariants against the binary one it came from: every
/// triangle of the binary tree's leaves in exactly one wide leaf, every child
/// box (decoded, for Bvh8) holding the boxes of its subtree's triangles.
/// Returns "" or what is wrong.
std::string check_bvh4(const Bvh4& tree, const std::vector<BvhNode>& blas, uint32_t root,
                       const std::vector<TriangleData>& triangles);
std::string check_bvh8(const Bvh8& tree, const std::vector<BvhNode>& blas, uint32_t root);

/// Child box i of a Bvh8Node, decoded as the kernel decodes it.
void bvh8_child_box(const Bvh8Node& node, uint32_t slot, glm::vec3& lo, glm::vec3& hi);

} // namespace vkray::bench
