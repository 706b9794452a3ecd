// raycast_wide.comp — the wide-BVH ray-casting benchmark kernel: one ray a
// lane at a time, read from BenchRay[] and answered in BenchResult[] as
// bench/shaders/raycast.comp does, but through a wide BLAS collapsed from
// the binary one (bench/wide_bvh.cpp, shaders/raycast_wide_layout.h):
//   SPEC_WIDE_WIDTH 4: Bvh4Node, four float boxes tested at once by vector
//     operations, the children hit pushed far to near (a stack of refs);
//   SPEC_WIDE_QUANTIZED 1: the same over Bvh4QuantizedNode (byte boxes, 4 texels);
//   SPEC_WIDE_WIDTH 8: Bvh8Node, eight byte-quantized boxes against the
//     node's origin and scales, traversed as Ylitie, Karras and Laine (HPG
//     2017, algorithm 1): a stack of node groups (the inner children hit, as
//     bits in the ray octant's order), a node's hit leaves tested at once.
//   SPEC_WIDE_STACK_DISTANCES, SPEC_WIDE_INLINE_LEAVES: BVH4 variants;
//   SPEC_WIDE_COUNT: counts the nodes and triangles each ray takes.
// The benchmark scenes are one mesh instance: the ray tests the TLAS root
// (a lone leaf) and is moved into the instance's object space once, as
// lib/scene_intersect.glsl does when it enters a BLAS. Triangles go through the same
// intersect_triangle (lib/intersect.glsl), boxes through the same slab test
// and exit widening as lib/bvh.glsl.
#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_samplerless_texture_functions : require
#extension GL_EXT_buffer_reference_uvec2 : require
#extension GL_KHR_shader_subgroup_ballot : require // lib/work_runs.glsl

#include "raycast_layout.h"
#include "raycast_wide_layout.h"
#include "shared/scene_layout.h"

#include "lib/bvh.glsl"
#include "lib/intersect.glsl"
#include "lib/scene_bindings.glsl"
#include "lib/transform.glsl"
#include "lib/work_runs.glsl"

layout(constant_id = SPEC_WIDE_WIDTH) const uint wide_width = 4u;
layout(constant_id = SPEC_WIDE_ANY_HIT) const uint any_hit = 0u;
layout(constant_id = SPEC_WIDE_STACK_SIZE) const uint wide_stack_size = 64u;
layout(constant_id = SPEC_WIDE_STACK_DISTANCES) const uint stack_distances = 0u;
layout(constant_id = SPEC_WIDE_QUANTIZED) const uint quantized = 0u;
layout(constant_id = SPEC_WIDE_COUNT) const uint count_work = 0u;
layout(constant_id = SPEC_WIDE_INLINE_LEAVES) const uint inline_leaves = 0u;

// work done by the lane's ray (SPEC_WIDE_COUNT), reset for each ray
uint nodes_loaded = 0u, triangles_tested = 0u;

layout(local_size_x = BENCH_GROUP_SIZE, local_size_y = 1, local_size_z = 1) in;

layout(set = 0, binding = BINDING_WIDE_NODE_TEXELS) uniform utextureBuffer wide_nodes;
layout(set = 0, binding = BINDING_WIDE_TRIANGLE_TEXELS) uniform utextureBuffer wide_triangles;
layout(set = 0, binding = BINDING_WIDE_TLAS_TEXELS) uniform utextureBuffer wide_tlas;
layout(std430, set = 0, binding = BINDING_WIDE_RAYS) readonly buffer WideRays {
  BenchRay bench_rays[];
};
layout(std430, set = 0, binding = BINDING_WIDE_RESULTS) writeonly buffer WideResults {
  BenchResult bench_results[];
};

#define INFINITY uintBitsToFloat(0x7f800000u)

/// Triangles [first, first + count) against the local ray; hit.t shrinks.
bool intersect_leaf(uint first, uint count, Ray ray, float t_min, float scale, inout Hit hit) {
  bool found = false;
  for (uint k = first; k < first + count; ++k) {
    if (count_work != 0u) ++triangles_tested;
    int i = int(3u * k);
    vec3 v0 = uintBitsToFloat(texelFetch(wide_triangles, i).xyz);
    vec3 v1 = uintBitsToFloat(texelFetch(wide_triangles, i + 1).xyz);
    vec3 v2 = uintBitsToFloat(texelFetch(wide_triangles, i + 2).xyz);
    float t;
    if (intersect_triangle(ray, v0, v1, v2, t_min * scale, hit.t * scale, t)) {
      hit.t = t / scale;
      hit.primitive = k;
      found = true;
      if (any_hit != 0u) return true;
    }
  }
  return found;
}

// slab_test4 and sort_pair: lib/bvh.glsl's, the renderer's

/// The decoded planes of a quantized node: its origin and power-of-two scales.
/// Bytes 0..3 of `w` as floats.
vec4 unpack_bytes(uint w) { return vec4((uvec4(w) >> uvec4(0u, 8u, 16u, 24u)) & 0xffu); }

/// Decoded planes origin + q * scale (the product exact: one rounding).
vec4 decode(uint w, float origin, float scale) { return fma(unpack_bytes(w), vec4(scale), vec4(origin)); }

// ---- BVH4 ----

/// A child of a BVH4 node, hit at d: a leaf is intersected now and its d
/// set to +inf (no longer to visit). True when it found a hit.
bool leaf_child(inout float d, uint ref, Ray ray, float t_min, float scale, inout Hit hit) {
  if (d == INFINITY || (ref & WIDE_LEAF_BIT) == 0u) return false;
  d = INFINITY;
  return intersect_leaf(ref & WIDE_FIRST_MASK, (ref >> WIDE_COUNT_SHIFT) & WIDE_COUNT_MASK, ray,
                        t_min, scale, hit);
}

bool traverse_bvh4(Ray ray, float t_min, float scale, inout Hit hit) {
  uint stack[wide_stack_size];
  float stack_t[stack_distances != 0u ? wide_stack_size : 1u];
  uint sp = 0u;
  bool found = false;
  vec3 inv_d = 1.0 / ray.direction;
  uint ref = 0u; // the root
  while (true) {
    if ((ref & WIDE_LEAF_BIT) == 0u) {
      if (count_work != 0u) ++nodes_loaded;
      vec4 d;
      uvec4 child;
      if (quantized != 0u) {
        // Bvh4QuantizedNode: origin and scales, byte planes, children
        int k = int(BVH4_QUANTIZED_NODE_TEXELS * ref);
        uvec4 a = texelFetch(wide_nodes, k);
        uvec4 q0 = texelFetch(wide_nodes, k + 1);
        uvec4 q1 = texelFetch(wide_nodes, k + 2);
        child = texelFetch(wide_nodes, k + 3);
        vec3 origin = uintBitsToFloat(a.xyz);
        vec3 s = uintBitsToFloat(((uvec3(a.w) >> uvec3(0u, 8u, 16u)) & 0xffu) << 23);
        d = slab_test4(decode(q0.x, origin.x, s.x), decode(q0.y, origin.x, s.x),
                       decode(q0.z, origin.y, s.y), decode(q0.w, origin.y, s.y),
                       decode(q1.x, origin.z, s.z), decode(q1.y, origin.z, s.z), ray.origin,
                       inv_d, t_min * scale, hit.t * scale);
        d = mix(d, vec4(INFINITY), equal(child, uvec4(WIDE_LEAF_BIT))); // empty slots
      } else {
        int k = int(BVH4_NODE_TEXELS * ref);
        d = slab_test4(uintBitsToFloat(texelFetch(wide_nodes, k)),
                       uintBitsToFloat(texelFetch(wide_nodes, k + 1)),
                       uintBitsToFloat(texelFetch(wide_nodes, k + 2)),
                       uintBitsToFloat(texelFetch(wide_nodes, k + 3)),
                       uintBitsToFloat(texelFetch(wide_nodes, k + 4)),
                       uintBitsToFloat(texelFetch(wide_nodes, k + 5)), ray.origin, inv_d,
                       t_min * scale, hit.t * scale);
        child = texelFetch(wide_nodes, k + 6);
      }
      // nearest first: a sorting network of four
      float d0 = d.x, d1 = d.y, d2 = d.z, d3 = d.w;
      uint r0 = child.x, r1 = child.y, r2 = child.z, r3 = child.w;
      sort_pair(d0, r0, d1, r1);
      sort_pair(d2, r2, d3, r3);
      sort_pair(d0, r0, d2, r2);
      sort_pair(d1, r1, d3, r3);
      sort_pair(d1, r1, d2, r2);
      if (inline_leaves != 0u) {
        // the leaves hit, nearest first, at once; then the inner children
        // still nearer than the nearest hit go on the stack, the nearest on top
        if (leaf_child(d0, r0, ray, t_min, scale, hit)) {
          found = true;
          if (any_hit != 0u) return true;
        }
        if (leaf_child(d1, r1, ray, t_min, scale, hit)) {
          found = true;
          if (any_hit != 0u) return true;
        }
        if (leaf_child(d2, r2, ray, t_min, scale, hit)) {
          found = true;
          if (any_hit != 0u) return true;
        }
        if (leaf_child(d3, r3, ray, t_min, scale, hit)) {
          found = true;
          if (any_hit != 0u) return true;
        }
        float limit = hit.t * scale;
        if (d3 <= limit) stack[sp++] = r3;
        if (d2 <= limit) stack[sp++] = r2;
        if (d1 <= limit) stack[sp++] = r1;
        if (d0 <= limit) stack[sp++] = r0;
      } else if (stack_distances != 0u) {
        if (d3 < INFINITY) stack_t[sp] = d3, stack[sp++] = r3;
        if (d2 < INFINITY) stack_t[sp] = d2, stack[sp++] = r2;
        if (d1 < INFINITY) stack_t[sp] = d1, stack[sp++] = r1;
      } else {
        if (d3 < INFINITY) stack[sp++] = r3;
        if (d2 < INFINITY) stack[sp++] = r2;
        if (d1 < INFINITY) stack[sp++] = r1;
      }
      if (inline_leaves == 0u && d0 < INFINITY) {
        ref = r0;
        continue;
      }
    } else {
      uint count = (ref >> WIDE_COUNT_SHIFT) & WIDE_COUNT_MASK;
      if (intersect_leaf(ref & WIDE_FIRST_MASK, count, ray, t_min, scale, hit)) {
        found = true;
        if (any_hit != 0u) return true;
      }
    }
    if (stack_distances != 0u && any_hit == 0u) {
      // entries entered beyond the nearest hit so far: dropped unloaded
      while (sp > 0u && stack_t[sp - 1u] > hit.t * scale) --sp;
    }
    if (sp == 0u) return found;
    ref = stack[--sp];
  }
  return found;
}

// ---- BVH8 (compressed) ----

/// The meta byte's triangle count per slot (0 for an inner or empty slot).
uvec4 leaf_counts(uint meta) { return (uvec4(meta) >> uvec4(5u, 13u, 21u, 29u)) & 7u; }

bool traverse_bvh8(Ray ray, float t_min, float scale, inout Hit hit) {
  uvec2 stack[wide_stack_size];
  uint sp = 0u;
  bool found = false;
  vec3 inv_d = 1.0 / ray.direction;
  // the octant: bit a set where the direction is negative on axis a
  uint octant = (ray.direction.x < 0.0 ? 1u : 0u) | (ray.direction.y < 0.0 ? 2u : 0u) |
                (ray.direction.z < 0.0 ? 4u : 0u);
  uvec2 group = uvec2(0u); // x: first inner child, y: hits (bits 0..7, slot ^ octant) | imask << 8
  uint node = 0u;
  while (true) {
    // the node: eight boxes, its hit leaves now, its hit inner children as a group
    if (count_work != 0u) ++nodes_loaded;
    int k = int(BVH8_NODE_TEXELS * node);
    uvec4 a = texelFetch(wide_nodes, k);
    uvec4 b = texelFetch(wide_nodes, k + 1);
    uvec4 q0 = texelFetch(wide_nodes, k + 2);
    uvec4 q1 = texelFetch(wide_nodes, k + 3);
    uvec4 q2 = texelFetch(wide_nodes, k + 4);
    vec3 origin = uintBitsToFloat(a.xyz);
    uint imask = a.w >> 24;
    vec3 s = uintBitsToFloat(((uvec3(a.w) >> uvec3(0u, 8u, 16u)) & 0xffu) << 23);
    float tn = t_min * scale, tf = hit.t * scale;
    vec4 d_lo = slab_test4(decode(q0.x, origin.x, s.x), decode(q1.z, origin.x, s.x),
                           decode(q0.z, origin.y, s.y), decode(q2.x, origin.y, s.y),
                           decode(q1.x, origin.z, s.z), decode(q2.z, origin.z, s.z), ray.origin,
                           inv_d, tn, tf);
    vec4 d_hi = slab_test4(decode(q0.y, origin.x, s.x), decode(q1.w, origin.x, s.x),
                           decode(q0.w, origin.y, s.y), decode(q2.y, origin.y, s.y),
                           decode(q1.y, origin.z, s.z), decode(q2.w, origin.z, s.z), ray.origin,
                           inv_d, tn, tf);
    uvec4 count_lo = leaf_counts(b.z), count_hi = leaf_counts(b.w);
    uvec4 offset_lo = (uvec4(b.z) >> uvec4(0u, 8u, 16u, 24u)) & 31u;
    uvec4 offset_hi = (uvec4(b.w) >> uvec4(0u, 8u, 16u, 24u)) & 31u;
    uint hits = 0u, triangles = 0u;
    for (uint i = 0u; i < 4u; ++i) {
      if (d_lo[i] < INFINITY) {
        if ((imask & (1u << i)) != 0u) hits |= 1u << (i ^ octant);
        else triangles |= ((1u << count_lo[i]) - 1u) << offset_lo[i];
      }
      if (d_hi[i] < INFINITY) {
        if ((imask & (16u << i)) != 0u) hits |= 1u << ((i + 4u) ^ octant);
        else triangles |= ((1u << count_hi[i]) - 1u) << offset_hi[i];
      }
    }
    // the leaves hit, in slot order
    while (triangles != 0u) {
      // a run of set bits: neighbouring leaves, one range of triangles
      uint first = uint(findLSB(triangles));
      uint rest = triangles >> first;
      uint run = rest == 0xffffffffu ? 32u : uint(findLSB(~rest));
      triangles = run == 32u ? 0u : triangles & ~(((1u << run) - 1u) << first);
      if (intersect_leaf(b.y + first, run, ray, t_min, scale, hit)) {
        found = true;
        if (any_hit != 0u) return true;
      }
    }
    // the parent's other children wait on the stack
    if ((group.y & 0xffu) != 0u) stack[sp++] = group;
    group = uvec2(b.x, hits | imask << 8);
    if ((group.y & 0xffu) == 0u) {
      if (sp == 0u) return found;
      group = stack[--sp];
    }
    // the next child of the group, in the octant's order
    uint bit = uint(findLSB(group.y & 0xffu));
    group.y &= ~(1u << bit);
    uint slot = bit ^ octant;
    node = group.x + uint(bitCount((group.y >> 8) & ((1u << slot) - 1u)));
  }
  return found;
}

/// Traces ray `index` and writes its result.
void trace_bench_ray(uint index) {
  nodes_loaded = 0u;
  triangles_tested = 0u;
  BenchRay r = bench_rays[index];
  Ray world;
  world.origin = r.origin;
  world.direction = r.direction;
  world.time = 0.0;

  Hit hit;
  hit.t = r.t_max;
  hit.instance = 0u;
  hit.primitive = 0u;
  // the TLAS root, as traverse_bvh visits it: its left child is the one
  // instance (bvh::to_gpu_layout's lone leaf root; the right a placeholder)
  uvec4 root_min = texelFetch(wide_tlas, 0), root_max = texelFetch(wide_tlas, 1);
  vec3 inv_world = 1.0 / world.direction;
  float t_root;
  bool found = false;
  if (count_work != 0u) ++nodes_loaded;
  if (slab_test(uintBitsToFloat(root_min.xyz), uintBitsToFloat(root_max.xyz), world.origin,
                inv_world, r.t_min, hit.t, t_root)) {
    // into the instance's object space, as traverse_bvh enters a BLAS
    InstanceData inst = instances[root_min.w];
    float scale;
    Ray ray = transform_ray(inst.world_to_object[0], inst.world_to_object[1],
                            inst.world_to_object[2], world, scale);
    found = wide_width == 8u ? traverse_bvh8(ray, r.t_min, scale, hit)
                             : traverse_bvh4(ray, r.t_min, scale, hit);
  }
  BenchResult result;
  result.t = any_hit != 0u ? 0.0 : (found ? hit.t : 0.0);
  result.instance = 0u;
  result.primitive = any_hit != 0u || !found ? 0u : hit.primitive;
  result.hit = found ? 1u : 0u;
  if (count_work != 0u) result.instance = min(nodes_loaded, 0xffffu) | min(triangles_tested, 0xffffu) << 16;
  bench_results[index] = result;
}

/// The dispatch's rays, in runs, as raycast.comp takes them.
void main() {
  for (;;) {
    uint first = take_run();
    if (first >= push.sample_count) break;
    uint k = first + gl_SubgroupInvocationID;
    if (k < push.sample_count) trace_bench_ray(push.first_sample + k);
  }
}
