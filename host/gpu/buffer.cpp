// buffer.cpp — storage buffers: allocation, mapped or staged transfers, fill.
#include "gpu/buffer.h"

#include <cstring>

#include "core/error.h"
#include "gpu/barrier.h"
#include "gpu/vk_check.h"

namespace vkray::gpu {

namespace {

std::string mib(VkDeviceSize bytes) {
  return std::to_string(bytes / (1024 * 1024)) + "." +
         std::to_string(bytes % (1024 * 1024) * 10 / (1024 * 1024)) + " MiB";
}

} // namespace

// ---- Creation ------------------------------------------------------------------

Buffer::Buffer(Context& ctx, std::string name, VkDeviceSize bytes)
    : Buffer(ctx, std::move(name), bytes, Kind::storage) {}

Buffer Buffer::with_device_address(Context& ctx, std::string name, VkDeviceSize bytes) {
  if (!ctx.features().buffer_device_address)
    throw RuntimeError(ctx.device_name() + " lacks bufferDeviceAddress, which vkray needs");
  return Buffer(ctx, std::move(name), bytes, Kind::addressed);
}

Buffer::Buffer(Context& ctx, std::string name, VkDeviceSize bytes, Kind kind)
    : ctx_(&ctx), name_(std::move(name)), size_(bytes) {
  // Vulkan forbids size 0, and vkCmdFillBuffer works in 4-byte words.
  allocated_size_ = bytes == 0 ? 16 : (bytes + 3) / 4 * 4;
  const VkDeviceSize range_limit = ctx.properties().limits.maxStorageBufferRange;
  if (kind == Kind::storage && allocated_size_ > range_limit)
    throw RuntimeError("GPU buffer '" + name_ + "' needs " + std::to_string(bytes) + " bytes (" +
                       mib(bytes) + ") but a storage buffer on " + ctx.device_name() +
                       " holds at most " + mib(range_limit) + " (maxStorageBufferRange)");

  const VkDevice device = ctx.device();
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = allocated_size_;
  info.usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  if (kind != Kind::staging)
    info.usage |= VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT;
  if (kind == Kind::addressed) info.usage |= VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  VK_CHECK(vkCreateBuffer(device, &info, nullptr, &buffer));
  buffer_ = Handle<VkBuffer>(device, buffer);

  VkMemoryRequirements requirements{};
  vkGetBufferMemoryRequirements(device, buffer, &requirements);
  const uint32_t type =
      kind != Kind::staging
          ? ctx.choose_memory_type(requirements.memoryTypeBits, 0,
                                   VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT)
          : ctx.choose_memory_type(requirements.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT,
                                   VK_MEMORY_PROPERTY_HOST_COHERENT_BIT |
                                       VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
  const VkMemoryPropertyFlags flags = ctx.memory_properties().memoryTypes[type].propertyFlags;
  coherent_ = (flags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;

  VkMemoryAllocateFlagsInfo allocate_flags{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO};
  allocate_flags.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
  VkMemoryAllocateInfo allocate{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
                                kind == Kind::addressed ? &allocate_flags : nullptr};
  allocate.allocationSize = requirements.size;
  allocate.memoryTypeIndex = type;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  if (const VkResult result = vkAllocateMemory(device, &allocate, nullptr, &memory);
      result != VK_SUCCESS)
    throw RuntimeError("cannot allocate " + mib(requirements.size) + " for GPU buffer '" + name_ +
                       "': vkAllocateMemory failed with " + vk_result_name(result));
  memory_ = Handle<VkDeviceMemory>(device, memory);
  VK_CHECK(vkBindBufferMemory(device, buffer, memory, 0));

  const bool map = (flags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) != 0 &&
                   !(kind != Kind::staging && ctx.force_staging());
  if (kind == Kind::addressed) {
    VkBufferDeviceAddressInfo address_info{VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO};
    address_info.buffer = buffer;
    address_ = vkGetBufferDeviceAddress(device, &address_info);
  }
  if (map) VK_CHECK(vkMapMemory(device, memory, 0, VK_WHOLE_SIZE, 0, &mapped_));

  ctx.set_debug_name(VK_OBJECT_TYPE_BUFFER, reinterpret_cast<uint64_t>(buffer), name_);
  ctx.set_debug_name(VK_OBJECT_TYPE_DEVICE_MEMORY, reinterpret_cast<uint64_t>(memory),
                     name_ + " memory");
}

Buffer::Buffer(Buffer&& other) noexcept
    : ctx_(other.ctx_), name_(std::move(other.name_)), size_(std::exchange(other.size_, 0)),
      allocated_size_(std::exchange(other.allocated_size_, 0)), coherent_(other.coherent_),
      mapped_(std::exchange(other.mapped_, nullptr)), address_(std::exchange(other.address_, 0)),
      memory_(std::move(other.memory_)), buffer_(std::move(other.buffer_)) {}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
  if (this != &other) {
    buffer_ = std::move(other.buffer_); // the old buffer goes before its memory
    memory_ = std::move(other.memory_);
    ctx_ = other.ctx_;
    name_ = std::move(other.name_);
    size_ = std::exchange(other.size_, 0);
    allocated_size_ = std::exchange(other.allocated_size_, 0);
    coherent_ = other.coherent_;
    mapped_ = std::exchange(other.mapped_, nullptr);
    address_ = std::exchange(other.address_, 0);
  }
  return *this;
}

// ---- Transfers ---------------------------------------------------------------------

void Buffer::check_range(size_t bytes, size_t offset, const char* what) const {
  if (!buffer_) throw RuntimeError(std::string(what) + " on an empty (moved-from) GPU buffer");
  if (offset > size_ || bytes > size_ - offset)
    throw RuntimeError(std::string(what) + " of " + std::to_string(bytes) + " bytes at offset " +
                       std::to_string(offset) + " passes the end of GPU buffer '" + name_ + "' (" +
                       std::to_string(size_) + " bytes)");
}

void Buffer::upload(const void* data, size_t bytes, size_t offset) {
  check_range(bytes, offset, "upload");
  if (bytes == 0) return;

  if (mapped_ != nullptr) {
    // Host writes before vkQueueSubmit are visible to the commands submitted after.
    std::memcpy(static_cast<char*>(mapped_) + offset, data, bytes);
    if (!coherent_) {
      VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE, nullptr, memory_.get(), 0,
                                VK_WHOLE_SIZE};
      VK_CHECK(vkFlushMappedMemoryRanges(ctx_->device(), 1, &range));
    }
    return;
  }

  Buffer staging(*ctx_, name_ + " (staging)", bytes, Kind::staging);
  staging.upload(data, bytes, 0);
  ctx_->submit_and_wait([&](VkCommandBuffer cmd) {
    memory_barrier(cmd, buffer_stages, buffer_writes, VK_PIPELINE_STAGE_TRANSFER_BIT,
                   VK_ACCESS_TRANSFER_WRITE_BIT);
    const VkBufferCopy region{0, offset, bytes};
    vkCmdCopyBuffer(cmd, staging.handle(), buffer_.get(), 1, &region);
    memory_barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, buffer_stages,
                   buffer_accesses);
  });
}

void Buffer::download(void* data, size_t bytes, size_t offset) const {
  check_range(bytes, offset, "download");
  if (bytes == 0) return;

  if (mapped_ != nullptr) {
    // Context::submit_and_wait ends each submit with a device-to-host barrier.
    if (!coherent_) {
      VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE, nullptr, memory_.get(), 0,
                                VK_WHOLE_SIZE};
      VK_CHECK(vkInvalidateMappedMemoryRanges(ctx_->device(), 1, &range));
    }
    std::memcpy(data, static_cast<const char*>(mapped_) + offset, bytes);
    return;
  }

  Buffer staging(*ctx_, name_ + " (staging)", bytes, Kind::staging);
  ctx_->submit_and_wait([&](VkCommandBuffer cmd) {
    memory_barrier(cmd, buffer_stages, buffer_writes, VK_PIPELINE_STAGE_TRANSFER_BIT,
                   VK_ACCESS_TRANSFER_READ_BIT);
    const VkBufferCopy region{offset, 0, bytes};
    vkCmdCopyBuffer(cmd, buffer_.get(), staging.handle(), 1, &region);
  });
  staging.download(data, bytes, 0);
}

namespace {
/// Zeroes [offset, offset + bytes) of `buffer` (VK_WHOLE_SIZE: to its end),
/// ordered after and before the other compute and transfer work on it.
void record_fill(VkCommandBuffer cmd, VkBuffer buffer, VkDeviceSize offset, VkDeviceSize bytes) {
  memory_barrier(cmd, buffer_stages, buffer_writes, VK_PIPELINE_STAGE_TRANSFER_BIT,
                 VK_ACCESS_TRANSFER_WRITE_BIT);
  vkCmdFillBuffer(cmd, buffer, offset, bytes, 0);
  memory_barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, buffer_stages,
                 buffer_accesses);
}
} // namespace

void Buffer::record_fill_zero(VkCommandBuffer cmd) const {
  if (!buffer_) throw RuntimeError("fill_zero on an empty (moved-from) GPU buffer");
  record_fill(cmd, buffer_.get(), 0, VK_WHOLE_SIZE);
}

void Buffer::record_fill_zero(VkCommandBuffer cmd, size_t offset, size_t bytes) const {
  if (!buffer_) throw RuntimeError("fill_zero on an empty (moved-from) GPU buffer");
  if (offset % 4 != 0 || bytes % 4 != 0 || offset > size_ || bytes > size_ - offset)
    throw RuntimeError("fill_zero of bytes [" + std::to_string(offset) + ", " +
                       std::to_string(offset + bytes) + ") of GPU buffer '" + name_ + "' (" +
                       std::to_string(size_) + " bytes): not a range of its 4-byte words");
  record_fill(cmd, buffer_.get(), offset, bytes);
}

void Buffer::fill_zero() {
  ctx_->submit_and_wait([&](VkCommandBuffer cmd) { record_fill_zero(cmd); });
}

} // namespace vkray::gpu
