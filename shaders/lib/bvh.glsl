// bvh.glsl — the slab test of a BvhNode's child boxes. C++ twin: host/cpu/bvh.cpp.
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

#endif
