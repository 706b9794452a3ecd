// rq_raycast.cpp — see rq_raycast.h.
#include "rq_raycast.h"

#include <algorithm>
#include <string>

#include "bench_common.h"
#include "core/error.h"
#include "gpu/shader_registry.h"
#include "gpu/vk_check.h"
#include "gpu_raycast.h"
#include "shaders/raycast_rq_layout.h"

namespace vkray::bench {

RqRaycaster::RqRaycaster(gpu::Context& context, const HwAccel& accel, size_t max_rays)
    : context_(&context),
      rays_(context, "rq rays", std::max<size_t>(max_rays, 1) * sizeof(BenchRay)),
      results_(context, "rq results", std::max<size_t>(max_rays, 1) * sizeof(BenchResult)),
      first_triangles_(gpu::Buffer::from_vector(context, "rq first triangles",
                                                accel.first_triangles())),
      timer_(context) {
  const VkDevice device = context.device();
  std::span<const uint32_t> spirv = shader_spirv("raycast_rq_bench");
  if (spirv.empty()) throw RuntimeError("no embedded SPIR-V for kernel 'raycast_rq_bench'");

  // the interface: the TLAS and three storage buffers, 8 bytes of push constants
  VkShaderModuleCreateInfo module_info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  module_info.codeSize = spirv.size_bytes();
  module_info.pCode = spirv.data();
  VkShaderModule module = VK_NULL_HANDLE;
  VK_CHECK(vkCreateShaderModule(device, &module_info, nullptr, &module));
  module_ = gpu::Handle<VkShaderModule>(device, module);

  VkDescriptorSetLayoutBinding bindings[RQ_BINDING_COUNT] = {};
  for (uint32_t b = 0; b < RQ_BINDING_COUNT; ++b) {
    bindings[b].binding = b;
    bindings[b].descriptorType = b == BINDING_RQ_TLAS
                                     ? VK_DESCRIPTOR_TYPE_ACCELERATION_STRUCTURE_KHR
                                     : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    bindings[b].descriptorCount = 1;
    bindings[b].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
  }
  VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set_info.bindingCount = RQ_BINDING_COUNT;
  set_info.pBindings = bindings;
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorSetLayout(device, &set_info, nullptr, &set_layout));
  set_layout_ = gpu::Handle<VkDescriptorSetLayout>(device, set_layout);

  const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(RqPushConstants)};
  VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout_info.setLayoutCount = 1;
  layout_info.pSetLayouts = &set_layout;
  layout_info.pushConstantRangeCount = 1;
  layout_info.pPushConstantRanges = &push;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreatePipelineLayout(device, &layout_info, nullptr, &layout));
  layout_ = gpu::Handle<VkPipelineLayout>(device, layout);

  // the two variants: SPEC_RQ_ANY_HIT = 0 and 1
  for (uint32_t any_hit = 0; any_hit < 2; ++any_hit) {
    const VkSpecializationMapEntry entry{SPEC_RQ_ANY_HIT, 0, sizeof(uint32_t)};
    const VkSpecializationInfo specialization{1, &entry, sizeof(uint32_t), &any_hit};
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = module;
    info.stage.pName = "main";
    info.stage.pSpecializationInfo = &specialization;
    info.layout = layout;
    auto start = Clock::now();
    VkPipeline pipeline = VK_NULL_HANDLE;
    VK_CHECK(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
    creation_ms_ += ms_since(start);
    pipelines_[any_hit] = gpu::Handle<VkPipeline>(device, pipeline);
  }

  // the descriptor set
  const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_ACCELERATION_STRUCTURE_KHR, 1},
                                        {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, RQ_BINDING_COUNT - 1}};
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.maxSets = 1;
  pool_info.poolSizeCount = 2;
  pool_info.pPoolSizes = sizes;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorPool(device, &pool_info, nullptr, &pool));
  pool_ = gpu::Handle<VkDescriptorPool>(device, pool);
  VkDescriptorSetAllocateInfo allocate{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  allocate.descriptorPool = pool;
  allocate.descriptorSetCount = 1;
  allocate.pSetLayouts = &set_layout;
  VK_CHECK(vkAllocateDescriptorSets(device, &allocate, &set_));

  const VkAccelerationStructureKHR tlas = accel.tlas();
  VkWriteDescriptorSetAccelerationStructureKHR tlas_write{
      VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET_ACCELERATION_STRUCTURE_KHR};
  tlas_write.accelerationStructureCount = 1;
  tlas_write.pAccelerationStructures = &tlas;
  const VkDescriptorBufferInfo buffer_infos[] = {
      rays_.descriptor_info(), results_.descriptor_info(), first_triangles_.descriptor_info()};
  VkWriteDescriptorSet writes[RQ_BINDING_COUNT] = {};
  for (uint32_t b = 0; b < RQ_BINDING_COUNT; ++b) {
    writes[b] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[b].dstSet = set_;
    writes[b].dstBinding = b;
    writes[b].descriptorCount = 1;
    writes[b].descriptorType = bindings[b].descriptorType;
  }
  writes[BINDING_RQ_TLAS].pNext = &tlas_write;
  writes[BINDING_RQ_RAYS].pBufferInfo = &buffer_infos[0];
  writes[BINDING_RQ_RESULTS].pBufferInfo = &buffer_infos[1];
  writes[BINDING_RQ_FIRST_TRIANGLES].pBufferInfo = &buffer_infos[2];
  vkUpdateDescriptorSets(device, RQ_BINDING_COUNT, writes, 0, nullptr);

  // the first dispatch of each: where lavapipe compiles the kernel
  for (bool any_hit : {false, true}) {
    auto start = Clock::now();
    context_->submit_and_wait([&](VkCommandBuffer cmd) { record(cmd, any_hit, 0, 0); });
    first_dispatch_ms_[any_hit] = ms_since(start);
  }
}

void RqRaycaster::record(VkCommandBuffer cmd, bool any_hit, uint32_t first, uint32_t count) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelines_[any_hit].get());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.get(), 0, 1, &set_, 0,
                          nullptr);
  const RqPushConstants push{first, count};
  vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
  vkCmdDispatch(cmd, std::max(1u, (count + BENCH_GROUP_SIZE - 1) / BENCH_GROUP_SIZE), 1, 1);
}

void RqRaycaster::upload_rays(const std::vector<BenchRay>& rays) {
  if (rays.size() * sizeof(BenchRay) > rays_.size())
    throw RuntimeError("RqRaycaster: " + std::to_string(rays.size()) +
                       " rays exceed the buffers made for " +
                       std::to_string(rays_.size() / sizeof(BenchRay)));
  rays_.upload(rays);
  ray_count_ = rays.size();
}

double RqRaycaster::trace(bool any_hit) {
  return timed_ray_batches(*context_, timer_, ray_count_, [&](VkCommandBuffer cmd, uint32_t first,
                                                              uint32_t count) {
    record(cmd, any_hit, first, count);
  });
}

std::vector<BenchResult> RqRaycaster::results() const {
  return results_.download_vector<BenchResult>(ray_count_);
}

} // namespace vkray::bench
