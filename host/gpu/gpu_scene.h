// gpu_scene.h — SceneBuffers uploaded to the device: the storage buffers
// bound at BINDING_* and the ones reached by device address.
#pragma once

#include <vector>

#include "gpu/buffer.h"
#include "gpu/context.h"
#include "render/scene_buffers.h"

namespace vkray::gpu {

/// Owns the scene's buffers on one Context (which must outlive it).
class GpuScene {
public:
  /// Uploads every array of `scene`; the film buffer holds width x height
  /// vec4s, the AOV film AOV_FILM_STRIDE times as many when `aovs` is set
  /// (else it is a placeholder the kernels never read).
  GpuScene(Context& context, const SceneBuffers& scene, bool aovs = false);

  /// The buffers for bindings 0 .. BINDING_COUNT - 1, in BINDING_* order,
  /// from a table keyed by BINDING_* (gpu_scene.cpp).
  std::vector<const Buffer*> bindings() const;
  struct Binding; ///< a row of that table
  /// The buffers the kernels reach by device address (SceneGlobals' *_address).
  struct Addresses {
    const Buffer &blas, &triangles, &attributes, &colors, &tlas, &instances, &shapes, &meshes,
        &materials, &lights, &motions, &emitters, &instance_emitters, &texels, &textures,
        &counters;
  };
  Buffer& film() { return film_; }
  Buffer& counters() { return counters_; }
  Buffer& aov_film() { return aov_film_; }
  /// Uploads the globals again with `camera` in them (the viewer's moves).
  void set_camera(const CameraData& camera);
  /// The texel buffer views for BINDING_BLAS_TEXELS .. BINDING_INSTANCE_EMITTER_TEXELS,
  /// in that order (R32G32B32A32_UINT; lib/scene_texels.glsl).
  std::vector<VkBufferView> texel_views() const {
    return {blas_view_.get(),      tlas_view_.get(),      triangles_view_.get(),
            instances_view_.get(), shapes_view_.get(),    meshes_view_.get(),
            materials_view_.get(), lights_view_.get(),    emitters_view_.get(),
            instance_emitters_view_.get()};
  }
  /// Whether every view covers its whole array (SPEC_NODE_TEXELS): false when
  /// one has more texels than the device's maxTexelBufferElements, and the
  /// kernels then read the arrays by device address.
  bool texel_views_whole() const { return texel_views_whole_; }

private:
  // by binding
  Buffer materials_, lights_, instances_, shapes_, meshes_, tlas_, film_;
  Buffer motions_, textures_, env_distribution_, emitters_, instance_emitters_, counters_;
  Buffer aov_film_;
  // by device address (their addresses go into the globals)
  Buffer blas_, triangles_, attributes_, colors_, texels_;
  SceneGlobals globals_data_; ///< what globals_ holds, device addresses included
  Buffer globals_;
  Handle<VkBufferView> blas_view_, tlas_view_, triangles_view_, instances_view_, shapes_view_,
      meshes_view_, materials_view_, lights_view_, emitters_view_, instance_emitters_view_;
  bool texel_views_whole_ = true;
};

} // namespace vkray::gpu
