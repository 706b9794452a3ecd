// wide_bvh.cpp — see wide_bvh.h.
#include "wide_bvh.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cfloat>
#include <cmath>
#include <limits>

#include "bvh/build.h"
#include "bvh/gpu_layout.h"
#include "core/error.h"

namespace vkray::bench {

namespace {

using bvh::BvhChild;

float half_area(const BvhChild& c) {
  glm::vec3 e = glm::max(c.max - c.min, glm::vec3(0));
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

/// A binary node's children, opened largest surface area first until there
/// are `width` or only leaves are left (Wald et al. 2008). The children stay
/// in the binary tree's left-to-right order.
/// bvh::to_gpu_layout's placeholder beside a lone leaf root: a box at FLT_MAX.
bool placeholder(const BvhChild& c) { return c.count > 0 && c.min.x == FLT_MAX && c.max.x == FLT_MAX; }

std::vector<BvhChild> gather_children(const std::vector<BvhNode>& blas, uint32_t node,
                                      uint32_t width) {
  std::vector<BvhChild> kids;
  for (const BvhChild& c : {bvh::left_child(blas[node]), bvh::right_child(blas[node])})
    if (!placeholder(c)) kids.push_back(c); // (an empty slot of the wide node instead)
  while (kids.size() < width) {
    int best = -1;
    float best_area = -1;
    for (size_t i = 0; i < kids.size(); ++i) {
      if (kids[i].count != 0) continue;
      float a = half_area(kids[i]);
      if (a > best_area) best_area = a, best = int(i);
    }
    if (best < 0) break;
    const BvhNode& n = blas[kids[size_t(best)].index];
    kids[size_t(best)] = bvh::left_child(n);
    kids.insert(kids.begin() + best + 1, bvh::right_child(n));
  }
  return kids;
}

// ---- BVH4 ----

uint32_t build4(const std::vector<BvhNode>& blas, uint32_t node, uint32_t level, Bvh4& out) {
  auto index = uint32_t(out.nodes.size());
  out.nodes.emplace_back();
  out.depth = std::max(out.depth, level);
  std::vector<BvhChild> kids = gather_children(blas, node, 4);
  std::array<uint32_t, 4> refs{};
  const float far = FLT_MAX;
  Bvh4Node n;
  n.min_x = n.max_x = n.min_y = n.max_y = n.min_z = n.max_z = glm::vec4(far);
  for (size_t i = 0; i < 4; ++i) {
    if (i >= kids.size()) { // empty slot: a leaf of no triangle, unreachable
      refs[i] = WIDE_LEAF_BIT;
      continue;
    }
    const BvhChild& c = kids[i];
    auto k = glm::length_t(i);
    n.min_x[k] = c.min.x, n.max_x[k] = c.max.x;
    n.min_y[k] = c.min.y, n.max_y[k] = c.max.y;
    n.min_z[k] = c.min.z, n.max_z[k] = c.max.z;
    if (c.count == 0) {
      refs[i] = build4(blas, c.index, level + 1, out);
    } else {
      if (c.count > WIDE_COUNT_MASK || c.index > WIDE_FIRST_MASK)
        throw RuntimeError("collapse_bvh4: a leaf of " + std::to_string(c.count) +
                           " triangles from " + std::to_string(c.index) + " does not fit");
      refs[i] = WIDE_LEAF_BIT | c.count << WIDE_COUNT_SHIFT | c.index;
    }
  }
  for (int i = 0; i < 4; ++i) n.child[i] = refs[i];
  out.nodes[index] = n;
  return index;
}

// ---- BVH8 ----

/// Ylitie et al. 2017, section 3.2: slot s of a node is the child a ray of
/// octant s (bit a set: negative direction on axis a) should visit first;
/// the (child, slot) pairs are taken greedily, cheapest first, the cost
/// being the child centroid's offset from the node's along the octant.
std::array<int, 8> assign_slots(const std::vector<BvhChild>& kids) {
  glm::vec3 lo(FLT_MAX), hi(-FLT_MAX);
  for (const BvhChild& c : kids) lo = glm::min(lo, c.min), hi = glm::max(hi, c.max);
  glm::vec3 centre = 0.5f * (lo + hi);
  struct Pair {
    float cost;
    int child, slot;
  };
  std::vector<Pair> pairs;
  for (size_t k = 0; k < kids.size(); ++k) {
    glm::vec3 offset = 0.5f * (kids[k].min + kids[k].max) - centre;
    for (int s = 0; s < 8; ++s) {
      glm::vec3 d((s & 1) ? -1.f : 1.f, (s & 2) ? -1.f : 1.f, (s & 4) ? -1.f : 1.f);
      pairs.push_back({glm::dot(offset, d), int(k), s});
    }
  }
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const Pair& a, const Pair& b) { return a.cost < b.cost; });
  std::array<int, 8> slot_child;
  slot_child.fill(-1);
  std::vector<bool> placed(kids.size(), false);
  for (const Pair& p : pairs) {
    if (placed[size_t(p.child)] || slot_child[size_t(p.slot)] >= 0) continue;
    placed[size_t(p.child)] = true;
    slot_child[size_t(p.slot)] = p.child;
  }
  return slot_child;
}

/// The smallest e with 255 * 2^e >= extent, within the normal floats.
int scale_exponent(double extent) {
  if (!(extent > 0)) return -126;
  int e = 0;
  std::frexp(extent / 255.0, &e); // extent / 255 < 2^e: e is at most one too many
  e = std::clamp(e, -126, 127);
  while (e > -126 && std::ldexp(255.0, e - 1) >= extent) --e;
  while (e < 127 && std::ldexp(255.0, e) < extent) ++e;
  return e;
}

uint32_t get_byte(uint32_t word, uint32_t i) { return (word >> (8 * i)) & 0xffu; }
void set_byte(uint32_t& word, uint32_t i, uint32_t value) { word |= (value & 0xffu) << (8 * i); }

/// Byte `slot` of a pair of words (slots 0..3 in the first, 4..7 in the second).
uint32_t pair_byte(uint32_t a, uint32_t b, uint32_t slot) {
  return slot < 4 ? get_byte(a, slot) : get_byte(b, slot - 4);
}
void set_pair_byte(uint32_t& a, uint32_t& b, uint32_t slot, uint32_t value) {
  if (slot < 4) set_byte(a, slot, value);
  else set_byte(b, slot - 4, value);
}

float exponent_scale(uint32_t biased) { return std::ldexp(1.0f, int(biased) - 127); }

/// The decoded plane origin + q * scale: the product is exact, so one
/// rounding, as the kernel's (fused or not) multiply-add gives.
float decode(float origin, uint32_t q, float scale) { return std::fma(float(q), scale, origin); }

/// The byte planes of box [c_lo, c_hi] against `origin` and the biased
/// exponents: floor and ceil, then outwards until the decoded planes hold
/// the box (rounding is monotonic, so that loop only guards a mistake).
void quantize_box(glm::vec3 c_lo, glm::vec3 c_hi, glm::vec3 origin, const uint32_t biased[3],
                  uint32_t q_lo[3], uint32_t q_hi[3]) {
  for (int a = 0; a < 3; ++a) {
    float scale = exponent_scale(biased[a]);
    double rel_lo = (double(c_lo[a]) - double(origin[a])) / double(scale);
    double rel_hi = (double(c_hi[a]) - double(origin[a])) / double(scale);
    auto ql = uint32_t(std::clamp(std::floor(rel_lo), 0.0, 255.0));
    auto qh = uint32_t(std::clamp(std::ceil(rel_hi), 0.0, 255.0));
    while (ql > 0 && decode(origin[a], ql, scale) > c_lo[a]) --ql;
    while (qh < 255 && decode(origin[a], qh, scale) < c_hi[a]) ++qh;
    q_lo[a] = ql, q_hi[a] = qh;
  }
}

void build8(const std::vector<BvhNode>& blas, uint32_t node, uint32_t index, uint32_t level,
            const std::vector<TriangleData>& scene_triangles, Bvh8& out) {
  out.depth = std::max(out.depth, level);
  std::vector<BvhChild> kids = gather_children(blas, node, 8);
  std::array<int, 8> slot_child = assign_slots(kids);
  glm::vec3 lo(FLT_MAX), hi(-FLT_MAX);
  for (const BvhChild& c : kids) lo = glm::min(lo, c.min), hi = glm::max(hi, c.max);

  Bvh8Node n{};
  n.origin = lo;
  uint32_t biased[3];
  for (int a = 0; a < 3; ++a)
    biased[a] = uint32_t(scale_exponent(double(hi[a]) - double(lo[a])) + 127);
  uint32_t imask = 0;
  for (uint32_t s = 0; s < 8; ++s)
    if (slot_child[s] >= 0 && kids[size_t(slot_child[s])].count == 0) imask |= 1u << s;
  n.exponents_imask = biased[0] | biased[1] << 8 | biased[2] << 16 | imask << 24;
  n.child_base = uint32_t(out.nodes.size());
  n.triangle_base = uint32_t(out.triangles.size());
  // the inner children side by side, in slot order
  std::vector<std::pair<uint32_t, uint32_t>> inner; // binary node, wide index
  out.nodes.resize(out.nodes.size() + size_t(std::popcount(imask)));
  uint32_t offset = 0;
  for (uint32_t s = 0; s < 8; ++s) {
    if (slot_child[s] < 0) { // empty: meta 0, no imask bit, a box that is not tested
      set_pair_byte(n.lo_x[0], n.lo_x[1], s, 255);
      continue;
    }
    const BvhChild& c = kids[size_t(slot_child[s])];
    uint32_t q_lo[3], q_hi[3];
    quantize_box(c.min, c.max, lo, biased, q_lo, q_hi);
    set_pair_byte(n.lo_x[0], n.lo_x[1], s, q_lo[0]);
    set_pair_byte(n.lo_y[0], n.lo_y[1], s, q_lo[1]);
    set_pair_byte(n.lo_z[0], n.lo_z[1], s, q_lo[2]);
    set_pair_byte(n.hi_x[0], n.hi_x[1], s, q_hi[0]);
    set_pair_byte(n.hi_y[0], n.hi_y[1], s, q_hi[1]);
    set_pair_byte(n.hi_z[0], n.hi_z[1], s, q_hi[2]);
    if (c.count == 0) {
      uint32_t rank = uint32_t(std::popcount(imask & ((1u << s) - 1u)));
      inner.emplace_back(c.index, n.child_base + rank);
      continue;
    }
    if (c.count > 7 || offset + c.count > 32)
      throw RuntimeError("collapse_bvh8: a leaf of " + std::to_string(c.count) +
                         " triangles does not fit a node's meta byte");
    set_pair_byte(n.meta_lo, n.meta_hi, s, c.count << WIDE_META_COUNT_SHIFT | offset);
    for (uint32_t t = c.index; t < c.index + c.count; ++t) {
      out.triangles.push_back(scene_triangles[t]);
      out.order.push_back(t);
    }
    offset += c.count;
  }
  out.nodes[index] = n;
  for (auto [binary, wide] : inner) build8(blas, binary, wide, level + 1, scene_triangles, out);
}

// ---- checks ----

bool holds(glm::vec3 lo, glm::vec3 hi, glm::vec3 p) {
  return glm::all(glm::lessThanEqual(lo, p)) && glm::all(glm::lessThanEqual(p, hi));
}

/// The triangle indices under binary child `c`, in order.
void binary_triangles(const std::vector<BvhNode>& blas, const BvhChild& c,
                      std::vector<uint32_t>& out) {
  if (placeholder(c)) return;
  if (c.count > 0) {
    for (uint32_t t = c.index; t < c.index + c.count; ++t) out.push_back(t);
    return;
  }
  binary_triangles(blas, bvh::left_child(blas[c.index]), out);
  binary_triangles(blas, bvh::right_child(blas[c.index]), out);
}

std::vector<uint32_t> all_binary_triangles(const std::vector<BvhNode>& blas, uint32_t root) {
  std::vector<uint32_t> out;
  binary_triangles(blas, bvh::left_child(blas[root]), out);
  binary_triangles(blas, bvh::right_child(blas[root]), out);
  std::sort(out.begin(), out.end());
  return out;
}

bool triangle_inside(const TriangleData& t, glm::vec3 lo, glm::vec3 hi) {
  return holds(lo, hi, glm::vec3(t.v0)) && holds(lo, hi, glm::vec3(t.v1)) &&
         holds(lo, hi, glm::vec3(t.v2));
}

/// Walks a Bvh4 subtree: its triangles into `seen`, false where a box
/// misses a triangle of its subtree.
bool walk4(const Bvh4& tree, uint32_t ref, glm::vec3 lo, glm::vec3 hi,
           const std::vector<TriangleData>& triangles, std::vector<uint32_t>& seen) {
  if (ref & WIDE_LEAF_BIT) {
    uint32_t count = (ref >> WIDE_COUNT_SHIFT) & WIDE_COUNT_MASK, first = ref & WIDE_FIRST_MASK;
    for (uint32_t t = first; t < first + count; ++t) {
      if (!triangle_inside(triangles[t], lo, hi)) return false;
      seen.push_back(t);
    }
    return true;
  }
  const Bvh4Node& n = tree.nodes[ref];
  for (glm::length_t i = 0; i < 4; ++i) {
    glm::vec3 clo(n.min_x[i], n.min_y[i], n.min_z[i]), chi(n.max_x[i], n.max_y[i], n.max_z[i]);
    // a point in every box from the root down is in their intersection
    clo = glm::max(clo, lo), chi = glm::min(chi, hi);
    if (!walk4(tree, n.child[i], clo, chi, triangles, seen)) return false;
  }
  return true;
}

bool walk8(const Bvh8& tree, uint32_t index, glm::vec3 lo, glm::vec3 hi,
           std::vector<uint32_t>& seen, uint32_t& nodes) {
  const Bvh8Node& n = tree.nodes[index];
  ++nodes;
  uint32_t imask = n.exponents_imask >> 24;
  for (uint32_t s = 0; s < 8; ++s) {
    glm::vec3 clo, chi;
    bvh8_child_box(n, s, clo, chi);
    // a point in every box from the root down is in their intersection
    clo = glm::max(clo, lo), chi = glm::min(chi, hi);
    if (imask & (1u << s)) {
      uint32_t child = n.child_base + uint32_t(std::popcount(imask & ((1u << s) - 1u)));
      if (!walk8(tree, child, clo, chi, seen, nodes)) return false;
      continue;
    }
    uint32_t meta = pair_byte(n.meta_lo, n.meta_hi, s);
    uint32_t count = meta >> WIDE_META_COUNT_SHIFT, offset = meta & WIDE_META_OFFSET_MASK;
    for (uint32_t t = n.triangle_base + offset; t < n.triangle_base + offset + count; ++t) {
      if (!triangle_inside(tree.triangles[t], clo, chi)) return false;
      seen.push_back(tree.order[t]);
    }
  }
  return true;
}

} // namespace

void bvh8_child_box(const Bvh8Node& node, uint32_t slot, glm::vec3& lo, glm::vec3& hi) {
  uint32_t e = node.exponents_imask;
  float sx = exponent_scale(get_byte(e, 0)), sy = exponent_scale(get_byte(e, 1)),
        sz = exponent_scale(get_byte(e, 2));
  lo.x = decode(node.origin.x, pair_byte(node.lo_x[0], node.lo_x[1], slot), sx);
  lo.y = decode(node.origin.y, pair_byte(node.lo_y[0], node.lo_y[1], slot), sy);
  lo.z = decode(node.origin.z, pair_byte(node.lo_z[0], node.lo_z[1], slot), sz);
  hi.x = decode(node.origin.x, pair_byte(node.hi_x[0], node.hi_x[1], slot), sx);
  hi.y = decode(node.origin.y, pair_byte(node.hi_y[0], node.hi_y[1], slot), sy);
  hi.z = decode(node.origin.z, pair_byte(node.hi_z[0], node.hi_z[1], slot), sz);
}

std::vector<Bvh4QuantizedNode> quantize_bvh4(const Bvh4& tree) {
  std::vector<Bvh4QuantizedNode> out(tree.nodes.size());
  for (size_t i = 0; i < tree.nodes.size(); ++i) {
    const Bvh4Node& n = tree.nodes[i];
    glm::vec3 lo(FLT_MAX), hi(-FLT_MAX);
    for (glm::length_t k = 0; k < 4; ++k) {
      if (n.child[k] == WIDE_LEAF_BIT) continue; // empty
      lo = glm::min(lo, glm::vec3(n.min_x[k], n.min_y[k], n.min_z[k]));
      hi = glm::max(hi, glm::vec3(n.max_x[k], n.max_y[k], n.max_z[k]));
    }
    Bvh4QuantizedNode& q = out[i];
    q = {};
    q.origin = lo;
    uint32_t biased[3];
    for (int a = 0; a < 3; ++a)
      biased[a] = uint32_t(scale_exponent(double(hi[a]) - double(lo[a])) + 127);
    q.exponents = biased[0] | biased[1] << 8 | biased[2] << 16;
    for (int k = 0; k < 4; ++k) q.child[k] = n.child[k];
    for (glm::length_t k = 0; k < 4; ++k) {
      if (n.child[k] == WIDE_LEAF_BIT) continue;
      uint32_t q_lo[3], q_hi[3];
      quantize_box(glm::vec3(n.min_x[k], n.min_y[k], n.min_z[k]),
                   glm::vec3(n.max_x[k], n.max_y[k], n.max_z[k]), lo, biased, q_lo, q_hi);
      auto b = uint32_t(k);
      set_byte(q.lo_x, b, q_lo[0]);
      set_byte(q.hi_x, b, q_hi[0]);
      set_byte(q.lo_y, b, q_lo[1]);
      set_byte(q.hi_y, b, q_hi[1]);
      set_byte(q.lo_z, b, q_lo[2]);
      set_byte(q.hi_z, b, q_hi[2]);
    }
  }
  return out;
}

std::string check_bvh4_quantized(const std::vector<Bvh4QuantizedNode>& quantized, const Bvh4& tree) {
  if (quantized.size() != tree.nodes.size()) return "quantized BVH4: not one node per node";
  for (size_t i = 0; i < quantized.size(); ++i) {
    const Bvh4QuantizedNode& q = quantized[i];
    const Bvh4Node& n = tree.nodes[i];
    float s[3] = {exponent_scale(get_byte(q.exponents, 0)), exponent_scale(get_byte(q.exponents, 1)),
                  exponent_scale(get_byte(q.exponents, 2))};
    for (glm::length_t k = 0; k < 4; ++k) {
      if (n.child[k] == WIDE_LEAF_BIT) continue;
      auto b = uint32_t(k);
      glm::vec3 lo(decode(q.origin.x, get_byte(q.lo_x, b), s[0]),
                   decode(q.origin.y, get_byte(q.lo_y, b), s[1]),
                   decode(q.origin.z, get_byte(q.lo_z, b), s[2]));
      glm::vec3 hi(decode(q.origin.x, get_byte(q.hi_x, b), s[0]),
                   decode(q.origin.y, get_byte(q.hi_y, b), s[1]),
                   decode(q.origin.z, get_byte(q.hi_z, b), s[2]));
      if (!holds(lo, hi, glm::vec3(n.min_x[k], n.min_y[k], n.min_z[k])) ||
          !holds(lo, hi, glm::vec3(n.max_x[k], n.max_y[k], n.max_z[k])))
        return "quantized BVH4: node " + std::to_string(i) + " child " + std::to_string(k) +
               "'s decoded box does not hold its box";
    }
  }
  return "";
}

std::vector<BvhNode> binary_blas(const Scene& scene) {
  if (scene.meshes.size() != 1) throw RuntimeError("binary_blas: the scene is not one mesh");
  const Mesh& mesh = scene.meshes[0];
  return bvh::to_gpu_layout(bvh::build_triangle_bvh(mesh.positions, mesh.triangles, {.max_leaf_size = 4}));
}

Bvh4 collapse_bvh4(const std::vector<BvhNode>& blas, uint32_t root) {
  Bvh4 out;
  build4(blas, root, 1, out);
  return out;
}

Bvh8 collapse_bvh8(const std::vector<BvhNode>& blas, uint32_t root,
                   const std::vector<TriangleData>& scene_triangles) {
  Bvh8 out;
  out.nodes.resize(1);
  build8(blas, root, 0, 1, scene_triangles, out);
  return out;
}

std::string check_bvh4(const Bvh4& tree, const std::vector<BvhNode>& blas, uint32_t root,
                       const std::vector<TriangleData>& triangles) {
  std::vector<uint32_t> seen;
  glm::vec3 inf(std::numeric_limits<float>::infinity());
  if (!walk4(tree, 0, -inf, inf, triangles, seen))
    return "BVH4: a child box does not hold a triangle of its subtree";
  std::sort(seen.begin(), seen.end());
  if (seen != all_binary_triangles(blas, root))
    return "BVH4: its leaves do not hold the binary tree's triangles exactly once";
  return "";
}

std::string check_bvh8(const Bvh8& tree, const std::vector<BvhNode>& blas, uint32_t root) {
  std::vector<uint32_t> seen;
  uint32_t nodes = 0;
  glm::vec3 inf(std::numeric_limits<float>::infinity());
  if (!walk8(tree, 0, -inf, inf, seen, nodes)) return "BVH8: a decoded child box misses a triangle below it";
  if (nodes != tree.nodes.size()) return "BVH8: nodes not reached from the root";
  std::sort(seen.begin(), seen.end());
  if (seen != all_binary_triangles(blas, root))
    return "BVH8: its leaves do not hold the binary tree's triangles exactly once";
  return "";
}

} // namespace vkray::bench
