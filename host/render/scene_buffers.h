// scene_buffers.h — the scene in the GPU layout of shaders/shared/.
//
// compile_scene() turns the Scene model into flat arrays that the GPU
// renderer uploads as they are and that the CPU reference reads as they are.
#pragma once

#include <vector>

#include "scene/scene.h"
#include "shared/scene_layout.h"

namespace vkray {

/// Flat arrays, one per storage buffer binding (scene_layout.h BINDING_*).
struct SceneBuffers {
  SceneGlobals globals{};
  std::vector<MaterialData> materials;
  std::vector<LightData> lights;
  std::vector<ShapeData> shapes;       ///< meshes are split into SHAPE_TRIANGLE shapes
  std::vector<TriangleData> triangles;

  uint32_t width() const { return globals.image.x; }
  uint32_t height() const { return globals.image.y; }
};

/// The camera basis for an image of width x height pixels.
CameraData compile_camera(const Camera& camera, uint32_t width, uint32_t height);

/// Flattens `scene` for rendering with `settings` (the scene's own settings,
/// possibly overridden on the command line).
SceneBuffers compile_scene(const Scene& scene, const RenderSettings& settings);

} // namespace vkray
