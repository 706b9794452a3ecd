// scene_intersect.cpp — see scene_intersect.h; follows
// shaders/lib/scene_intersect.glsl step by step. Infinite planes are not in
// the TLAS but after its instances (SceneGlobals.unbounded_count); every query
// tests them first (intersect_unbounded), then the BVH or brute force.
#include "cpu/scene_intersect.h"

#include <bit>

#include "cpu/alpha_mask.h"
#include "cpu/bvh.h"
#include "cpu/intersect.h"
#include "cpu/intersect_quadrics.h"
#include "cpu/intersect_torus.h"
#include "core/motion.h"
#include "core/transform.h"

namespace vkray::cpu {

bool intersect_shape(const SceneBuffers& scene, uint32_t index, const Ray& ray, float t_min,
                     float t_max, float& t) {
  const ShapeData& s = scene.shapes[index];
  switch (s.type) {
  case SHAPE_SPHERE: return intersect_sphere(ray, s.p0, t_min, t_max, t);
  case SHAPE_BOX: return intersect_box(ray, s.p0, s.p1, t_min, t_max, t);
  case SHAPE_QUAD: return intersect_quad(ray, s.p0, s.p1, s.p2, t_min, t_max, t);
  case SHAPE_DISK: return intersect_disk(ray, s.p0, t_min, t_max, t);
  case SHAPE_CYLINDER: return intersect_cylinder(ray, s.p0, t_min, t_max, t);
  case SHAPE_CONE: return intersect_cone(ray, s.p0, t_min, t_max, t);
  case SHAPE_TORUS: return intersect_torus(ray, s.p0, t_min, t_max, t);
  case SHAPE_PLANE: return intersect_plane(ray, s.p0, s.p1, t_min, t_max, t);
  }
  t = 0;
  return false;
}


void instance_world_to_object(const SceneBuffers& scene, uint32_t i, float time, vec4& r0, vec4& r1,
                              vec4& r2) {
  uint32_t motion = scene.instances[i].motion;
  if (motion == MOTION_NONE) {
    r0 = scene.instances[i].world_to_object[0];
    r1 = scene.instances[i].world_to_object[1];
    r2 = scene.instances[i].world_to_object[2];
  } else {
    motion_world_to_object(scene.motions[motion], time, r0, r1, r2);
  }
}

void instance_object_to_world(const SceneBuffers& scene, uint32_t i, float time, vec4& r0, vec4& r1,
                              vec4& r2) {
  uint32_t motion = scene.instances[i].motion;
  if (motion == MOTION_NONE) {
    r0 = scene.instances[i].object_to_world[0];
    r1 = scene.instances[i].object_to_world[1];
    r2 = scene.instances[i].object_to_world[2];
  } else {
    motion_object_to_world(scene.motions[motion], time, r0, r1, r2);
  }
}

namespace {

/// How far instance i may be hit and still win: exact ties go to the lower
/// instance index, so that the BVH's order and brute force's pick the same
/// surface where two coincide (a cap resting on a floor).
float hit_limit(uint32_t i, const Hit& hit) {
  return i < hit.instance ? std::bit_cast<float>(std::bit_cast<uint32_t>(hit.t) + 1u) : hit.t;
}

/// Instance i as one surface: its shape, or (bounds view) its mesh's box.
bool intersect_instance_shape(const SceneBuffers& scene, uint32_t i, const Ray& world,
                              float t_min, Hit& hit) {
  const InstanceData& inst = scene.instances[i];
  vec4 r0, r1, r2;
  instance_world_to_object(scene, i, world.time, r0, r1, r2);
  float scale;
  Ray local = transform_ray(r0, r1, r2, world, scale);
  float t;
  bool found;
  float t_max = hit_limit(i, hit) * scale;
  if (inst.type == INSTANCE_SHAPE) {
    found = intersect_shape(scene, inst.index, local, t_min * scale, t_max, t);
  } else {
    const MeshData& m = scene.meshes[inst.index];
    found = intersect_box(local, m.bounds_min, m.bounds_max, t_min * scale, t_max, t);
  }
  if (!found) return false;
  hit.t = t / scale;
  hit.instance = i;
  hit.primitive = 0;
  return true;
}

/// Whether a ray along `direction` (object space) meets the back of `tri`:
/// the side its counter-clockwise normal points away from.
bool back_face(const TriangleData& tri, glm::vec3 direction) {
  return glm::dot(glm::cross(glm::vec3(tri.v1) - glm::vec3(tri.v0), glm::vec3(tri.v2) - glm::vec3(tri.v0)),
                  direction) > 0.0f;
}

/// Whether camera rays skip the back faces of `material` (glTF doubleSided false).
bool material_single_sided(const SceneBuffers& scene, uint32_t material) {
  return material < scene.materials.size() && scene.materials[material].single_sided != 0;
}

bool intersect_triangles(const SceneBuffers& scene, uint32_t first, uint32_t count,
                         uint32_t instance, const Ray& local, float scale, float t_min,
                         bool any_hit, uint32_t alpha_key, bool camera_ray, Hit& hit) {
  bool found = false;
  uint32_t material = scene.instances[instance].material;
  float cutoff = material_alpha_cutoff(scene, material);
  bool cull_back = camera_ray && material_single_sided(scene, material);
  for (uint32_t k = first; k < first + count; ++k) {
    const TriangleData& tri = scene.triangles[k];
    float t;
    glm::vec2 b;
    if (intersect_triangle(local, tri.v0, tri.v1, tri.v2, t_min * scale,
                           hit_limit(instance, hit) * scale, t, b)) {
      if (cutoff != 0 &&
          alpha_masked(scene, material, cutoff, scene.instances[instance].index, k, b, alpha_key))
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

/// Two-level traversal with one stack: the binary TLAS, 4-wide BLASes
/// (Bvh4Node), as lib/scene_intersect.glsl's traverse_bvh, step by step: the
/// same sorting network, so that both visit the children in one order, and
/// the same BLAS entries dropped unloaded beyond the nearest hit.
bool traverse_bvh(const SceneBuffers& scene, const TraversalOptions& options, const Ray& world,
                  float t_min, bool any_hit, uint32_t alpha_key, bool camera_ray, Hit& hit, uint32_t& visited) {
  if (scene.globals.instance_count == 0) return false;
  uint32_t stack[MAX_STACK_SIZE];
  float stack_t[MAX_STACK_SIZE]; // a BLAS entry's entry distance (object space, as slab_test4's)
  uint32_t sp = 0;
  bool found = false;
  bool in_blas = false;
  uint32_t blas_base = 0, instance = 0;
  Ray ray = world;
  float scale = 1.0f;
  glm::vec3 inv_d = 1.0f / ray.direction;
  uint32_t node = 0; // a TLAS node, or in a BLAS a Bvh4Node ref
  while (true) {
    if (in_blas) {
      if ((node & BVH4_LEAF_BIT) == 0) {
        // a 4-wide node: the children hit, nearest first
        const Bvh4Node& n = scene.blas[node];
        ++visited;
        glm::vec4 d = slab_test4(n.min_x, n.max_x, n.min_y, n.max_y, n.min_z, n.max_z, ray.origin,
                                 inv_d, t_min * scale, hit.t * scale);
        float d0 = d.x, d1 = d.y, d2 = d.z, d3 = d.w;
        uint32_t r0 = n.child[0], r1 = n.child[1], r2 = n.child[2], r3 = n.child[3];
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
        uint32_t first = node & BVH4_FIRST_MASK, count = (node >> BVH4_COUNT_SHIFT) & BVH4_COUNT_MASK;
        if (intersect_triangles(scene, first, count, instance, ray, scale, t_min, any_hit, alpha_key, camera_ray,
                                hit)) {
          found = true;
          if (any_hit) return true;
        }
      }
    } else {
      const BvhNode& n = scene.tlas[node];
      ++visited;
      float t_left, t_right;
      bool hit_left = slab_test(n.left_min, n.left_max, ray.origin, inv_d, t_min, hit.t, t_left);
      bool hit_right = slab_test(n.right_min, n.right_max, ray.origin, inv_d, t_min, hit.t, t_right);
      uint32_t left = n.left_index, left_count = n.left_count;
      uint32_t right = n.right_index, right_count = n.right_count;

      // leaves now: shapes; mesh instances onto the stack
      for (int side = 0; side < 2; ++side) {
        bool hit_child = side == 0 ? hit_left : hit_right;
        uint32_t count = side == 0 ? left_count : right_count;
        if (!hit_child || count == 0) continue;
        uint32_t first = side == 0 ? left : right;
        if (scene.instances[first].type == INSTANCE_SHAPE || options.mesh_bounds) {
          if (intersect_instance_shape(scene, first, world, t_min, hit)) {
            found = true;
            if (any_hit) return true;
          }
        } else {
          stack[sp++] = first | STACK_INSTANCE_BIT;
        }
      }

      // inner children, nearer first, unless a hit found above is nearer
      bool go_left = hit_left && left_count == 0 && t_left <= hit.t;
      bool go_right = hit_right && right_count == 0 && t_right <= hit.t;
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
      while (sp > blas_base && stack_t[sp - 1] > hit.t * scale) --sp;
    if (in_blas && sp == blas_base) {
      in_blas = false;
      ray = world;
      scale = 1.0f;
      inv_d = 1.0f / ray.direction;
    }
    if (sp == 0) return found;
    uint32_t entry = stack[--sp];
    if (!in_blas && (entry & STACK_INSTANCE_BIT) != 0) {
      instance = entry & ~STACK_INSTANCE_BIT;
      vec4 r0, r1, r2;
      instance_world_to_object(scene, instance, world.time, r0, r1, r2);
      ray = transform_ray(r0, r1, r2, world, scale);
      inv_d = 1.0f / ray.direction;
      in_blas = true;
      blas_base = sp;
      node = scene.meshes[scene.instances[instance].index].first_node;
    } else {
      node = entry;
    }
  }
}

bool traverse_brute_force(const SceneBuffers& scene, const TraversalOptions& options,
                          const Ray& world, float t_min, bool any_hit, uint32_t alpha_key, bool camera_ray,
                          Hit& hit) {
  bool found = false;
  uint32_t count = scene.globals.instance_count;
  for (uint32_t i = 0; i < count; ++i) {
    const InstanceData& inst = scene.instances[i];
    bool hit_now;
    if (inst.type == INSTANCE_SHAPE || options.mesh_bounds) {
      hit_now = intersect_instance_shape(scene, i, world, t_min, hit);
    } else {
      vec4 r0, r1, r2;
      instance_world_to_object(scene, i, world.time, r0, r1, r2);
      float scale;
      Ray local = transform_ray(r0, r1, r2, world, scale);
      const MeshData& m = scene.meshes[inst.index];
      hit_now = intersect_triangles(scene, m.first_triangle, m.triangle_count, i, local, scale, t_min, any_hit,
                                    alpha_key, camera_ray, hit);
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
/// brute force.
bool intersect_unbounded(const SceneBuffers& scene, const Ray& world, float t_min, bool any_hit,
                         Hit& hit) {
  bool found = false;
  uint32_t first = scene.globals.instance_count;
  uint32_t end = first + scene.globals.unbounded_count;
  for (uint32_t i = first; i < end; ++i) {
    vec4 r0, r1, r2;
    instance_world_to_object(scene, i, world.time, r0, r1, r2);
    float scale;
    Ray local = transform_ray(r0, r1, r2, world, scale);
    const ShapeData& s = scene.shapes[scene.instances[i].index];
    float t;
    if (!intersect_plane(local, s.p0, s.p1, t_min * scale, hit_limit(i, hit) * scale, t)) continue;
    hit.t = t / scale;
    hit.instance = i;
    hit.primitive = 0;
    found = true;
    if (any_hit) return true;
  }
  return found;
}

} // namespace

bool intersect_scene_counted(const SceneBuffers& scene, const TraversalOptions& options,
                             const Ray& ray, float t_min, float t_max, uint32_t alpha_key, bool camera_ray,
                             Hit& hit, uint32_t& visited) {
  hit = Hit{t_max, 0, 0};
  visited = 0;
  bool found = intersect_unbounded(scene, ray, t_min, false, hit);
  bool traversed = options.use_bvh
                       ? traverse_bvh(scene, options, ray, t_min, false, alpha_key, camera_ray, hit, visited)
                       : traverse_brute_force(scene, options, ray, t_min, false, alpha_key, camera_ray, hit);
  return traversed || found;
}

bool intersect_scene(const SceneBuffers& scene, const TraversalOptions& options, const Ray& ray,
                     float t_min, float t_max, uint32_t alpha_key, bool camera_ray, Hit& hit) {
  uint32_t visited;
  return intersect_scene_counted(scene, options, ray, t_min, t_max, alpha_key, camera_ray, hit, visited);
}

bool trace_scene(const SceneBuffers& scene, const TraversalOptions& options, const Ray& ray,
                 float t_min, float t_max, bool any_hit, uint32_t alpha_key, bool camera_ray, Hit& hit) {
  hit = Hit{t_max, 0, 0};
  uint32_t visited = 0;
  bool found = intersect_unbounded(scene, ray, t_min, any_hit, hit);
  if (found && any_hit) return true;
  bool traversed = options.use_bvh
                       ? traverse_bvh(scene, options, ray, t_min, any_hit, alpha_key, camera_ray, hit, visited)
                       : traverse_brute_force(scene, options, ray, t_min, any_hit, alpha_key, camera_ray, hit);
  return traversed || found;
}

bool occluded(const SceneBuffers& scene, const TraversalOptions& options, const Ray& ray,
              float t_min, float t_max, uint32_t alpha_key) {
  Hit hit{t_max, 0, 0};
  uint32_t visited = 0;
  if (intersect_unbounded(scene, ray, t_min, true, hit)) return true;
  if (options.use_bvh) return traverse_bvh(scene, options, ray, t_min, true, alpha_key, false, hit, visited);
  return traverse_brute_force(scene, options, ray, t_min, true, alpha_key, false, hit);
}

} // namespace vkray::cpu
