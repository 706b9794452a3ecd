// bvh.glsl — the slab tests of BvhNode's and Bvh4Node's child boxes. C++ twin: host/cpu/bvh.cpp.
#ifndef VKRAY_LIB_BVH_GLSL
#define VKRAY_LIB_BVH_GLSL

/// Ray against a box by slabs (Kay and Kajiya 1986; the t_min/t_max clamp of
/// Williams et al., "An Efficient and Robust Ray-Box Intersection
/// Algorithm", JGT 2005). True when the ray passes the box within
/// [t_min, t_max]; t_entry is where it enters (clamped to t_min). The exit
/// is widened by 1 + 2 gamma(3) so that rounding never culls a box the ray
/// touches (Ize, "Robust BVH Ray Traversal", JCGT 2(2), 2013).
bool slab_test(vec3 box_min, vec3 box_max, vec3 origin, vec3 inv_direction, float t_min,
               float t_max, out float t_entry) {
  vec3 t0 = (box_min - origin) * inv_direction;
  vec3 t1 = (box_max - origin) * inv_direction;
  vec3 t_near = min(t0, t1);
  vec3 t_far = max(t0, t1);
  t_entry = max(max(t_near.x, t_near.y), max(t_near.z, t_min));
  float t_exit = min(min(t_far.x, t_far.y), t_far.z) * 1.0000004;
  t_exit = min(t_exit, t_max);
  return t_entry <= t_exit;
}

/// slab_test4's distance of a child missed: +inf.
#define SLAB_MISS uintBitsToFloat(0x7f800000u)

/// Four slab tests at once, lane by child of a Bvh4Node (slab_test's
/// arithmetic, in the same order): the entry distances, +inf where the child
/// is missed.
vec4 slab_test4(vec4 lo_x, vec4 hi_x, vec4 lo_y, vec4 hi_y, vec4 lo_z, vec4 hi_z, vec3 origin,
                vec3 inv_direction, float t_min, float t_max) {
  vec4 tx0 = (lo_x - origin.x) * inv_direction.x, tx1 = (hi_x - origin.x) * inv_direction.x;
  vec4 ty0 = (lo_y - origin.y) * inv_direction.y, ty1 = (hi_y - origin.y) * inv_direction.y;
  vec4 tz0 = (lo_z - origin.z) * inv_direction.z, tz1 = (hi_z - origin.z) * inv_direction.z;
  vec4 t_entry = max(max(min(tx0, tx1), min(ty0, ty1)), max(min(tz0, tz1), vec4(t_min)));
  vec4 t_exit = min(min(max(tx0, tx1), max(ty0, ty1)), max(tz0, tz1)) * 1.0000004;
  t_exit = min(t_exit, vec4(t_max));
  return mix(vec4(SLAB_MISS), t_entry, lessThanEqual(t_entry, t_exit));
}

/// One compare-swap of the four-child sorting network: (da, ra) before
/// (db, rb) unless db is strictly nearer, so that equal distances keep the
/// children's order (both twins must sort alike: the order decides which of
/// two triangles at one t wins).
void sort_pair(inout float da, inout uint ra, inout float db, inout uint rb) {
  if (db < da) {
    float d = da;
    da = db;
    db = d;
    uint r = ra;
    ra = rb;
    rb = r;
  }
}

#endif
