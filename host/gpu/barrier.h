// barrier.h — the pipeline barriers vkray records between its commands.
//
// vkray's kernels read and write storage buffers only, so global memory
// barriers (no buffer or image ranges) are all it needs.
#pragma once

#include <vulkan/vulkan.h>

namespace vkray::gpu {

/// Records a global memory barrier: accesses `src_access` in stages
/// `src_stage` happen before, and are visible to, accesses `dst_access` in
/// stages `dst_stage`.
void memory_barrier(VkCommandBuffer cmd, VkPipelineStageFlags src_stage, VkAccessFlags src_access,
                    VkPipelineStageFlags dst_stage, VkAccessFlags dst_access);

/// Between two dispatches: shader writes before shader reads and writes.
void compute_barrier(VkCommandBuffer cmd);

/// Stages and accesses of everything vkray does to a storage buffer on the
/// device: compute shaders and transfers (copy, fill).
inline constexpr VkPipelineStageFlags buffer_stages =
    VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;
/// Writes among buffer_stages.
inline constexpr VkAccessFlags buffer_writes =
    VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
/// Reads and writes among buffer_stages.
inline constexpr VkAccessFlags buffer_accesses =
    VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT |
    VK_ACCESS_TRANSFER_WRITE_BIT;

} // namespace vkray::gpu
