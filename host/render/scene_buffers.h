// scene_buffers.h — the scene in the GPU layout of shaders/shared/.
//
// compile_scene() turns the Scene model into flat arrays — instances, shapes,
// a TLAS over the instances and a BLAS per mesh, triangles in leaf order —
// that the GPU renderer uploads as they are and the CPU reference reads as
// they are.
#pragma once

#include <vector>

#include "scene/scene.h"
#include "shared/scene_layout.h"
#include "shared/environment_layout.h"
#include "shared/texture_layout.h"

namespace vkray {

/// How the acceleration structures are built.
struct AccelOptions {
  uint32_t blas_leaf_size = 4; ///< most triangles per BLAS leaf (TLAS leaves hold one instance)
  uint32_t threads = 0;        ///< builder threads; 0 = all
};

/// What was built, for `vkray info` and the benchmarks.
struct AccelStats {
  uint32_t nodes = 0;                 ///< GPU nodes (TLAS: binary inner nodes, BLAS: Bvh4Node)
  uint32_t depth = 0;                 ///< deepest built (binary) tree, leaves counted
  uint32_t node_depth = 0;            ///< GPU nodes on the deepest root-to-leaf path (BLAS: 4-wide)
  double sah_cost = 0;                ///< summed over the trees
  std::vector<uint32_t> leaf_sizes;   ///< leaves holding 1, 2, ... primitives
  double build_ms = 0;
};

/// Flat arrays, one per storage buffer binding (scene_layout.h BINDING_*).
struct SceneBuffers {
  SceneGlobals globals{};
  std::vector<MaterialData> materials;
  std::vector<LightData> lights;
  std::vector<InstanceData> instances;   ///< in TLAS leaf order
  std::vector<uint32_t> instance_shapes; ///< per instance: its index into Scene::shapes
  std::vector<ShapeData> shapes;         ///< analytic shapes in object space
  std::vector<MeshData> meshes;          ///< one per Scene::meshes entry
  std::vector<BvhNode> tlas;
  std::vector<Bvh4Node> blas;            ///< every mesh's 4-wide tree; refs are global
  std::vector<TriangleData> triangles;   ///< every mesh's triangles in BLAS leaf order
  std::vector<TriangleAttributes> attributes;
  std::vector<TriangleColors> colors;    ///< vertex colours of the meshes with them (MeshData.colors)
  std::vector<MotionData> motions;       ///< InstanceData.motion indexes these
  std::vector<TextureData> textures;     ///< MaterialData.textures and the background index these
  std::vector<uint32_t> texels;          ///< every image texture's texel words (texture_layout.h)
  EnvironmentData environment{};         ///< the path tracer's environment distribution (globals.sample_environment)
  std::vector<float> env_cdf;            ///< its CDFs, row bounds and cell pdfs (environment_layout.h)
  std::vector<EmitterData> emitters;     ///< what next-event estimation samples
  std::vector<uint32_t> instance_emitters; ///< per instance: its first emitter, or EMITTER_NONE
  uint32_t stack_size = 4;               ///< SPEC_STACK_SIZE the trees need
  AccelStats tlas_stats, blas_stats;

  uint32_t width() const { return globals.width; }
  uint32_t height() const { return globals.height; }
};

/// Throws RuntimeError when the camera has a lens but no focus distance: the
/// kernels read CameraData.focus_distance as it is (cpu::resolve_autofocus sets it,
/// which app::make_renderer calls once, in place).
void check_focus_resolved(const SceneBuffers& scene);

/// Whether some material has an alpha mask or blends (MaterialData.alpha_cutoff != 0):
/// SPEC_ALPHA_MASK.
bool uses_alpha_mask(const SceneBuffers& scene);

/// Whether some material is single-sided (MaterialData.single_sided):
/// SPEC_SINGLE_SIDED.
bool uses_single_sided(const SceneBuffers& scene);

/// The reconstruction filter's radius in pixels: the settings' or the
/// filter's default (box 0.5, tent 1, gaussian 1.5).
float pixel_filter_radius(const RenderSettings& settings);

/// The camera basis for an image of width x height pixels.
CameraData compile_camera(const Camera& camera, uint32_t width, uint32_t height);

/// Flattens `scene` for rendering with `settings` (the scene's own settings,
/// possibly overridden on the command line). Throws RuntimeError when a
/// tree is deeper than the kernels' largest stack (MAX_STACK_SIZE).
SceneBuffers compile_scene(const Scene& scene, const RenderSettings& settings,
                           const AccelOptions& accel = {});
/// The same with `camera` rendered instead of scene.camera (a camera chosen
/// or changed by the render configuration, render/render_config.h).
SceneBuffers compile_scene(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                           const AccelOptions& accel = {});

} // namespace vkray
