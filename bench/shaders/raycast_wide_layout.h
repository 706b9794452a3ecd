// raycast_wide_layout.h — the wide BVH nodes of the wide-traversal benchmark
// (bench/shaders/raycast_wide.comp, built by bench/wide_bvh.cpp), read as
// GLSL and as C++ like the headers of shaders/shared/.
//
// Three formats, each collapsed from the scene's binary BLAS (BvhNode):
//   Bvh4Node  4 children, boxes as floats in SoA order: 7 texels a node
//   Bvh4QuantizedNode  the same with byte boxes as Bvh8Node's: 4 texels
//   Bvh8Node  8 children, boxes quantized to 8 bits against the node's origin
//             and power-of-two scales (Ylitie, Karras and Laine, "Efficient
//             incoherent ray traversal on GPUs through compressed wide BVHs",
//             HPG 2017): 5 texels a node
//
// The kernel binds the scene's storage buffers at 0 .. BINDING_COUNT - 1
// (gpu::GpuScene::bindings()), then its own three texel buffers, then the ray
// and result buffers of raycast_layout.h.
#ifndef VKRAY_BENCH_RAYCAST_WIDE_LAYOUT_H
#define VKRAY_BENCH_RAYCAST_WIDE_LAYOUT_H

#include "shared/scene_layout.h"

VKRAY_BEGIN_NAMESPACE

/// The wide nodes (Bvh4Node[] or Bvh8Node[]), as R32G32B32A32_UINT texels.
VKRAY_CONST uint BINDING_WIDE_NODE_TEXELS = BINDING_COUNT;
/// The triangles in the wide tree's leaf order (TriangleData[], 3 texels each).
VKRAY_CONST uint BINDING_WIDE_TRIANGLE_TEXELS = BINDING_COUNT + 1u;
/// The scene's TLAS (BvhNode[], 4 texels a node), whose root the kernel
/// visits as the binary traversal does before it enters the mesh.
VKRAY_CONST uint BINDING_WIDE_TLAS_TEXELS = BINDING_COUNT + 2u;
VKRAY_CONST uint WIDE_TEXEL_BINDING_COUNT = 3u;
/// BenchRay[] and BenchResult[] (raycast_layout.h).
VKRAY_CONST uint BINDING_WIDE_RAYS = BINDING_COUNT + 3u;
VKRAY_CONST uint BINDING_WIDE_RESULTS = BINDING_COUNT + 4u;
/// The kernel's storage buffers: the scene's and these two.
VKRAY_CONST uint WIDE_BUFFER_COUNT = BINDING_COUNT + 2u;

/// Specialization constants: the node format (4: Bvh4Node, 8: Bvh8Node), the
/// query (0 closest hit, 1 any hit), the stack's entries, and whether a
/// BVH4 stack entry keeps its entry distance (1: a popped child farther than
/// the nearest hit so far is dropped without loading it).
VKRAY_CONST uint SPEC_WIDE_WIDTH = 40u;
VKRAY_CONST uint SPEC_WIDE_ANY_HIT = 41u;
VKRAY_CONST uint SPEC_WIDE_STACK_SIZE = 42u;
VKRAY_CONST uint SPEC_WIDE_STACK_DISTANCES = 43u;
/// 1: the BVH4's boxes are quantized (Bvh4QuantizedNode) instead of floats.
VKRAY_CONST uint SPEC_WIDE_QUANTIZED = 44u;
/// 1: the kernel counts its work instead of naming the instance:
/// BenchResult.instance = nodes loaded (the TLAS root included) | triangles
/// tested << 16. Timed runs use 0.
VKRAY_CONST uint SPEC_WIDE_COUNT = 45u;
/// 1: a BVH4 node's hit leaves are intersected at once, nearest first (as
/// the binary traversal does), instead of going through the stack.
VKRAY_CONST uint SPEC_WIDE_INLINE_LEAVES = 46u;

// ---- Bvh4Node ----------------------------------------------------------------

/// Bvh4Node.child[i]: an inner node's index, or with WIDE_LEAF_BIT a leaf of
/// (ref >> WIDE_COUNT_SHIFT) & WIDE_COUNT_MASK triangles from ref & WIDE_FIRST_MASK.
VKRAY_CONST uint WIDE_LEAF_BIT = 0x80000000u;
VKRAY_CONST uint WIDE_COUNT_SHIFT = 27u;
VKRAY_CONST uint WIDE_COUNT_MASK = 15u;
VKRAY_CONST uint WIDE_FIRST_MASK = 0x07ffffffu;

/// Bvh4Node itself (7 texels) is the renderer's, shaders/shared/scene_layout.h;
/// the benchmark's collapse encodes its refs with the WIDE_* constants above
/// (a 4-bit count), the renderer's with BVH4_*.

/// A Bvh4Node with its boxes quantized to bytes as Bvh8Node's are (origin,
/// power-of-two scales, rounded outwards): child i's box on axis a is
/// [origin_a + lo_a[i] * 2^e_a, origin_a + hi_a[i] * 2^e_a]. An empty slot
/// (child WIDE_LEAF_BIT: no triangle) is masked by the kernel. 4 texels
/// where Bvh4Node takes 7.
struct Bvh4QuantizedNode {
  vec3 origin;
  uint exponents;  ///< biased exponents of the x, y, z scales (bytes 0..2)
  uint lo_x;       ///< byte i: child i's quantized lower x
  uint hi_x;
  uint lo_y;
  uint hi_y;
  uint lo_z;
  uint hi_z;
  uint unused0;
  uint unused1;
  uint child[4];   ///< as Bvh4Node.child
};
VKRAY_CONST uint BVH4_QUANTIZED_NODE_TEXELS = 4u;

#ifdef __cplusplus
static_assert(sizeof(Bvh4QuantizedNode) == 16 * BVH4_QUANTIZED_NODE_TEXELS &&
              alignof(Bvh4QuantizedNode) == 4);
static_assert(offsetof(Bvh4QuantizedNode, origin) == 0);
static_assert(offsetof(Bvh4QuantizedNode, exponents) == 12);
static_assert(offsetof(Bvh4QuantizedNode, lo_x) == 16);
static_assert(offsetof(Bvh4QuantizedNode, hi_x) == 20);
static_assert(offsetof(Bvh4QuantizedNode, lo_y) == 24);
static_assert(offsetof(Bvh4QuantizedNode, hi_y) == 28);
static_assert(offsetof(Bvh4QuantizedNode, lo_z) == 32);
static_assert(offsetof(Bvh4QuantizedNode, hi_z) == 36);
static_assert(offsetof(Bvh4QuantizedNode, unused0) == 40);
static_assert(offsetof(Bvh4QuantizedNode, unused1) == 44);
static_assert(offsetof(Bvh4QuantizedNode, child) == 48);
#endif

// ---- Bvh8Node (compressed) ------------------------------------------------------

/// Eight child boxes quantized to bytes: child i's box on axis a is
/// [origin_a + lo_a[i] * 2^e_a, origin_a + hi_a[i] * 2^e_a], rounded outwards
/// on the host so that the decoded box (one exact product and one rounded
/// addition, the same on both sides) holds the child's real box. Inner
/// children are nodes child_base + their rank among the inner slots (imask);
/// a leaf child's meta byte is count << 5 | offset: triangles [triangle_base +
/// offset, + count) of the wide tree's triangle order. Meta 0 and no imask
/// bit: an empty slot. Slots are assigned so that a ray in octant o visits
/// them well in the order slot ^ o (Ylitie et al., section 3.2). 5 texels.
struct Bvh8Node {
  vec3 origin;
  uint exponents_imask; ///< biased exponents of the x, y, z scales (bytes 0..2), imask (byte 3)
  uint child_base;
  uint triangle_base;
  uint meta_lo;         ///< meta bytes of slots 0..3
  uint meta_hi;         ///< slots 4..7
  uint lo_x[2];         ///< byte i of the pair: slot i's quantized lower x
  uint lo_y[2];
  uint lo_z[2];
  uint hi_x[2];
  uint hi_y[2];
  uint hi_z[2];
};
VKRAY_CONST uint BVH8_NODE_TEXELS = 5u;
VKRAY_CONST uint WIDE_META_COUNT_SHIFT = 5u;
VKRAY_CONST uint WIDE_META_OFFSET_MASK = 31u;

#ifdef __cplusplus
static_assert(sizeof(Bvh8Node) == 16 * BVH8_NODE_TEXELS && alignof(Bvh8Node) == 4);
static_assert(offsetof(Bvh8Node, origin) == 0);
static_assert(offsetof(Bvh8Node, exponents_imask) == 12);
static_assert(offsetof(Bvh8Node, child_base) == 16);
static_assert(offsetof(Bvh8Node, triangle_base) == 20);
static_assert(offsetof(Bvh8Node, meta_lo) == 24);
static_assert(offsetof(Bvh8Node, meta_hi) == 28);
static_assert(offsetof(Bvh8Node, lo_x) == 32);
static_assert(offsetof(Bvh8Node, lo_y) == 40);
static_assert(offsetof(Bvh8Node, lo_z) == 48);
static_assert(offsetof(Bvh8Node, hi_x) == 56);
static_assert(offsetof(Bvh8Node, hi_y) == 64);
static_assert(offsetof(Bvh8Node, hi_z) == 72);
#endif

VKRAY_END_NAMESPACE

#endif
