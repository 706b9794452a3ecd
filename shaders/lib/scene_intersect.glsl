// scene_intersect.glsl — nearest-hit and shadow queries over the scene's
// two-level BVH: a TLAS over instances, a BLAS per mesh; rays are moved into
// object space at each instance (a moving one at the ray's time). With SPEC_USE_BVH = 0 (--accel none) every
// primitive is tested instead. Triangles of alpha-masked materials are
// skipped where their alpha is below the cutoff (lib/alpha_mask.glsl). Camera
// rays skip the back faces of single-sided materials (glTF doubleSided false,
// as a rasterizer culls them); secondary and shadow rays see both sides, so
// that light still passes in and out of a closed single-sided mesh (glass)
// and a single-sided plane still casts its shadow. Infinite planes (SHAPE_PLANE)
// have no bounds: they are not in the TLAS but after its instances
// (SceneGlobals.unbounded_count), and every query tests them first
// (intersect_unbounded), then the BVH or brute force, whose search the
// nearest plane hit already shortens. C++ twin: host/cpu/scene_intersect.cpp.
#ifndef VKRAY_LIB_SCENE_INTERSECT_GLSL
#define VKRAY_LIB_SCENE_INTERSECT_GLSL

#include "lib/alpha_mask.glsl"
#include "lib/bvh.glsl"
#include "lib/intersect.glsl"
#include "lib/intersect_quadrics.glsl"
#include "lib/intersect_torus.glsl"
#include "lib/lane_counters.glsl"
#include "lib/motion.glsl"
#include "lib/scene_bindings.glsl"
#include "lib/scene_types.glsl"
#include "lib/transform.glsl"

layout(constant_id = SPEC_USE_BVH) const uint use_bvh = 1u;
layout(constant_id = SPEC_STACK_SIZE) const uint stack_size = 64u;
layout(constant_id = SPEC_MESH_BOUNDS) const uint mesh_bounds = 0u;
layout(constant_id = SPEC_SINGLE_SIDED) const uint single_sided_enabled = 0u;

/// One analytic shape in its object space (by its type tag).
bool intersect_shape(uint index, Ray ray, float t_min, float t_max, out float t) {
  ShapeData s = load_shape(index);
  uint type = live_type(shape_types, s.type);
  t = 0.0;
  if (!type_present(shape_types, type)) return false;
  switch (type) {
    case SHAPE_SPHERE: return intersect_sphere(ray, s.p0, t_min, t_max, t);
    case SHAPE_BOX: return intersect_box(ray, s.p0.xyz, s.p1.xyz, t_min, t_max, t);
    case SHAPE_QUAD: return intersect_quad(ray, s.p0.xyz, s.p1.xyz, s.p2.xyz, t_min, t_max, t);
    case SHAPE_DISK: return intersect_disk(ray, s.p0, t_min, t_max, t);
    case SHAPE_CYLINDER: return intersect_cylinder(ray, s.p0, t_min, t_max, t);
    case SHAPE_CONE: return intersect_cone(ray, s.p0, t_min, t_max, t);
    case SHAPE_TORUS: return intersect_torus(ray, s.p0, t_min, t_max, t);
    case SHAPE_PLANE: return intersect_plane(ray, s.p0.xyz, s.p1.xyz, t_min, t_max, t);
  }
  return false;
}

/// The world-to-object rows of instance i at `time`: the stored rows, or
/// for a moving instance its motion at that time (lib/motion.glsl).
void instance_world_to_object(uint i, float time, out vec4 r0, out vec4 r1, out vec4 r2) {
  InstanceData inst = load_instance(i);
  uint motion = inst.motion;
  if (motion_enabled == 0u || motion == MOTION_NONE) {
    r0 = inst.world_to_object[0];
    r1 = inst.world_to_object[1];
    r2 = inst.world_to_object[2];
  } else {
    motion_world_to_object(motions[motion], time, r0, r1, r2);
  }
}

/// The object-to-world rows of instance i at `time` (for tangents).
void instance_object_to_world(uint i, float time, out vec4 r0, out vec4 r1, out vec4 r2) {
  InstanceData inst = load_instance(i);
  uint motion = inst.motion;
  if (motion_enabled == 0u || motion == MOTION_NONE) {
    r0 = inst.object_to_world[0];
    r1 = inst.object_to_world[1];
    r2 = inst.object_to_world[2];
  } else {
    motion_object_to_world(motions[motion], time, r0, r1, r2);
  }
}

/// How far instance i may be hit and still win: exact ties go to the lower
/// instance index, so that the BVH's order and brute force's pick the same
/// surface where two coincide (a cap resting on a floor).
float hit_limit(uint i, Hit hit) {
  return i < hit.instance ? uintBitsToFloat(floatBitsToUint(hit.t) + 1u) : hit.t;
}

/// Instance i as one surface: its shape, or (bounds view) its mesh's box.
bool intersect_instance_shape(uint i, Ray world, float t_min, inout Hit hit) {
  count_lanes(COUNTER_LANES_SHAPE);
  InstanceData inst = load_instance(i);
  vec4 r0, r1, r2;
  instance_world_to_object(i, world.time, r0, r1, r2);
  float scale;
  Ray local = transform_ray(r0, r1, r2, world, scale);
  float t;
  bool found;
  float t_max = hit_limit(i, hit) * scale;
  if (inst.type == INSTANCE_SHAPE) {
    found = intersect_shape(inst.index, local, t_min * scale, t_max, t);
  } else {
    MeshData m = load_mesh(inst.index);
    found = intersect_box(local, m.bounds_min.xyz, m.bounds_max.xyz, t_min * scale, t_max, t);
  }
  if (!found) return false;
  hit.t = t / scale;
  hit.instance = i;
  hit.primitive = 0u;
  return true;
}

/// Whether a ray along `direction` (object space) meets the back of
/// triangle `tri`: the side its counter-clockwise normal points away from.
bool back_face(TriangleData tri, vec3 direction) {
  return dot(cross(tri.v1.xyz - tri.v0.xyz, tri.v2.xyz - tri.v0.xyz), direction) > 0.0;
}

/// Whether camera rays skip the back faces of `material` (glTF doubleSided
/// false); always false when no material is single-sided (SPEC_SINGLE_SIDED).
bool material_single_sided(uint material) {
  return single_sided_enabled != 0u && load_material(material).single_sided != 0u;
}

/// Triangles [first, first + count) of a mesh instance, against its local
/// ray; where its material has an alpha mask, holes are no hit; for a
/// camera ray (`camera_ray`), the back faces of a single-sided material are
/// no hit either (secondary and shadow rays see both sides).
bool intersect_triangles(uint first, uint count, uint instance, Ray local, float scale,
                         float t_min, bool any_hit, uint alpha_key, bool camera_ray, inout Hit hit) {
  bool found = false;
  InstanceData inst = load_instance(instance);
  uint material = inst.material;
  float cutoff = material_alpha_cutoff(material);
  bool cull_back = camera_ray && material_single_sided(material);
  for (uint k = first; k < first + count; ++k) {
    count_lanes(COUNTER_LANES_TRIANGLE);
    TriangleData tri = load_triangle(k);
    float t;
    vec2 b;
    if (intersect_triangle(local, tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, t_min * scale,
                           hit_limit(instance, hit) * scale, t, b)) {
      if (cutoff != 0.0 && alpha_masked(material, cutoff, inst.index, k, b, alpha_key))
        continue;
      if (cull_back && back_face(tri, local.direction)) continue;
      hit.t = t / scale;
      hit.instance = instance;
      hit.primitive = k;
      found = true;
      if (any_hit) return true;
    }
  }
  return found;
}

/// Two-level traversal with one stack: TLAS leaves hold one instance each;
/// a shape instance is tested at once, a mesh instance is pushed and later
/// entered, its BLAS entries stacked above `blas_base`. The TLAS is binary
/// (BvhNode), its children visited nearer first. A BLAS is 4-wide
/// (Bvh4Node; bench/README.md, "Wide BVH nodes for 8-wide SIMD"): the four
/// boxes tested at once, the children hit sorted by entry distance (a network
/// of five compare-swaps), the farther ones pushed far to near and the
/// nearest visited next; a leaf child is a stack entry too, its triangles
/// tested when it is taken. Each BLAS entry keeps its entry distance, and a
/// closest-hit query drops, unloaded, the entries a nearer hit has since put
/// out of reach (bench/README.md, "Stack distances in the renderer"): the
/// slab test would cull their children against that hit all the same.
/// `visited` counts nodes loaded (the heatmap view).
bool traverse_bvh(Ray world, float t_min, bool any_hit, uint alpha_key, bool camera_ray, inout Hit hit,
                  inout uint visited) {
  count_lanes(COUNTER_LANES_QUERY);
  if (globals.instance_count == 0u) return false;
  uint stack[stack_size];
  float stack_t[stack_size]; // a BLAS entry's entry distance (object space, as slab_test4's)
  uint sp = 0u;
  bool found = false;
  bool in_blas = false;
  uint blas_base = 0u, instance = 0u;
  Ray ray = world;
  float scale = 1.0;
  vec3 inv_d = 1.0 / ray.direction;
  uint node = 0u; // a TLAS node, or in a BLAS a Bvh4Node ref
  while (true) {
    if (in_blas) {
      if ((node & BVH4_LEAF_BIT) == 0u) {
        // a 4-wide node: the children hit, nearest first
        Bvh4Node n = load_blas_node(node);
        ++visited;
        count_lanes(COUNTER_LANES_NODE);
        vec4 d = slab_test4(n.min_x, n.max_x, n.min_y, n.max_y, n.min_z, n.max_z, ray.origin,
                            inv_d, t_min * scale, hit.t * scale);
        float d0 = d.x, d1 = d.y, d2 = d.z, d3 = d.w;
        uint r0 = n.child[0], r1 = n.child[1], r2 = n.child[2], r3 = n.child[3];
        sort_pair(d0, r0, d1, r1);
        sort_pair(d2, r2, d3, r3);
        sort_pair(d0, r0, d2, r2);
        sort_pair(d1, r1, d3, r3);
        sort_pair(d1, r1, d2, r2);
        if (d3 < SLAB_MISS) {
          stack_t[sp] = d3;
          stack[sp++] = r3;
        }
        if (d2 < SLAB_MISS) {
          stack_t[sp] = d2;
          stack[sp++] = r2;
        }
        if (d1 < SLAB_MISS) {
          stack_t[sp] = d1;
          stack[sp++] = r1;
        }
        if (d0 < SLAB_MISS) {
          node = r0;
          continue;
        }
      } else {
        // a leaf: its triangles
        uint first = node & BVH4_FIRST_MASK, count = (node >> BVH4_COUNT_SHIFT) & BVH4_COUNT_MASK;
        if (intersect_triangles(first, count, instance, ray, scale, t_min, any_hit, alpha_key, camera_ray, hit)) {
          found = true;
          if (any_hit) return true;
        }
      }
    } else {
      BvhNode n = load_tlas_node(node);
      ++visited;
      count_lanes(COUNTER_LANES_NODE);
      float t_left, t_right;
      bool hit_left = slab_test(n.left_min, n.left_max, ray.origin, inv_d, t_min, hit.t, t_left);
      bool hit_right = slab_test(n.right_min, n.right_max, ray.origin, inv_d, t_min, hit.t, t_right);
      uint left = n.left_index, left_count = n.left_count;
      uint right = n.right_index, right_count = n.right_count;

      // leaves now: shapes; mesh instances onto the stack
      for (int side = 0; side < 2; ++side) {
        bool hit_child = side == 0 ? hit_left : hit_right;
        uint count = side == 0 ? left_count : right_count;
        if (!hit_child || count == 0u) continue;
        uint first = side == 0 ? left : right;
        if (meshes_present == 0u || load_instance(first).type == INSTANCE_SHAPE || mesh_bounds != 0u) {
          if (intersect_instance_shape(first, world, t_min, hit)) {
            found = true;
            if (any_hit) return true;
          }
        } else {
          stack[sp++] = first | STACK_INSTANCE_BIT;
        }
      }

      // inner children, nearer first, unless a hit found above is nearer
      bool go_left = hit_left && left_count == 0u && t_left <= hit.t;
      bool go_right = hit_right && right_count == 0u && t_right <= hit.t;
      if (go_left && go_right) {
        bool left_first = t_left <= t_right;
        node = left_first ? left : right;
        stack[sp++] = left_first ? right : left;
        continue;
      }
      if (go_left || go_right) {
        node = go_left ? left : right;
        continue;
      }
    }

    // pop: drop the BLAS entries beyond the nearest hit (slab_test4 keeps
    // t_entry <= t_max), leave a finished BLAS, enter a pending mesh instance
    if (in_blas && !any_hit)
      while (sp > blas_base && stack_t[sp - 1u] > hit.t * scale) --sp;
    if (in_blas && sp == blas_base) {
      in_blas = false;
      ray = world;
      scale = 1.0;
      inv_d = 1.0 / ray.direction;
    }
    if (sp == 0u) return found;
    uint entry = stack[--sp];
    if (!in_blas && (entry & STACK_INSTANCE_BIT) != 0u) {
      instance = entry & ~STACK_INSTANCE_BIT;
      count_lanes(COUNTER_LANES_BLAS);
      vec4 r0, r1, r2;
      instance_world_to_object(instance, world.time, r0, r1, r2);
      ray = transform_ray(r0, r1, r2, world, scale);
      inv_d = 1.0 / ray.direction;
      in_blas = true;
      blas_base = sp;
      node = load_mesh(load_instance(instance).index).first_node;
    } else {
      node = entry;
    }
  }
  return found;
}

/// Every primitive of every instance (--accel none).
bool traverse_brute_force(Ray world, float t_min, bool any_hit, uint alpha_key, bool camera_ray, inout Hit hit) {
  bool found = false;
  uint count = globals.instance_count;
  for (uint i = 0u; i < count; ++i) {
    InstanceData inst = load_instance(i);
    bool hit_now;
    if (meshes_present == 0u || inst.type == INSTANCE_SHAPE || mesh_bounds != 0u) {
      hit_now = intersect_instance_shape(i, world, t_min, hit);
    } else {
      vec4 r0, r1, r2;
      instance_world_to_object(i, world.time, r0, r1, r2);
      float scale;
      Ray local = transform_ray(r0, r1, r2, world, scale);
      MeshData m = load_mesh(inst.index);
      hit_now = intersect_triangles(m.first_triangle, m.triangle_count, i, local, scale, t_min, any_hit, alpha_key, camera_ray,
                                    hit);
    }
    if (hit_now) {
      found = true;
      if (any_hit) return true;
    }
  }
  return found;
}

/// The unbounded instances, instances[instance_count, instance_count +
/// unbounded_count): planes, which no box holds, so the TLAS leaves them out.
/// Tested before the BVH; they come after every TLAS instance, so that a
/// surface there at the very same t still wins (hit_limit), in the BVH as in
/// brute force. Compiled out when the scene has no plane (SPEC_SHAPE_TYPES).
bool intersect_unbounded(Ray world, float t_min, bool any_hit, inout Hit hit) {
  if (!type_present(shape_types, SHAPE_PLANE)) return false;
  bool found = false;
  uint first = globals.instance_count;
  uint end = first + globals.unbounded_count;
  for (uint i = first; i < end; ++i) {
    vec4 r0, r1, r2;
    instance_world_to_object(i, world.time, r0, r1, r2);
    float scale;
    Ray local = transform_ray(r0, r1, r2, world, scale);
    ShapeData s = load_shape(load_instance(i).index);
    float t;
    if (!intersect_plane(local, s.p0.xyz, s.p1.xyz, t_min * scale, hit_limit(i, hit) * scale, t))
      continue;
    hit.t = t / scale;
    hit.instance = i;
    hit.primitive = 0u;
    found = true;
    if (any_hit) return true;
  }
  return found;
}

/// The nearest hit with t_min < t < t_max, counting BVH nodes visited;
/// `alpha_key` is the ray's coverage key (lib/alpha_mask.glsl, blend).
bool intersect_scene_counted(Ray ray, float t_min, float t_max, uint alpha_key, bool camera_ray, out Hit hit,
                             out uint visited) {
  hit.t = t_max;
  hit.instance = 0u;
  hit.primitive = 0u;
  visited = 0u;
  bool found = intersect_unbounded(ray, t_min, false, hit);
  bool traversed = use_bvh != 0u ? traverse_bvh(ray, t_min, false, alpha_key, camera_ray, hit, visited)
                                 : traverse_brute_force(ray, t_min, false, alpha_key, camera_ray, hit);
  return traversed || found;
}

/// The nearest hit with t_min < t < t_max.
bool intersect_scene(Ray ray, float t_min, float t_max, uint alpha_key, bool camera_ray, out Hit hit) {
  uint visited;
  return intersect_scene_counted(ray, t_min, t_max, alpha_key, camera_ray, hit, visited);
}

/// The nearest hit with t_min < t < t_max, or with `any_hit` the first
/// found (a shadow ray): one call site for both kinds of ray, so that a
/// kernel inlines one traversal (path.comp).
bool trace_scene(Ray ray, float t_min, float t_max, bool any_hit, uint alpha_key, bool camera_ray, out Hit hit) {
  hit.t = t_max;
  hit.instance = 0u;
  hit.primitive = 0u;
  uint visited = 0u;
  bool found = intersect_unbounded(ray, t_min, any_hit, hit);
  if (found && any_hit) return true;
  bool traversed = use_bvh != 0u ? traverse_bvh(ray, t_min, any_hit, alpha_key, camera_ray, hit, visited)
                                 : traverse_brute_force(ray, t_min, any_hit, alpha_key, camera_ray, hit);
  return traversed || found;
}

/// Any hit with t_min < t < t_max (shadow rays): stops at the first.
bool occluded(Ray ray, float t_min, float t_max, uint alpha_key) {
  Hit hit;
  hit.t = t_max;
  hit.instance = 0u;
  hit.primitive = 0u;
  uint visited = 0u;
  if (intersect_unbounded(ray, t_min, true, hit)) return true;
  if (use_bvh != 0u) return traverse_bvh(ray, t_min, true, alpha_key, false, hit, visited);
  return traverse_brute_force(ray, t_min, true, alpha_key, false, hit);
}

#endif
