// compute_pipeline.cpp — shader module, layouts, pipeline, descriptor set, dispatch.
#include "gpu/compute_pipeline.h"

#include <algorithm>
#include <chrono>

#include <spdlog/spdlog.h>

#include "core/error.h"
#include "gpu/kernel_cache.h"
#include "gpu/vk_check.h"

namespace vkray::gpu {

namespace {

constexpr uint32_t spirv_magic = 0x07230203;

template <typename T> uint64_t handle_bits(T handle) { return reinterpret_cast<uint64_t>(handle); }

} // namespace

// ---- Creation ------------------------------------------------------------------------

ComputePipeline::ComputePipeline(Context& ctx, const ComputePipelineDesc& desc)
    : ctx_(&ctx), name_(desc.name), buffer_count_(desc.buffer_count),
      texel_buffer_count_(desc.texel_buffer_count),
      texel_buffer_first_(std::min(desc.texel_buffer_first, desc.buffer_count)),
      push_constant_size_(desc.push_constant_size) {
  const VkDevice device = ctx.device();
  const std::string what = "compute pipeline '" + name_ + "'";
  if (desc.spirv.empty() || desc.spirv[0] != spirv_magic)
    throw RuntimeError(what + ": the code is not SPIR-V (" + std::to_string(desc.spirv.size()) +
                       " words, no SPIR-V magic number); was the shader compiled and embedded?");
  const uint32_t max_push = ctx.properties().limits.maxPushConstantsSize;
  if (push_constant_size_ % 4 != 0 || push_constant_size_ > max_push)
    throw RuntimeError(what + ": push constants of " + std::to_string(push_constant_size_) +
                       " bytes; they must be a multiple of 4 and at most " +
                       std::to_string(max_push) + " on " + ctx.device_name());

  // Set 0: buffer_count storage buffers, then texel_buffer_count uniform texel buffers.
  std::vector<VkDescriptorSetLayoutBinding> bindings(buffer_count_ + texel_buffer_count_);
  for (uint32_t i = 0; i < buffer_count_; ++i)
    bindings[i] = {buffer_binding(i), VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1,
                   VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
  for (uint32_t i = 0; i < texel_buffer_count_; ++i)
    bindings[buffer_count_ + i] = {texel_buffer_first_ + i, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER,
                                   1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
  VkDescriptorSetLayoutCreateInfo set_layout_info{
      VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set_layout_info.bindingCount = uint32_t(bindings.size());
  set_layout_info.pBindings = bindings.data();
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorSetLayout(device, &set_layout_info, nullptr, &set_layout));
  set_layout_ = Handle<VkDescriptorSetLayout>(device, set_layout);

  // Pipeline layout: set 0 and the push-constant range.
  const VkPushConstantRange push_range{VK_SHADER_STAGE_COMPUTE_BIT, 0, push_constant_size_};
  VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout_info.setLayoutCount = 1;
  layout_info.pSetLayouts = &set_layout;
  layout_info.pushConstantRangeCount = push_constant_size_ > 0 ? 1 : 0;
  layout_info.pPushConstantRanges = &push_range;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreatePipelineLayout(device, &layout_info, nullptr, &layout));
  layout_ = Handle<VkPipelineLayout>(device, layout);

  // Specialization constants, 4 bytes each.
  std::vector<VkSpecializationMapEntry> entries;
  std::vector<uint32_t> values;
  for (const SpecConstant& constant : desc.specialization) {
    entries.push_back(
        {constant.id, static_cast<uint32_t>(values.size() * sizeof(uint32_t)), sizeof(uint32_t)});
    values.push_back(constant.value);
  }
  const VkSpecializationInfo specialization{static_cast<uint32_t>(entries.size()), entries.data(),
                                            values.size() * sizeof(uint32_t), values.data()};

  const auto start = std::chrono::steady_clock::now();
  if (ctx.features().shader_object) {
    create_shader_object(desc, specialization, push_range);
  } else {
    create_pipeline(desc, specialization);
  }
  creation_ms_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  // One descriptor set, from a pool of its own.
  if (buffer_count_ == 0) return;
  const VkDescriptorPoolSize pool_sizes[2] = {
      {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, buffer_count_},
      {VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, texel_buffer_count_}};
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.maxSets = 1;
  pool_info.poolSizeCount = texel_buffer_count_ > 0 ? 2 : 1;
  pool_info.pPoolSizes = pool_sizes;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorPool(device, &pool_info, nullptr, &pool));
  pool_ = Handle<VkDescriptorPool>(device, pool);

  VkDescriptorSetAllocateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  set_info.descriptorPool = pool;
  set_info.descriptorSetCount = 1;
  set_info.pSetLayouts = &set_layout;
  VK_CHECK(vkAllocateDescriptorSets(device, &set_info, &set_));
  ctx.set_debug_name(VK_OBJECT_TYPE_DESCRIPTOR_SET, handle_bits(set_), name_);
}

void ComputePipeline::create_pipeline(const ComputePipelineDesc& desc,
                                      const VkSpecializationInfo& specialization) {
  const VkDevice device = ctx_->device();
  const std::string what = "compute pipeline '" + name_ + "'";
  VkShaderModuleCreateInfo module_info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  module_info.codeSize = desc.spirv.size_bytes();
  module_info.pCode = desc.spirv.data();
  VkShaderModule module = VK_NULL_HANDLE;
  VK_CHECK(vkCreateShaderModule(device, &module_info, nullptr, &module));
  module_ = Handle<VkShaderModule>(device, module);
  ctx_->set_debug_name(VK_OBJECT_TYPE_SHADER_MODULE, handle_bits(module), name_);

  // The pipeline; on lavapipe this is where LLVM compiles the kernel.
  VkComputePipelineCreateInfo pipeline_info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  pipeline_info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  pipeline_info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  pipeline_info.stage.module = module_.get();
  pipeline_info.stage.pName = desc.entry_point.c_str();
  pipeline_info.stage.pSpecializationInfo =
      specialization.mapEntryCount == 0 ? nullptr : &specialization;
  pipeline_info.layout = layout_.get();
  VkPipeline pipeline = VK_NULL_HANDLE;
  if (const VkResult result =
          vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &pipeline_info, nullptr, &pipeline);
      result != VK_SUCCESS)
    throw RuntimeError(what + ": vkCreateComputePipelines failed with " + vk_result_name(result));
  pipeline_ = Handle<VkPipeline>(device, pipeline);
  ctx_->set_debug_name(VK_OBJECT_TYPE_PIPELINE, handle_bits(pipeline), name_);
}

void ComputePipeline::create_shader_object(const ComputePipelineDesc& desc,
                                           const VkSpecializationInfo& specialization,
                                           const VkPushConstantRange& push_range) {
  const VkDevice device = ctx_->device();
  const ShaderObjectApi& api = ctx_->shader_object_api();
  const std::string what = "compute kernel '" + name_ + "'";
  const VkDescriptorSetLayout set_layout = set_layout_.get();
  VkShaderCreateInfoEXT info{VK_STRUCTURE_TYPE_SHADER_CREATE_INFO_EXT};
  info.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.pName = desc.entry_point.c_str();
  info.setLayoutCount = 1;
  info.pSetLayouts = &set_layout;
  info.pushConstantRangeCount = push_constant_size_ > 0 ? 1 : 0;
  info.pPushConstantRanges = &push_range;
  info.pSpecializationInfo = specialization.mapEntryCount == 0 ? nullptr : &specialization;

  // The key: the code, the specialization, the interface and the driver's binary identity.
  KernelKey key;
  key.add(std::as_bytes(desc.spirv));
  key.add(std::as_bytes(std::span(static_cast<const uint32_t*>(specialization.pData),
                                  specialization.dataSize / sizeof(uint32_t))));
  for (uint32_t i = 0; i < specialization.mapEntryCount; ++i)
    key.add_value(specialization.pMapEntries[i].constantID);
  key.add_value(buffer_count_);
  key.add_value(texel_buffer_count_);
  key.add_value(texel_buffer_first_);
  key.add_value(push_constant_size_);
  key.add(std::as_bytes(std::span(api.binary_uuid)));
  // the device's name too: lavapipe's names its vector width, which its NIR
  // lowering assumes (the subgroup size) but its binary UUID does not record
  const VkPhysicalDeviceProperties& device_properties = ctx_->properties();
  key.add(std::as_bytes(std::span(device_properties.deviceName)));
  key.add_value(device_properties.driverVersion);
  key.add_value(api.binary_version);
  key.add(std::as_bytes(std::span(desc.entry_point.data(), desc.entry_point.size())));
  const std::optional<std::filesystem::path> dir = kernel_cache_dir();
  const std::filesystem::path file = dir ? kernel_cache_file(*dir, name_, key) : "";

  VkShaderEXT shader = VK_NULL_HANDLE;
  if (dir) {
    if (const std::optional<std::string> binary = read_cached_kernel(file)) {
      info.codeType = VK_SHADER_CODE_TYPE_BINARY_EXT;
      info.codeSize = binary->size();
      info.pCode = binary->data();
      if (const VkResult result = api.create_shaders(device, 1, &info, nullptr, &shader);
          result != VK_SUCCESS) {
        spdlog::debug("kernel cache: {} refused by the driver ({}); compiling", file.string(),
                      result == VK_ERROR_INCOMPATIBLE_SHADER_BINARY_EXT
                          ? "VK_ERROR_INCOMPATIBLE_SHADER_BINARY_EXT"
                          : vk_result_name(result));
        shader = VK_NULL_HANDLE;
      } else {
        from_cache_ = true;
      }
    }
  }
  if (shader == VK_NULL_HANDLE) {
    info.codeType = VK_SHADER_CODE_TYPE_SPIRV_EXT;
    info.codeSize = desc.spirv.size_bytes();
    info.pCode = desc.spirv.data();
    if (const VkResult result = api.create_shaders(device, 1, &info, nullptr, &shader);
        result != VK_SUCCESS)
      throw RuntimeError(what + ": vkCreateShadersEXT failed with " + vk_result_name(result));
  }
  shader_ = Handle<VkShaderEXT>(device, shader);
  if (!dir || from_cache_) return;
  size_t size = 0;
  if (api.get_binary(device, shader, &size, nullptr) != VK_SUCCESS || size == 0) return;
  std::string binary(size, '\0');
  if (api.get_binary(device, shader, &size, binary.data()) != VK_SUCCESS) return;
  binary.resize(size);
  store_cached_kernel(file, binary);
}

// ---- Use ------------------------------------------------------------------------------

void ComputePipeline::bind_buffers(std::span<const Buffer* const> buffers) {
  if (!pipeline_ && !shader_) throw RuntimeError("bind_buffers on an empty (moved-from) compute pipeline");
  if (buffers.size() != buffer_count_)
    throw RuntimeError("compute pipeline '" + name_ + "' has " + std::to_string(buffer_count_) +
                       " buffer bindings but " + std::to_string(buffers.size()) +
                       " buffers were given");
  std::vector<VkDescriptorBufferInfo> infos(buffers.size());
  std::vector<VkWriteDescriptorSet> writes(buffers.size());
  for (uint32_t i = 0; i < buffer_count_; ++i) {
    if (buffers[i] == nullptr || buffers[i]->handle() == VK_NULL_HANDLE)
      throw RuntimeError("compute pipeline '" + name_ + "': no buffer for binding " +
                         std::to_string(buffer_binding(i)));
    infos[i] = buffers[i]->descriptor_info();
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = set_;
    writes[i].dstBinding = buffer_binding(i);
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[i].pBufferInfo = &infos[i];
  }
  if (!writes.empty())
    vkUpdateDescriptorSets(ctx_->device(), static_cast<uint32_t>(writes.size()), writes.data(), 0,
                           nullptr);
  buffers_bound_ = true;
}

void ComputePipeline::bind_texel_buffers(std::span<const VkBufferView> views) {
  if (!pipeline_ && !shader_) throw RuntimeError("bind_texel_buffers on an empty (moved-from) compute pipeline");
  if (views.size() != texel_buffer_count_)
    throw RuntimeError("compute pipeline '" + name_ + "' has " + std::to_string(texel_buffer_count_) +
                       " texel buffer bindings but " + std::to_string(views.size()) +
                       " views were given");
  std::vector<VkWriteDescriptorSet> writes(views.size());
  for (uint32_t i = 0; i < views.size(); ++i) {
    if (views[i] == VK_NULL_HANDLE)
      throw RuntimeError("compute pipeline '" + name_ + "': no texel buffer view for binding " +
                         std::to_string(texel_buffer_first_ + i));
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = set_;
    writes[i].dstBinding = texel_buffer_first_ + i;
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
    writes[i].pTexelBufferView = &views[i];
  }
  if (!writes.empty())
    vkUpdateDescriptorSets(ctx_->device(), uint32_t(writes.size()), writes.data(), 0, nullptr);
  texel_buffers_bound_ = true;
}

void ComputePipeline::record_dispatch(VkCommandBuffer cmd, const void* push_constants,
                                      uint32_t push_size, uint32_t groups_x, uint32_t groups_y,
                                      uint32_t groups_z) const {
  const std::string what = "dispatch of compute pipeline '" + name_ + "'";
  if (!pipeline_ && !shader_) throw RuntimeError(what + ": the pipeline is empty (moved from)");
  if (buffer_count_ > 0 && !buffers_bound_)
    throw RuntimeError(what + ": bind_buffers was not called");
  if (texel_buffer_count_ > 0 && !texel_buffers_bound_)
    throw RuntimeError(what + ": bind_texel_buffers was not called");
  if (push_size != push_constant_size_ || (push_size > 0 && push_constants == nullptr))
    throw RuntimeError(what + ": " + std::to_string(push_size) +
                       " bytes of push constants given, the pipeline takes " +
                       std::to_string(push_constant_size_));
  const uint32_t* max = ctx_->properties().limits.maxComputeWorkGroupCount;
  if (groups_x > max[0] || groups_y > max[1] || groups_z > max[2])
    throw RuntimeError(what + ": " + std::to_string(groups_x) + " x " + std::to_string(groups_y) +
                       " x " + std::to_string(groups_z) +
                       " workgroups exceed maxComputeWorkGroupCount (" + std::to_string(max[0]) +
                       " x " + std::to_string(max[1]) + " x " + std::to_string(max[2]) + ")");

  if (shader_) {
    const VkShaderStageFlagBits stage = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkShaderEXT shader = shader_.get();
    ctx_->shader_object_api().bind_shaders(cmd, 1, &stage, &shader);
  } else {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
  }
  if (set_ != VK_NULL_HANDLE)
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.get(), 0, 1, &set_, 0,
                            nullptr);
  if (push_size > 0)
    vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, push_size,
                       push_constants);
  vkCmdDispatch(cmd, groups_x, groups_y, groups_z);
}

} // namespace vkray::gpu
