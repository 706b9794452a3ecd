// gpu_scene.cpp — see gpu_scene.h.
#include "gpu/gpu_scene.h"

#include <algorithm>

#include "gpu/vk_check.h"
#include "render/environment.h"

namespace vkray::gpu {

namespace {

/// (lo, hi) of a 64-bit device address.
glm::uvec2 split_address(VkDeviceAddress a) { return {uint32_t(a), uint32_t(a >> 32)}; }

/// The globals with the device addresses of the large arrays.
SceneGlobals with_addresses(SceneGlobals globals, const GpuScene::Addresses& a) {
  globals.blas_address = split_address(a.blas.device_address());
  globals.triangles_address = split_address(a.triangles.device_address());
  globals.attributes_address = split_address(a.attributes.device_address());
  globals.colors_address = split_address(a.colors.device_address());
  globals.tlas_address = split_address(a.tlas.device_address());
  globals.instances_address = split_address(a.instances.device_address());
  globals.shapes_address = split_address(a.shapes.device_address());
  globals.meshes_address = split_address(a.meshes.device_address());
  globals.materials_address = split_address(a.materials.device_address());
  globals.lights_address = split_address(a.lights.device_address());
  globals.motions_address = split_address(a.motions.device_address());
  globals.emitters_address = split_address(a.emitters.device_address());
  globals.instance_emitters_address = split_address(a.instance_emitters.device_address());
  globals.texels_address = split_address(a.texels.device_address());
  globals.textures_address = split_address(a.textures.device_address());
  globals.counters_address = split_address(a.counters.device_address());
  return globals;
}

/// `words` padded with zeros to whole 16-byte texels, so that a texel view
/// (below) covers every one of them (each struct array is whole texels already).
std::vector<uint32_t> whole_texels(std::vector<uint32_t> words) {
  words.resize((words.size() + 3) / 4 * 4, 0u);
  return words;
}

/// An R32G32B32A32_UINT view of `buffer`, at most `max_texels` texels of it;
/// `whole` is cleared when that leaves part of the buffer out.
Handle<VkBufferView> texel_view(Context& context, const Buffer& buffer, bool& whole) {
  const VkDeviceSize max_bytes =
      VkDeviceSize(context.properties().limits.maxTexelBufferElements) * 16;
  VkBufferViewCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
  info.buffer = buffer.handle();
  info.format = VK_FORMAT_R32G32B32A32_UINT;
  info.offset = 0;
  info.range = std::min(buffer.allocated_size() / 16 * 16, max_bytes);
  if (info.range < buffer.size()) whole = false;
  VkBufferView view = VK_NULL_HANDLE;
  VK_CHECK(vkCreateBufferView(context.device(), &info, nullptr, &view));
  return Handle<VkBufferView>(context.device(), view);
}

} // namespace

GpuScene::GpuScene(Context& context, const SceneBuffers& scene, bool aovs)
    : materials_(Buffer::from_vector_with_device_address(context, "materials", scene.materials)),
      lights_(Buffer::from_vector_with_device_address(context, "lights", scene.lights)),
      instances_(Buffer::from_vector_with_device_address(context, "instances", scene.instances)),
      shapes_(Buffer::from_vector_with_device_address(context, "shapes", scene.shapes)),
      meshes_(Buffer::from_vector_with_device_address(context, "meshes", scene.meshes)),
      tlas_(Buffer::from_vector_with_device_address(context, "tlas", scene.tlas)),
      film_(context, "film", size_t(scene.width()) * scene.height() * sizeof(glm::vec4)),
      motions_(Buffer::from_vector_with_device_address(context, "motions", scene.motions)),
      textures_(Buffer::from_vector_with_device_address(context, "textures", scene.textures)),
      env_distribution_(Buffer::from_vector(context, "environment distribution",
                                            environment_buffer({scene.environment, scene.env_cdf}))),
      emitters_(Buffer::from_vector_with_device_address(context, "emitters", scene.emitters)),
      instance_emitters_(Buffer::from_vector_with_device_address(
          context, "instance emitters", whole_texels(scene.instance_emitters))),
      counters_(Buffer::with_device_address(context, "counters", COUNTER_WORDS * sizeof(uint32_t))),
      aov_film_(context, "aov film",
                aovs ? size_t(scene.width()) * scene.height() * AOV_FILM_STRIDE * sizeof(glm::vec4)
                     : 0),
      blas_(Buffer::from_vector_with_device_address(context, "blas", scene.blas)),
      triangles_(Buffer::from_vector_with_device_address(context, "triangles", scene.triangles)),
      attributes_(Buffer::from_vector_with_device_address(context, "triangle attributes",
                                                          scene.attributes)),
      colors_(Buffer::from_vector_with_device_address(context, "vertex colours", scene.colors)),
      texels_(Buffer::from_vector_with_device_address(context, "texels", scene.texels)),
      globals_data_(with_addresses(scene.globals,
                                   {blas_, triangles_, attributes_, colors_, tlas_, instances_,
                                    shapes_, meshes_, materials_, lights_, motions_, emitters_,
                                    instance_emitters_, texels_, textures_, counters_})),
      globals_(Buffer::from_vector(context, "globals", std::vector<SceneGlobals>{globals_data_})) {
  blas_view_ = texel_view(context, blas_, texel_views_whole_);
  tlas_view_ = texel_view(context, tlas_, texel_views_whole_);
  triangles_view_ = texel_view(context, triangles_, texel_views_whole_);
  instances_view_ = texel_view(context, instances_, texel_views_whole_);
  shapes_view_ = texel_view(context, shapes_, texel_views_whole_);
  meshes_view_ = texel_view(context, meshes_, texel_views_whole_);
  materials_view_ = texel_view(context, materials_, texel_views_whole_);
  lights_view_ = texel_view(context, lights_, texel_views_whole_);
  emitters_view_ = texel_view(context, emitters_, texel_views_whole_);
  instance_emitters_view_ = texel_view(context, instance_emitters_, texel_views_whole_);
  film_.fill_zero();
  counters_.fill_zero();
  aov_film_.fill_zero();
}

void GpuScene::set_camera(const CameraData& camera) {
  globals_data_.camera = camera;
  globals_.upload(&globals_data_, sizeof(globals_data_));
}

/// Each BINDING_* with the member bound there, in any order: a binding left
/// out, named twice or out of range fails to compile.
struct GpuScene::Binding {
  uint32_t binding;
  Buffer GpuScene::*buffer;
};

namespace {

template <size_t N>
constexpr bool covers_each_binding_once(const GpuScene::Binding (&table)[N]) {
  if (N != BINDING_COUNT) return false;
  for (uint32_t b = 0; b < BINDING_COUNT; ++b) {
    size_t count = 0;
    for (const GpuScene::Binding& row : table) count += row.binding == b;
    if (count != 1) return false;
  }
  return true;
}

} // namespace

std::vector<const Buffer*> GpuScene::bindings() const {
  static constexpr Binding table[] = {
      {BINDING_GLOBALS, &GpuScene::globals_},
      {BINDING_MATERIALS, &GpuScene::materials_},
      {BINDING_LIGHTS, &GpuScene::lights_},
      {BINDING_INSTANCES, &GpuScene::instances_},
      {BINDING_SHAPES, &GpuScene::shapes_},
      {BINDING_MESHES, &GpuScene::meshes_},
      {BINDING_TLAS, &GpuScene::tlas_},
      {BINDING_FILM, &GpuScene::film_},
      {BINDING_MOTIONS, &GpuScene::motions_},
      {BINDING_SCENE_TEXTURES, &GpuScene::textures_},
      {BINDING_ENV_DISTRIBUTION, &GpuScene::env_distribution_},
      {BINDING_EMITTERS, &GpuScene::emitters_},
      {BINDING_INSTANCE_EMITTERS, &GpuScene::instance_emitters_},
      {BINDING_COUNTERS, &GpuScene::counters_},
      {BINDING_AOV_FILM, &GpuScene::aov_film_},
  };
  static_assert(covers_each_binding_once(table), "one row per BINDING_*, each once");
  std::vector<const Buffer*> buffers(BINDING_COUNT);
  for (const Binding& row : table) buffers[row.binding] = &(this->*row.buffer);
  return buffers;
}

} // namespace vkray::gpu
