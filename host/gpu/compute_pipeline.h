// compute_pipeline.h — ComputePipeline: one kernel, its buffers, its dispatch.
//
//   gpu::ComputePipeline whitted(ctx, {.name = "whitted",
//                                      .spirv = shader_spirv("whitted"),
//                                      .specialization = {{SPEC_WORKGROUP_SIZE, 8},
//                                      {SPEC_INTEGRATOR, 0}}, .buffer_count = BINDING_COUNT,
//                                      .push_constant_size = sizeof(PushConstants)});
//   whitted.bind_buffers({&globals, &materials, &lights, &shapes, &triangles, &film});
//   ctx.submit_and_wait([&](VkCommandBuffer cmd) {
//     whitted.record_dispatch(cmd, push, groups_x, groups_y, 1);
//     gpu::compute_barrier(cmd); // before the next dispatch reads what this one wrote
//   });
//
// The kernel's interface is fixed: `buffer_count` storage buffers and
// `texel_buffer_count` uniform texel buffers at set 0, bindings 0 .. their sum
// - 1 (the texel buffers from texel_buffer_first on, the storage buffers
// around them), and one push-constant block.
//
// Compile time: creation_ms() is the time vkCreateComputePipelines took. Mesa
// 25's lavapipe only translates SPIR-V to NIR there (about 1 ms); LLVM compiles
// the kernel when its first dispatch executes, so the first submit pays the JIT
// (about 30 ms for a 10-line kernel, more for a megakernel) unless Mesa's disk
// cache (MESA_SHADER_CACHE_DIR) has it (then about 2 ms). Time the first
// submit to see it. Real GPU drivers compile in vkCreateComputePipelines.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/barrier.h"
#include "gpu/buffer.h"
#include "gpu/context.h"
#include "gpu/handle.h"

namespace vkray::gpu {

/// One specialization constant: `layout(constant_id = id) const uint x = ...;`.
/// 32 bits: pass a bool as 0/1, an int or float by its bit pattern.
struct SpecConstant {
  uint32_t id = 0;    ///< constant_id in the shader
  uint32_t value = 0; ///< its value
};

/// What a ComputePipeline is made of.
struct ComputePipelineDesc {
  std::string name;                         ///< for errors, validation messages and timings
  std::span<const uint32_t> spirv;          ///< the SPIR-V words; read during construction only
  std::vector<SpecConstant> specialization; ///< constants to set (others keep their defaults)
  uint32_t buffer_count = 0;        ///< storage buffers at set 0, bindings 0..buffer_count-1
                                    ///< (those from texel_buffer_first on after the texel buffers)
  uint32_t texel_buffer_count = 0;  ///< uniform texel buffers at bindings texel_buffer_first..
  uint32_t texel_buffer_first = ~0u; ///< their first binding; ~0u: after the storage buffers
  uint32_t push_constant_size = 0;  ///< bytes of the push-constant block (multiple of 4; 0 = none)
  std::string entry_point = "main"; ///< the kernel's entry point
};

/// A compute pipeline with its shader module, layouts, and one descriptor
/// set of storage buffers. Move-only; must not outlive its Context.
class ComputePipeline {
public:
  /// Builds the pipeline. Throws RuntimeError naming it when the SPIR-V is
  /// not SPIR-V, the push constants exceed the device limit, or Vulkan fails.
  ComputePipeline(Context& ctx, const ComputePipelineDesc& desc);

  /// Movable; a moved-from pipeline throws when used.
  ComputePipeline(ComputePipeline&&) noexcept = default;
  ComputePipeline& operator=(ComputePipeline&&) noexcept = default;
  /// Not copyable.
  ComputePipeline(const ComputePipeline&) = delete;
  ComputePipeline& operator=(const ComputePipeline&) = delete;
  /// Frees the pipeline and everything it owns.
  ~ComputePipeline() = default;

  /// Points binding i of the descriptor set at buffers[i]; there must be
  /// exactly buffer_count buffers, none null. Call it before recording a
  /// dispatch, and again whenever a buffer is replaced (not while a recorded
  /// command buffer that uses the set is waiting to be submitted).
  void bind_buffers(std::span<const Buffer* const> buffers);
  /// Points the texel buffer bindings (texel_buffer_first ..) at `views`;
  /// exactly texel_buffer_count of them, none null. As bind_buffers, before
  /// recording a dispatch.
  void bind_texel_buffers(std::span<const VkBufferView> views);
  /// bind_buffers({&a, &b, ...}).
  void bind_buffers(std::initializer_list<const Buffer*> buffers) {
    bind_buffers(std::span<const Buffer* const>(buffers.begin(), buffers.size()));
  }

  /// Records: bind the pipeline and the descriptor set, push `push_size`
  /// bytes of constants (must equal push_constant_size), dispatch
  /// groups_x * groups_y * groups_z workgroups. Throws RuntimeError when the
  /// buffers are not bound, the push size is wrong, or a count exceeds
  /// maxComputeWorkGroupCount.
  void record_dispatch(VkCommandBuffer cmd, const void* push_constants, uint32_t push_size,
                       uint32_t groups_x, uint32_t groups_y, uint32_t groups_z) const;
  /// record_dispatch with a push-constant struct.
  template <typename T>
  void record_dispatch(VkCommandBuffer cmd, const T& push_constants, uint32_t groups_x,
                       uint32_t groups_y, uint32_t groups_z) const {
    record_dispatch(cmd, &push_constants, static_cast<uint32_t>(sizeof(T)), groups_x, groups_y,
                    groups_z);
  }

  /// Milliseconds vkCreateComputePipelines took (on lavapipe, without the
  /// LLVM compile, which happens at the first dispatch; see above).
  double creation_ms() const { return creation_ms_; }
  /// The name given in the description.
  const std::string& name() const { return name_; }
  /// The VkPipeline; VK_NULL_HANDLE when the kernel is a shader object
  /// (VK_EXT_shader_object, the kernel cache's way: gpu/kernel_cache.h).
  VkPipeline pipeline() const { return pipeline_.get(); }
  /// True when the kernel came from the kernel cache (a driver binary).
  bool from_cache() const { return from_cache_; }
  /// The VkPipelineLayout (set 0 + push constants).
  VkPipelineLayout layout() const { return layout_.get(); }
  /// The descriptor set; VK_NULL_HANDLE when buffer_count is 0.
  VkDescriptorSet descriptor_set() const { return set_; }

private:
  Context* ctx_ = nullptr;
  std::string name_;
  uint32_t buffer_count_ = 0;
  uint32_t texel_buffer_count_ = 0;
  uint32_t texel_buffer_first_ = 0;
  /// The binding of storage buffer i (they step over the texel buffers).
  uint32_t buffer_binding(uint32_t i) const {
    return i < texel_buffer_first_ ? i : i + texel_buffer_count_;
  }
  uint32_t push_constant_size_ = 0;
  bool buffers_bound_ = false;
  bool texel_buffers_bound_ = false;
  double creation_ms_ = 0.0;
  Handle<VkShaderModule> module_;
  Handle<VkDescriptorSetLayout> set_layout_;
  Handle<VkPipelineLayout> layout_;
  Handle<VkPipeline> pipeline_;
  Handle<VkShaderEXT> shader_; ///< instead of pipeline_ where shader objects are on
  bool from_cache_ = false;
  void create_pipeline(const ComputePipelineDesc& desc, const VkSpecializationInfo& specialization);
  void create_shader_object(const ComputePipelineDesc& desc,
                            const VkSpecializationInfo& specialization,
                            const VkPushConstantRange& push_range);
  Handle<VkDescriptorPool> pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE; ///< freed with pool_
};

} // namespace vkray::gpu
