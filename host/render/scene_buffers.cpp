// scene_buffers.cpp — Scene -> SceneBuffers.
#include "render/scene_buffers.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <future>
#include <thread>

#include "bvh/build.h"
#include "bvh/bvh4_layout.h"
#include "bvh/gpu_layout.h"
#include "core/error.h"
#include "core/huge_pages.h"
#include "core/motion.h"
#include "bvh/shape_bounds.h"
#include "render/motion.h"
#include "render/path_bsdf_mapping.h"
#include "shared/bsdf_layout.h"
#include "render/environment.h"
#include "render/scene_emitters.h"
#include "render/scene_textures.h"

namespace vkray {

// The layouts are std430 in GLSL; these sizes are what the shaders see.

namespace {

using Clock = std::chrono::steady_clock;

vec4 v4(glm::vec3 v, float w = 0) { return vec4(v, w); }

double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

/// tan(fov / 2) of the horizontal and vertical axes.
glm::vec2 tan_half_fov(const Camera& camera, float aspect) {
  if (camera.model == CameraModel::fov) {
    float v = std::tan(glm::radians(camera.fov_y_degrees) * 0.5f);
    return {v * aspect, v};
  }
  // Blender: the sensor width spans the axis picked by the sensor fit
  float t = camera.sensor_width_mm / (2 * camera.focal_length_mm);
  bool horizontal = camera.sensor_fit == SensorFit::horizontal ||
                    (camera.sensor_fit == SensorFit::automatic && aspect >= 1);
  return horizontal ? glm::vec2(t, t / aspect) : glm::vec2(t * aspect, t);
}

/// The u axis of a plane's uv (SHAPE_PLANE p2), for unit normal n: +y x n,
/// so that a plane facing +-x or +-z is textured as the box's face of that
/// side is (u across, v up); near +-y, +x projected into the plane, so that a
/// floor has (u, v) = (x, -z) and its underside (x, z), as the box's faces.
glm::vec3 plane_tangent(glm::vec3 n) {
  if (std::fabs(n.y) < 0.999f) return glm::normalize(glm::cross(glm::vec3(0, 1, 0), n));
  return glm::normalize(glm::vec3(1, 0, 0) - n.x * n);
}

/// An analytic shape's parameters in the GPU layout.
ShapeData shape_data(const Shape& s) {
  switch (s.type) {
  case ShapeType::sphere: return {SHAPE_SPHERE, 0, 0, 0, v4(s.center, s.radius), {}, {}};
  case ShapeType::box: return {SHAPE_BOX, 0, 0, 0, v4(s.min), v4(s.max), {}};
  case ShapeType::quad:
    return {SHAPE_QUAD, 0, 0, 0, v4(s.corner), v4(s.edge_u), v4(s.edge_v)};
  case ShapeType::disk:
    return {SHAPE_DISK, 0, 0, 0, vec4(s.radius, s.inner_radius, 0, 0), {}, {}};
  case ShapeType::cylinder:
    return {SHAPE_CYLINDER, 0, 0, 0, vec4(s.radius, s.height, s.capped ? 1 : 0, 0), {}, {}};
  case ShapeType::cone:
    return {SHAPE_CONE, 0, 0, 0,
            vec4(s.radius, s.height, s.top_radius, s.capped ? 1 : 0), {}, {}};
  case ShapeType::torus:
    return {SHAPE_TORUS, 0, 0, 0, vec4(s.major_radius, s.minor_radius, 0, 0), {}, {}};
  case ShapeType::plane: {
    glm::vec3 n = glm::normalize(s.normal);
    return {SHAPE_PLANE, 0, 0, 0, v4(s.point), v4(n), v4(plane_tangent(n))};
  }
  case ShapeType::mesh: break;
  }
  throw RuntimeError("shape_data: not an analytic shape");
}

uint32_t texture_slot(int32_t index) {
  return index == invalid_id ? TEXTURE_NONE : uint32_t(index);
}

/// The material in the GPU layout. Under the path tracer (`path`), the
/// fields its BSDF reads hold the mapped model's colours
/// (render/path_bsdf_mapping.h); the Whitted kernel reads the material's own.
MaterialData compile_material(const Material& m, bool path) {
  uint type = m.type == MaterialType::dielectric  ? MATERIAL_DIELECTRIC
              : m.type == MaterialType::conductor ? MATERIAL_CONDUCTOR
                                                  : MATERIAL_PHONG;
  uint fresnel = m.fresnel == FresnelMode::schlick ? FRESNEL_SCHLICK : FRESNEL_EXACT;
  const PathBsdfMapping bsdf = path_bsdf_mapping(m);
  MaterialData d{};
  d.ambient = m.ambient;
  d.bsdf_type = bsdf.bsdf_type;
  d.diffuse = m.diffuse;
  d.ggx_alpha = m.roughness * m.roughness;
  d.specular = m.specular;
  d.shininess = m.shininess;
  d.reflectivity = m.reflectivity;
  d.material_type = type;
  d.transparency = m.transparency;
  d.ior = m.ior;
  d.absorption = m.absorption;
  d.fresnel = fresnel;
  d.eta = m.eta;
  d.metallic = m.metallic;
  d.k = m.k;
  d.glossy_sigma = m.sigma;
  d.emission = m.emission;
  d.glossy_exponent = m.glossiness;
  d.diffuse_texture = texture_slot(m.diffuse_texture);
  d.specular_texture = texture_slot(m.specular_texture);
  d.emission_texture = texture_slot(m.emission_texture);
  d.normal_texture = texture_slot(m.normal_texture);
  d.bump_texture = texture_slot(m.bump_texture);
  d.bump_scale = m.bump_scale;
  d.alpha_cutoff = m.alpha_mode == AlphaMode::mask    ? m.alpha_cutoff
                   : m.alpha_mode == AlphaMode::blend ? ALPHA_BLEND
                                                      : 0.0f;
  d.alpha_factor = m.alpha;
  d.single_sided = m.double_sided ? 0u : 1u;
  if (path) {
    d.diffuse = bsdf.albedo;
    d.specular = bsdf.specular;
    d.reflectivity = bsdf.mirror;
    d.shininess = bsdf.exponent;
    d.glossy_sigma = bsdf.sigma;
  }
  return d;
}

/// A light in the GPU layout: area lights get their area, disks a frame,
/// spot and directional lights their direction (and spots their cone) in
/// the edge slots (scene_layout.h LightData).
LightData compile_light(const Light& l) {
  LightData d{};
  d.intensity = l.intensity;
  d.radius = l.type == LightType::sphere ? l.radius : 0.0f;
  d.attenuation = l.attenuation;
  switch (l.type) {
  case LightType::point:
    d.position = l.position;
    d.type = LIGHT_POINT;
    break;
  case LightType::sphere:
    d.position = l.position;
    d.type = LIGHT_SPHERE;
    break;
  case LightType::quad:
    d.position = l.position;
    d.type = LIGHT_QUAD;
    d.edge_u = l.edge_u;
    d.edge_v = l.edge_v;
    d.area = glm::length(glm::cross(l.edge_u, l.edge_v));
    break;
  case LightType::disk: {
    d.position = l.position;
    d.type = LIGHT_DISK;
    glm::vec3 n = glm::normalize(l.normal);
    glm::vec3 t = glm::normalize(std::fabs(n.x) > 0.9f ? glm::cross(n, glm::vec3(0, 1, 0))
                                                       : glm::cross(n, glm::vec3(1, 0, 0)));
    glm::vec3 b = glm::cross(n, t);
    d.edge_u = l.radius * t;
    d.edge_v = l.radius * b;
    d.area = float(M_PI) * l.radius * l.radius;
    break;
  }
  case LightType::spot:
    d.position = l.position;
    d.type = LIGHT_SPOT;
    d.edge_u = glm::normalize(l.direction);
    d.cos_inner = l.cos_inner;
    d.cos_outer = l.cos_outer;
    d.falloff_exponent = l.spot_exponent;
    break;
  case LightType::directional:
    d.type = LIGHT_DIRECTIONAL;
    d.edge_u = glm::normalize(l.direction);
    break;
  }
  return d;
}

/// Rows of the 3x4 part of an affine matrix.
void store_rows(const glm::mat4& m, vec4 rows[3]) {
  for (int r = 0; r < 3; ++r) rows[r] = vec4(m[0][r], m[1][r], m[2][r], m[3][r]);
}

/// One tree's share of an AccelStats (two passes over its nodes).
struct TreeStats {
  double sah_cost = 0;
  std::vector<uint32_t> leaf_sizes;
};
TreeStats tree_stats(const bvh::Bvh& tree) {
  return {bvh::sah_cost(tree), bvh::leaf_size_histogram(tree)};
}

void add_stats(AccelStats& into, const bvh::Bvh& tree, const TreeStats& stats, size_t gpu_nodes,
               uint32_t node_depth) {
  into.nodes += uint32_t(gpu_nodes);
  into.depth = std::max(into.depth, tree.depth);
  into.node_depth = std::max(into.node_depth, node_depth);
  into.sah_cost += stats.sah_cost;
  const std::vector<uint32_t>& h = stats.leaf_sizes;
  if (into.leaf_sizes.size() < h.size()) into.leaf_sizes.resize(h.size(), 0);
  for (size_t i = 0; i < h.size(); ++i) into.leaf_sizes[i] += h[i];
}

/// Runs task(0) .. task(count - 1) on up to `threads` threads (the calling
/// one among them), each task taken from a shared counter by the next thread
/// free. The tasks write disjoint outputs, so the result never depends on
/// which thread ran which.
template <class F> void run_tasks(uint32_t threads, uint32_t count, const F& task) {
  std::atomic<uint32_t> next{0};
  auto worker = [&] {
    for (uint32_t i = next++; i < count; i = next++) task(i);
  };
  std::vector<std::future<void>> others;
  for (uint32_t t = 1; t < std::min(threads, count); ++t)
    others.push_back(std::async(std::launch::async, worker));
  worker();
  for (std::future<void>& o : others) o.get();
}

/// [0, n) cut into `chunks` near-equal pieces: the c-th piece's start.
size_t chunk_start(size_t n, uint32_t chunks, uint32_t c) { return n * c / chunks; }

/// Appends mesh m's BLAS, its triangles in leaf order and, if it has them,
/// their vertex colours in the same order.
///
/// Time goes to the builder and to writing ~110 bytes per triangle into
/// fresh memory, so: the builder takes the triangles themselves (no list of
/// boxes), every array is written once, in place (`out`'s are reserved for
/// every mesh in huge pages by compile_meshes; the BLAS array grows beside them),
/// and the 4-wide GPU layout (numbered in one pass beside the arrays'
/// growth, then written in blocks, in place), the statistics and chunks of
/// the leaf-order copy are tasks that the threads take in turn (bench/README.md, "The BLAS builder
/// against Embree's medium build"; Wald 2007's builder is the rest).
MeshData compile_mesh(const Mesh& mesh, const AccelOptions& accel, uint32_t threads,
                      SceneBuffers& out) {
  const bool has_normals = !mesh.normals.empty();
  const bool has_uvs = !mesh.uvs.empty();
  const bool has_colors = !mesh.colors.empty();
  if (has_colors && mesh.colors.size() != mesh.positions.size())
    throw InputError("mesh '" + mesh.name + "' has " + std::to_string(mesh.colors.size()) +
                     " vertex colours for " + std::to_string(mesh.positions.size()) + " vertices");
  bvh::Bvh tree = bvh::build_triangle_bvh(mesh.positions, mesh.triangles,
                                          {.max_leaf_size = accel.blas_leaf_size, .threads = threads});
  const size_t n = mesh.triangles.size();
  const auto first_node = uint32_t(out.blas.size());
  const auto first_triangle = uint32_t(out.triangles.size());
  const auto first_color = uint32_t(out.colors.size());
  const bool parallel = n >= (1u << 16) && threads > 1;
  // the 4-wide layout is numbered (one pass from the root down, ~15 ms for
  // 2M triangles) and the BLAS array grown to its size beside the other two
  // arrays: growing is zeroing fresh memory, ~100 ms for the terrain's BLAS,
  // which on the numbering's task path cost that much more (the three
  // arrays grown, zeroed in their reserved room, two at a time)
  bvh::Bvh4LayoutWriter layout(tree);
  run_tasks(parallel ? 2 : 1, 3, [&](uint32_t task) {
    if (task == 0) {
      layout.number();
      if (out.blas.empty()) reserve_huge(out.blas, layout.size()); // core/huge_pages.h
      out.blas.resize(first_node + layout.size());
    } else if (task == 1) {
      out.attributes.resize(first_triangle + n);
    } else {
      out.triangles.resize(first_triangle + n);
    }
  });
  if (has_colors) out.colors.resize(first_color + n);

  // triangles and attributes in leaf order, a chunk of the order per task
  auto copy = [&](size_t begin, size_t end) {
    TriangleData* triangles = out.triangles.data() + first_triangle;
    TriangleAttributes* attributes = out.attributes.data() + first_triangle;
    TriangleColors* colors = has_colors ? out.colors.data() + first_color : nullptr;
    for (size_t i = begin; i < end; ++i) {
      // the reads are scattered over the mesh: prefetch the triangle 64 ahead
      // and the vertices of the one 16 ahead (bench/README.md: the copy's CPU
      // time 51-60 ms without, 31-40 ms with, on the 2M terrain)
      if (i + 64 < end) __builtin_prefetch(&mesh.triangles[tree.order[i + 64]]);
      if (i + 16 < end) {
        const glm::uvec3 ahead = mesh.triangles[tree.order[i + 16]];
        for (int k = 0; k < 3; ++k) {
          __builtin_prefetch(&mesh.positions[ahead[k]]);
          if (has_normals) __builtin_prefetch(&mesh.normals[ahead[k]]);
          if (has_uvs) __builtin_prefetch(&mesh.uvs[ahead[k]]);
        }
      }
      const glm::uvec3 tri = mesh.triangles[tree.order[i]];
      triangles[i] = {v4(mesh.positions[tri.x]), v4(mesh.positions[tri.y]),
                      v4(mesh.positions[tri.z])};
      glm::vec3 nv[3] = {glm::vec3(0), glm::vec3(0), glm::vec3(0)};
      glm::vec2 uv[3] = {glm::vec2(0), glm::vec2(0), glm::vec2(0)};
      for (int k = 0; k < 3; ++k) {
        if (has_normals) nv[k] = mesh.normals[tri[k]];
        if (has_uvs) uv[k] = mesh.uvs[tri[k]];
      }
      attributes[i] = {nv[0], uv[0].x, nv[1], uv[0].y, nv[2], uv[1].x, uv[1].y, uv[2].x, uv[2].y, 0};
      if (colors) colors[i] = {mesh.colors[tri.x], mesh.colors[tri.y], mesh.colors[tri.z]};
    }
  };
  // the mesh's box, as grown triangle by triangle in index order, which keeps
  // the first of equal values: the root's box (grown keeping the last)
  // unless a bound is a zero, whose sign may differ, or NaN; then a pass, a
  // chunk per task merged in order
  const bvh::Bounds3 root = tree.nodes.empty() ? bvh::Bounds3{} : tree.nodes[0].bounds;
  bool exact_root = true;
  for (int a = 0; a < 3; ++a)
    for (float v : {root.min[a], root.max[a]}) exact_root = exact_root && v != 0 && v == v;
  auto box = [&](size_t begin, size_t end) {
    bvh::Bounds3 b;
    for (size_t i = begin; i < end; ++i)
      for (int k = 0; k < 3; ++k) b.grow(mesh.positions[mesh.triangles[i][k]]);
    return b;
  };
  // tasks: the statistics (one pass in order), the chunks of the copy and
  // of the box, then the layout's blocks, written in place with the scene's
  // offsets
  const uint32_t chunks = parallel ? 4 * threads : 1;
  std::vector<bvh::Bounds3> boxes(exact_root ? 0 : chunks);
  const uint32_t first_block = 1 + chunks + uint32_t(boxes.size());
  TreeStats stats;
  run_tasks(parallel ? threads : 1, first_block + layout.blocks(), [&](uint32_t task) {
    if (task == 0) {
      stats = tree_stats(tree);
    } else if (task < 1 + chunks) {
      copy(chunk_start(n, chunks, task - 1), chunk_start(n, chunks, task));
    } else if (task < first_block) {
      const uint32_t c = task - 1 - chunks;
      boxes[c] = box(chunk_start(n, chunks, c), chunk_start(n, chunks, c + 1));
    } else {
      layout.write(task - first_block, out.blas.data() + first_node, first_node, first_triangle);
    }
  });
  add_stats(out.blas_stats, tree, stats, layout.size(), layout.depth());
  bvh::Bounds3 all = exact_root ? root : bvh::Bounds3{};
  for (const bvh::Bounds3& b : boxes) all.grow(b);

  MeshData data{};
  data.first_node = first_node;
  data.first_triangle = first_triangle;
  data.triangle_count = uint32_t(n);
  data.has_normals = has_normals ? 1 : 0;
  data.bounds_min = v4(all.min);
  data.bounds_max = v4(all.max);
  data.first_color = has_colors ? first_color : VERTEX_COLORS_NONE;
  return data;
}

/// Every mesh's BLAS (compile_mesh), with the arrays that hold every mesh's
/// triangles reserved once, in huge pages (core/huge_pages.h), so that
/// nothing is copied while they grow.
void compile_meshes(const Scene& scene, const AccelOptions& accel, SceneBuffers& out) {
  size_t triangles = 0, colored = 0;
  for (const Mesh& mesh : scene.meshes) {
    triangles += mesh.triangles.size();
    if (!mesh.colors.empty()) colored += mesh.triangles.size();
  }
  reserve_huge(out.triangles, out.triangles.size() + triangles);
  reserve_huge(out.attributes, out.attributes.size() + triangles);
  reserve_huge(out.colors, out.colors.size() + colored);
  const uint32_t threads =
      accel.threads ? accel.threads : std::max(1u, std::thread::hardware_concurrency());
  for (const Mesh& mesh : scene.meshes) out.meshes.push_back(compile_mesh(mesh, accel, threads, out));
}

} // namespace

void check_focus_resolved(const SceneBuffers& scene) {
  const CameraData& camera = scene.globals.camera;
  if (camera.aperture_radius > 0 && !(camera.focus_distance > 0))
    throw RuntimeError("the thin lens has no focus distance: autofocus it first "
                       "(cpu::resolve_autofocus, which app::make_renderer calls once)");
}

bool uses_single_sided(const SceneBuffers& scene) {
  for (const MaterialData& m : scene.materials)
    if (m.single_sided != 0) return true;
  return false;
}

bool uses_alpha_mask(const SceneBuffers& scene) {
  for (const MaterialData& m : scene.materials)
    if (m.alpha_cutoff != 0) return true;
  return false;
}

float pixel_filter_radius(const RenderSettings& settings) {
  if (settings.filter_radius) return *settings.filter_radius;
  switch (settings.filter) {
  case PixelFilter::box: return 0.5f;
  case PixelFilter::tent: return 1.0f;
  case PixelFilter::gaussian: return 1.5f;
  }
  return 0.5f;
}

CameraData compile_camera(const Camera& camera, uint32_t width, uint32_t height) {
  float aspect = float(width) / float(height);
  bool orthographic = camera.model == CameraModel::orthographic;
  // a window (CENG795 NearPlane, or an orthographic film in world units):
  // its half-size, and its centre's shift off the view axis in half-sizes
  // (shift_right, shift_up)
  glm::vec2 half_size(0), shift(0);
  if (camera.model == CameraModel::window || orthographic) {
    const glm::vec4& w = camera.window; // left, right, bottom, top
    half_size = glm::vec2(w.y - w.x, w.w - w.z) * 0.5f;
    shift = glm::vec2((w.y + w.x) / (w.y - w.x), (w.w + w.z) / (w.w - w.z));
  } else {
    half_size = tan_half_fov(camera, aspect);
  }
  glm::vec3 forward = glm::normalize(camera.forward);
  glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
  glm::vec3 up = glm::cross(right, forward);
  CameraData data{};
  data.origin = camera.position;
  data.forward = forward;
  data.right = right * half_size.x;
  data.shift_right = shift.x;
  data.up = up * half_size.y;
  data.shift_up = shift.y;
  data.aperture_radius = camera.aperture_radius;
  data.focus_distance = camera.focus_distance.value_or(0.0f);
  data.projection = orthographic ? CAMERA_ORTHOGRAPHIC : CAMERA_PERSPECTIVE;
  return data;
}

SceneBuffers compile_scene(const Scene& scene, const RenderSettings& settings,
                           const AccelOptions& accel) {
  return compile_scene(scene, scene.camera, settings, accel);
}

SceneBuffers compile_scene(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                           const AccelOptions& accel) {
  SceneBuffers out;
  if (settings.textures) compile_textures(scene, out);
  for (const Material& m : scene.materials) out.materials.push_back(compile_material(m, settings.integrator == Integrator::path));
  for (const Light& l : scene.lights) out.lights.push_back(compile_light(l));

  // one BLAS per mesh
  auto start = Clock::now();
  compile_meshes(scene, accel, out);
  out.blas_stats.build_ms = ms_since(start);

  // one instance per shape, with its world bounds (a moving one's over the
  // shutter interval; with motion blur off every ray is at shutter open);
  // planes have none: they go after the TLAS's instances (unbounded_count)
  std::vector<InstanceData> instances, unbounded;
  std::vector<uint32_t> bounded_shapes, unbounded_shapes; // their Scene::shapes indices
  std::vector<bvh::Bounds3> world_bounds;
  float time_open = std::clamp(settings.shutter_open, 0.0f, 1.0f);
  float time_close =
      settings.motion_blur ? std::clamp(settings.shutter_close, 0.0f, 1.0f) : time_open;
  for (const Shape& s : scene.shapes) {
    auto shape_index = uint32_t(&s - scene.shapes.data());
    InstanceData inst{};
    std::optional<MotionData> motion = shape_motion(s);
    if (motion) {
      vec4* to_world = inst.object_to_world;
      vec4* to_object = inst.world_to_object;
      cpu::motion_object_to_world(*motion, time_open, to_world[0], to_world[1], to_world[2]);
      cpu::motion_world_to_object(*motion, time_open, to_object[0], to_object[1], to_object[2]);
    } else {
      store_rows(s.transform, inst.object_to_world);
      store_rows(glm::inverse(s.transform), inst.world_to_object);
    }
    bvh::Bounds3 object;
    if (s.type == ShapeType::mesh) {
      const MeshData& m = out.meshes.at(size_t(s.mesh));
      object.grow(glm::vec3(m.bounds_min));
      object.grow(glm::vec3(m.bounds_max));
      inst.type = INSTANCE_MESH;
      inst.index = uint32_t(s.mesh);
      inst.material = uint32_t(s.material);
      inst.motion = MOTION_NONE;
    } else if (s.type == ShapeType::plane) {
      inst.type = INSTANCE_SHAPE;
      inst.index = uint32_t(out.shapes.size());
      inst.material = uint32_t(s.material);
      inst.motion = MOTION_NONE;
      out.shapes.push_back(shape_data(s));
    } else {
      ShapeData data = shape_data(s);
      auto [lo, hi] = bvh::shape_object_bounds(data);
      object.grow(lo);
      object.grow(hi);
      inst.type = INSTANCE_SHAPE;
      inst.index = uint32_t(out.shapes.size());
      inst.material = uint32_t(s.material);
      inst.motion = MOTION_NONE;
      out.shapes.push_back(data);
    }
    if (motion) {
      inst.motion = uint32_t(out.motions.size());
      out.motions.push_back(*motion);
    }
    if (s.type == ShapeType::plane) {
      // an infinite plane has no area to sample: it may not emit (the JSON
      // reader refuses it with the path; this guards every other road in)
      if (s.material != invalid_id && scene.materials.at(size_t(s.material)).emission != glm::vec3(0))
        throw InputError("shape " + std::to_string(shape_index) + " is a plane with the emissive material " +
                         std::to_string(s.material) + ": an infinite plane cannot be an emitter");
      unbounded.push_back(inst);
      unbounded_shapes.push_back(shape_index);
      continue;
    }
    instances.push_back(inst);
    bounded_shapes.push_back(shape_index);
    // the corners' transform rounds; the shaders transform the ray instead,
    // so widen the box by a few ulps of its size lest a touching ray be culled
    bvh::Bounds3 world = motion ? motion_bounds(*motion, object, time_open, time_close)
                                : bvh::transform_bounds(s.transform, object);
    glm::vec3 pad = 1e-6f * (glm::abs(world.min) + glm::abs(world.max) + world.extent());
    world.min -= pad;
    world.max += pad;
    world_bounds.push_back(world);
  }

  // the TLAS, one instance per leaf; instances stored in leaf order
  start = Clock::now();
  bvh::Bvh tlas = bvh::build_bvh(world_bounds, {.max_leaf_size = 1, .threads = accel.threads});
  for (uint32_t i : tlas.order) {
    out.instances.push_back(instances[i]);
    out.instance_shapes.push_back(bounded_shapes[i]);
  }
  out.instances.insert(out.instances.end(), unbounded.begin(), unbounded.end());
  out.instance_shapes.insert(out.instance_shapes.end(), unbounded_shapes.begin(), unbounded_shapes.end());
  out.tlas = bvh::to_gpu_layout(tlas);
  out.tlas_stats.build_ms = ms_since(start);
  add_stats(out.tlas_stats, tlas, tree_stats(tlas), out.tlas.size(), tlas.depth);

  // a stack entry per level of the (binary) TLAS for the farther child and
  // up to two pending instances, then up to three per level of a 4-wide
  // BLAS (its farther children hit; the nearest is visited next)
  // (rounded up to 16s: each size is a pipeline variant to compile)
  uint32_t needed = 3 * out.tlas_stats.depth + 3 * out.blas_stats.node_depth + 2;
  out.stack_size = (needed + 15) / 16 * 16;
  if (out.stack_size > MAX_STACK_SIZE)
    throw RuntimeError("the scene's BVHs are too deep for the kernels' traversal stack (" +
                       std::to_string(out.stack_size) + " entries needed, " +
                       std::to_string(MAX_STACK_SIZE) + " available)");

  SceneGlobals& g = out.globals;
  g.camera = compile_camera(camera, settings.width, settings.height);
  if (!settings.depth_of_field) g.camera.aperture_radius = g.camera.focus_distance = 0; // a pinhole, same projection
  const Background& bg = scene.background;
  bool gradient = bg.type == BackgroundType::gradient;
  g.background_a = v4(gradient ? bg.top : bg.color);
  g.background_b = v4(gradient ? bg.bottom : bg.color);
  g.ambient_light = v4(scene.ambient_light);
  g.width = settings.width;
  g.height = settings.height;
  g.background_type = background_type(bg);
  g.seed = settings.seed;
  g.instance_count = uint32_t(instances.size());
  g.unbounded_count = uint32_t(unbounded.size());
  g.light_count = uint32_t(out.lights.size());
  g.material_count = uint32_t(out.materials.size());
  g.triangle_count = uint32_t(out.triangles.size());
  if (settings.max_depth > MAX_RAY_DEPTH)
    throw InputError("max_depth " + std::to_string(settings.max_depth) + " is more than the " +
                     std::to_string(MAX_RAY_DEPTH) + " the kernels trace");
  uint32_t aa = settings.aa == AaMode::grid ? AA_GRID : settings.aa == AaMode::none ? AA_NONE : AA_JITTER;
  uint32_t filter = settings.filter == PixelFilter::tent       ? PIXEL_FILTER_TENT
                    : settings.filter == PixelFilter::gaussian ? PIXEL_FILTER_GAUSSIAN
                                                               : PIXEL_FILTER_BOX;
  g.spp = settings.spp;
  g.max_depth = settings.max_depth;
  g.aa = aa;
  g.pixel_filter = filter;
  if (settings.light_samples > MAX_LIGHT_SAMPLES)
    throw InputError("soft shadow samples " + std::to_string(settings.light_samples) +
                     " are more than the " + std::to_string(MAX_LIGHT_SAMPLES) + " the kernels take");
  if (settings.glossy_samples > MAX_GLOSSY_SAMPLES)
    throw InputError("glossy samples " + std::to_string(settings.glossy_samples) +
                     " are more than the " + std::to_string(MAX_GLOSSY_SAMPLES) + " the kernels take");
  g.light_samples = settings.light_samples;
  g.glossy_samples = settings.glossy_samples;
  g.textures_on = settings.textures ? 1 : 0;
  g.background_texture = background_texture(bg, settings.textures);
  // the heatmap's full scale: three nodes per level of both trees (the
  // BLAS's 4-wide levels)
  float heatmap_scale = float(std::max(8u, 3 * (out.tlas_stats.depth + out.blas_stats.node_depth)));
  g.shadow_epsilon = settings.shadow_epsilon;
  g.heatmap_scale = heatmap_scale;
  g.filter_radius = pixel_filter_radius(settings);
  g.filter_sigma = settings.gaussian_sigma;
  float close = settings.motion_blur ? settings.shutter_close : settings.shutter_open;
  g.shutter_open = settings.shutter_open;
  g.shutter_close = close;
  g.emitter_count = 0;
  g.rr_depth = settings.rr_depth;
  g.sample_environment = 0;
  g.shade_exits = settings.shade_exits ? 1u : 0u;
  g.radiance_clamp = settings.clamp;
  if (settings.integrator == Integrator::path) {
    // the radius of a sphere about the scene's bounds (directional lights'
    // power; planes, unbounded, do not count: a scene of planes alone takes
    // radius 1, lest a directional light get no power and no samples)
    bvh::Bounds3 all;
    for (const bvh::Bounds3& b : world_bounds) all.grow(b);
    float radius = !world_bounds.empty() ? 0.5f * glm::length(all.extent()) : unbounded.empty() ? 0.0f : 1.0f;
    compile_emitters(scene, out, radius);
    // the background as a light for NEE, unless it is black
    bool black = g.background_type <= BACKGROUND_GRADIENT && g.background_a == vec4(0) &&
                 g.background_b == vec4(0);
    if (!black) {
      EnvironmentDistribution env = build_scene_environment(out);
      out.environment = env.data;
      out.env_cdf = std::move(env.cdf);
      g.sample_environment = 1;
    }
  }
  // the Whitted integrator samples the emissive surfaces as area lights
  // (lights.glsl's sample_light serves `lights`); none: the code is compiled out
  else if (settings.integrator == Integrator::whitted)
    compile_emitters(scene, out, 0.0f, EmitterTable::whitted);
  else out.instance_emitters.assign(out.instances.size(), EMITTER_NONE);
  return out;
}

} // namespace vkray
