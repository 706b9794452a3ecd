// wide_raycast.cpp — see wide_raycast.h.
#include "wide_raycast.h"

#include <algorithm>

#include "bench_common.h"
#include "core/error.h"
#include "gpu/vk_check.h"
#include "gpu/shader_registry.h"
#include "gpu_raycast.h"
#include "shaders/raycast_wide_layout.h"

namespace vkray::bench {

namespace {

/// A whole R32G32B32A32_UINT view of `buffer` (as gpu_scene.cpp makes the
/// scene's); throws when the device's maxTexelBufferElements is too small.
gpu::Handle<VkBufferView> whole_texel_view(gpu::Context& context, const gpu::Buffer& buffer) {
  const VkDeviceSize max_bytes =
      VkDeviceSize(context.properties().limits.maxTexelBufferElements) * 16;
  if (buffer.size() > max_bytes)
    throw RuntimeError("wide BVH benchmark: " + buffer.name() + " has more texels than " +
                       context.device_name() + "'s maxTexelBufferElements");
  VkBufferViewCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
  info.buffer = buffer.handle();
  info.format = VK_FORMAT_R32G32B32A32_UINT;
  info.offset = 0;
  info.range = buffer.allocated_size() / 16 * 16;
  VkBufferView view = VK_NULL_HANDLE;
  VK_CHECK(vkCreateBufferView(context.device(), &info, nullptr, &view));
  return gpu::Handle<VkBufferView>(context.device(), view);
}

const char* format_name(WideFormat format) {
  switch (format) {
    case WideFormat::bvh4: return "BVH4";
    case WideFormat::bvh4_stack_distances: return "BVH4, stack distances";
    case WideFormat::bvh8: return "BVH8";
    case WideFormat::bvh4_quantized: return "BVH4, quantized";
    case WideFormat::bvh4_inline_leaves: return "BVH4, leaves inline";
  }
  return "?";
}

gpu::ComputePipelineDesc wide_desc(WideFormat format, bool any_hit, uint32_t stack_size,
                                   bool count = false) {
  gpu::ComputePipelineDesc desc;
  desc.name = std::string("raycast_wide_bench (") + format_name(format) +
              (any_hit ? ", any hit)" : ", closest hit)");
  desc.spirv = shader_spirv("raycast_wide_bench");
  if (desc.spirv.empty()) throw RuntimeError("no embedded SPIR-V for kernel 'raycast_wide_bench'");
  desc.buffer_count = WIDE_BUFFER_COUNT;
  desc.texel_buffer_count = WIDE_TEXEL_BINDING_COUNT;
  desc.texel_buffer_first = BINDING_WIDE_NODE_TEXELS;
  desc.push_constant_size = sizeof(PushConstants);
  desc.specialization = {{SPEC_WIDE_WIDTH, format == WideFormat::bvh8 ? 8u : 4u},
                         {SPEC_WIDE_ANY_HIT, any_hit ? 1u : 0u},
                         {SPEC_WIDE_STACK_SIZE, stack_size},
                         {SPEC_WIDE_STACK_DISTANCES,
                          format == WideFormat::bvh4_stack_distances ? 1u : 0u},
                         {SPEC_WIDE_QUANTIZED, format == WideFormat::bvh4_quantized ? 1u : 0u},
                         {SPEC_WIDE_COUNT, count ? 1u : 0u},
                         {SPEC_WIDE_INLINE_LEAVES,
                          format == WideFormat::bvh4_inline_leaves ? 1u : 0u}};
  return desc;
}

} // namespace

WideRaycaster::WideRaycaster(gpu::Context& context, const SceneBuffers& scene, const Bvh4& bvh4,
                             const std::vector<Bvh4QuantizedNode>& bvh4_quantized,
                             const Bvh8& bvh8, size_t max_rays)
    : context_(&context), scene_(context, scene),
      bvh4_nodes_(gpu::Buffer::from_vector_with_device_address(context, "BVH4 nodes", bvh4.nodes)),
      bvh4_quantized_nodes_(gpu::Buffer::from_vector_with_device_address(
          context, "quantized BVH4 nodes", bvh4_quantized)),
      bvh8_nodes_(gpu::Buffer::from_vector_with_device_address(context, "BVH8 nodes", bvh8.nodes)),
      bvh8_triangles_(gpu::Buffer::from_vector_with_device_address(context, "BVH8 triangles",
                                                                   bvh8.triangles)),
      bvh8_order_(bvh8.order),
      rays_(context, "wide bench rays", std::max<size_t>(max_rays, 1) * sizeof(BenchRay)),
      results_(context, "wide bench results", std::max<size_t>(max_rays, 1) * sizeof(BenchResult)),
      timer_(context) {
  if (scene.instances.size() != 1 || scene.instances[0].type != INSTANCE_MESH ||
      scene.meshes.size() != 1)
    throw RuntimeError("wide BVH benchmark: the scene must be one mesh instance");
  bvh4_view_ = whole_texel_view(context, bvh4_nodes_);
  bvh4_quantized_view_ = whole_texel_view(context, bvh4_quantized_nodes_);
  bvh8_view_ = whole_texel_view(context, bvh8_nodes_);
  bvh8_triangles_view_ = whole_texel_view(context, bvh8_triangles_);
  buffers_ = scene_.bindings();
  buffers_.push_back(&rays_);
  buffers_.push_back(&results_);
  // a BVH4 node pushes at most three children, a BVH8 node one group
  stacks_[0] = 3 * bvh4.depth + 1;
  stacks_[1] = bvh8.depth + 1;
  const PushConstants none = no_rays();
  for (WideFormat format : {WideFormat::bvh4, WideFormat::bvh4_stack_distances, WideFormat::bvh8,
                            WideFormat::bvh4_quantized, WideFormat::bvh4_inline_leaves}) {
    for (bool any_hit : {false, true}) {
      uint32_t stack = stacks_[format == WideFormat::bvh8 ? 1 : 0];
      pipelines_.emplace_back(context, wide_desc(format, any_hit, stack));
      gpu::ComputePipeline& pipeline = bound(format, any_hit);
      auto start = Clock::now();
      context_->submit_and_wait(
          [&](VkCommandBuffer cmd) { pipeline.record_dispatch(cmd, none, 1, 1, 1); });
      first_dispatch_ms_[size_t(format)][any_hit] = ms_since(start);
    }
  }
}

gpu::ComputePipeline& WideRaycaster::bound(WideFormat format, bool any_hit, bool count) {
  gpu::ComputePipeline* p = nullptr;
  if (count) {
    auto key = std::make_pair(format, any_hit);
    auto it = counting_.find(key);
    if (it == counting_.end()) {
      uint32_t stack = stacks_[format == WideFormat::bvh8 ? 1 : 0];
      it = counting_.emplace(key, gpu::ComputePipeline(*context_, wide_desc(format, any_hit, stack,
                                                                            true))).first;
    }
    p = &it->second;
  } else {
    p = &pipelines_.at(size_t(format) * 2 + (any_hit ? 1 : 0));
  }
  gpu::ComputePipeline& pipeline = *p;
  pipeline.bind_buffers(buffers_);
  // the BVH4 indexes the scene's triangles; the BVH8 its own copy in its leaf order
  VkBufferView triangles = format == WideFormat::bvh8 ? bvh8_triangles_view_.get()
                                                      : scene_.texel_views()[2];
  VkBufferView nodes = format == WideFormat::bvh8             ? bvh8_view_.get()
                       : format == WideFormat::bvh4_quantized ? bvh4_quantized_view_.get()
                                                              : bvh4_view_.get();
  pipeline.bind_texel_buffers(std::vector<VkBufferView>{nodes, triangles, scene_.texel_views()[1]});
  return pipeline;
}

void WideRaycaster::upload_rays(const std::vector<BenchRay>& rays) {
  if (rays.size() * sizeof(BenchRay) > rays_.size())
    throw RuntimeError("WideRaycaster: " + std::to_string(rays.size()) +
                       " rays exceed the buffers made for " +
                       std::to_string(rays_.size() / sizeof(BenchRay)));
  rays_.upload(rays);
  ray_count_ = rays.size();
}

double WideRaycaster::trace(WideFormat format, bool any_hit) {
  return dispatch(bound(format, any_hit));
}

std::pair<double, double> WideRaycaster::work_per_ray(WideFormat format, bool any_hit) {
  dispatch(bound(format, any_hit, true));
  std::vector<BenchResult> out = results_.download_vector<BenchResult>(ray_count_);
  double nodes = 0, triangles = 0;
  for (const BenchResult& r : out) nodes += r.instance & 0xffffu, triangles += r.instance >> 16;
  double n = double(std::max<size_t>(out.size(), 1));
  return {nodes / n, triangles / n};
}

double WideRaycaster::dispatch(gpu::ComputePipeline& pipeline) {
  return timed_raycast(*context_, timer_, pipeline, scene_.counters(), ray_count_);
}

std::vector<BenchResult> WideRaycaster::results(WideFormat format) const {
  std::vector<BenchResult> out = results_.download_vector<BenchResult>(ray_count_);
  if (format == WideFormat::bvh8)
    for (BenchResult& r : out)
      if (r.hit) r.primitive = bvh8_order_.at(r.primitive);
  return out;
}

} // namespace vkray::bench
