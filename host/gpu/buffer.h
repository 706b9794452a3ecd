// buffer.h — Buffer: a storage buffer on the device, with upload and download.
//
//   gpu::Buffer shapes = gpu::Buffer::from_vector(ctx, "shapes", scene.shapes);
//   gpu::Buffer film(ctx, "film", width * height * sizeof(glm::vec4));
//   film.fill_zero();
//   ... dispatch ...
//   std::vector<glm::vec4> pixels = film.download_vector<glm::vec4>();
//
// Memory is device-local where the device has it. When that memory is also
// host-visible (lavapipe, integrated GPUs, resizable BAR) the buffer stays
// mapped and upload/download are memcpy; otherwise they go through a
// temporary staging buffer and vkCmdCopyBuffer. upload, download and fill_zero
// each submit and wait (Context::submit_and_wait): call them between
// dispatches, not while a command buffer is being recorded.
#pragma once

#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/context.h"
#include "gpu/handle.h"

namespace vkray::gpu {

/// A VkBuffer (storage, transfer source and destination) with its own
/// VkDeviceMemory. Move-only; must not outlive its Context.
class Buffer {
public:
  /// A storage buffer of `bytes` bytes, called `name` in errors and
  /// validation messages. 0 bytes is allowed (Vulkan is given 16). Throws
  /// RuntimeError naming the buffer when `bytes` exceeds the device's
  /// maxStorageBufferRange (128 MiB on lavapipe) or memory runs out.
  Buffer(Context& ctx, std::string name, VkDeviceSize bytes);

  /// A storage buffer that shaders reach by its device address
  /// (GL_EXT_buffer_reference) rather than through a binding, so it is bound
  /// by maxMemoryAllocationSize instead of maxStorageBufferRange. Needs
  /// DeviceFeatures::buffer_device_address.
  static Buffer with_device_address(Context& ctx, std::string name, VkDeviceSize bytes);
  /// with_device_address() holding a copy of `data`.
  template <typename T>
  static Buffer from_vector_with_device_address(Context& ctx, std::string name,
                                                const std::vector<T>& data) {
    static_assert(std::is_trivially_copyable_v<T>, "Buffer holds plain data only");
    Buffer buffer = with_device_address(ctx, std::move(name), data.size() * sizeof(T));
    buffer.upload(data);
    return buffer;
  }

  /// A storage buffer holding a copy of `data`.
  template <typename T>
  static Buffer from_vector(Context& ctx, std::string name, const std::vector<T>& data) {
    static_assert(std::is_trivially_copyable_v<T>, "Buffer holds plain data only");
    Buffer buffer(ctx, std::move(name), data.size() * sizeof(T));
    buffer.upload(data);
    return buffer;
  }

  /// Moves the buffer; `other` is left empty.
  Buffer(Buffer&& other) noexcept;
  /// Frees this buffer, then takes `other`'s.
  Buffer& operator=(Buffer&& other) noexcept;
  /// Not copyable: one owner per VkBuffer.
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;
  /// Frees the buffer, then its memory.
  ~Buffer() = default;

  // ---- Transfers (each one a submit-and-wait) ----
  /// Copies `bytes` bytes from `data` to the buffer at byte `offset`.
  /// Throws RuntimeError if the range passes the end of the buffer.
  void upload(const void* data, size_t bytes, size_t offset = 0);
  /// Copies `bytes` bytes at byte `offset` of the buffer to `data`.
  void download(void* data, size_t bytes, size_t offset = 0) const;
  /// Sets every byte to zero (vkCmdFillBuffer).
  void fill_zero();
  /// Records the zero fill, with barriers ordering it after and before other
  /// compute and transfer work on the buffer, into a command buffer of yours.
  void record_fill_zero(VkCommandBuffer cmd) const;
  /// The same for `bytes` bytes at byte `offset` (both multiples of 4).
  /// Throws RuntimeError if the range passes the end of the buffer.
  void record_fill_zero(VkCommandBuffer cmd, size_t offset, size_t bytes) const;

  /// Uploads a whole vector at the start of the buffer.
  template <typename T> void upload(const std::vector<T>& data) {
    static_assert(std::is_trivially_copyable_v<T>, "Buffer holds plain data only");
    upload(data.data(), data.size() * sizeof(T));
  }
  /// Downloads the first `count` elements of type T.
  template <typename T> std::vector<T> download_vector(size_t count) const {
    static_assert(std::is_trivially_copyable_v<T>, "Buffer holds plain data only");
    std::vector<T> out(count);
    download(out.data(), count * sizeof(T));
    return out;
  }
  /// Downloads as many whole elements of type T as the buffer holds.
  template <typename T> std::vector<T> download_vector() const {
    return download_vector<T>(size_ / sizeof(T));
  }

  // ---- Properties ----
  /// The VkBuffer, for descriptors and commands.
  VkBuffer handle() const { return buffer_.get(); }
  /// The size asked for, in bytes (may be 0).
  VkDeviceSize size() const { return size_; }
  /// The size given to Vulkan: size() rounded up to 4 bytes, at least 16.
  VkDeviceSize allocated_size() const { return allocated_size_; }
  /// The debug name.
  const std::string& name() const { return name_; }
  /// True when the memory is mapped and transfers are memcpy.
  bool host_visible() const { return mapped_ != nullptr; }
  /// The device address (with_device_address() buffers only; else 0).
  VkDeviceAddress device_address() const { return address_; }
  /// The whole buffer, for a VkWriteDescriptorSet.
  VkDescriptorBufferInfo descriptor_info() const { return {buffer_.get(), 0, VK_WHOLE_SIZE}; }

private:
  enum class Kind { storage, addressed, staging };
  Buffer(Context& ctx, std::string name, VkDeviceSize bytes, Kind kind);
  void check_range(size_t bytes, size_t offset, const char* what) const;

  Context* ctx_ = nullptr;
  std::string name_;
  VkDeviceSize size_ = 0;
  VkDeviceSize allocated_size_ = 0;
  bool coherent_ = true;
  void* mapped_ = nullptr;        ///< persistent mapping when host-visible, else null
  VkDeviceAddress address_ = 0;   ///< Kind::addressed only
  Handle<VkDeviceMemory> memory_; // declared before buffer_: freed after it
  Handle<VkBuffer> buffer_;
};

} // namespace vkray::gpu
