// handle.h — Handle<T>: a move-only owner of one Vulkan handle.
//
// Every Vulkan object vkray creates lives in a Handle, whose destructor frees
// it with the matching vkDestroy* / vkFree* call and the object's owner (the
// VkDevice or VkInstance it was created from). HandleTraits<T> names the owner
// type and the call; add a specialisation to support a new handle type.
//
//   VkBuffer raw = VK_NULL_HANDLE;
//   VK_CHECK(vkCreateBuffer(device, &info, nullptr, &raw));
//   Handle<VkBuffer> buffer(device, raw); // vkDestroyBuffer(device, raw) at scope exit
#pragma once

#include <type_traits>
#include <utility>

#include <vulkan/vulkan.h>

#include "gpu/shader_object_ext.h"

// Non-dispatchable handles are distinct pointer types only on 64-bit targets;
// on 32-bit they are all uint64_t and the traits below would collide.
#if !VK_USE_64_BIT_PTR_DEFINES
#error "vkray's Handle<T> needs 64-bit Vulkan handle types"
#endif

namespace vkray::gpu {

// ---- Owners ------------------------------------------------------------------

/// The owner of a handle that needs none (VkInstance, VkDevice).
struct NoOwner {};

/// The owner of a command buffer: its device and the pool it came from.
struct CommandBufferOwner {
  VkDevice device = VK_NULL_HANDLE;    ///< device of the pool
  VkCommandPool pool = VK_NULL_HANDLE; ///< pool the buffer was allocated from
};

// ---- Traits: how each handle type is freed ----------------------------------

/// Specialised per handle type: `Owner` and `static void destroy(Owner, T)`.
template <typename T> struct HandleTraits;

/// Traits of handles created from a VkDevice and freed with `fn(device, h, nullptr)`.
#define VKRAY_DEVICE_HANDLE(Type, fn)                                                              \
  template <> struct HandleTraits<Type> {                                                          \
    using Owner = VkDevice;                                                                        \
    static void destroy(VkDevice device, Type handle) { fn(device, handle, nullptr); }             \
  };
VKRAY_DEVICE_HANDLE(VkBuffer, vkDestroyBuffer)
VKRAY_DEVICE_HANDLE(VkBufferView, vkDestroyBufferView)
VKRAY_DEVICE_HANDLE(VkDeviceMemory, vkFreeMemory)
VKRAY_DEVICE_HANDLE(VkShaderModule, vkDestroyShaderModule)
VKRAY_DEVICE_HANDLE(VkPipelineLayout, vkDestroyPipelineLayout)
VKRAY_DEVICE_HANDLE(VkPipeline, vkDestroyPipeline)
VKRAY_DEVICE_HANDLE(VkDescriptorSetLayout, vkDestroyDescriptorSetLayout)
VKRAY_DEVICE_HANDLE(VkDescriptorPool, vkDestroyDescriptorPool)
VKRAY_DEVICE_HANDLE(VkCommandPool, vkDestroyCommandPool)
VKRAY_DEVICE_HANDLE(VkFence, vkDestroyFence)
VKRAY_DEVICE_HANDLE(VkQueryPool, vkDestroyQueryPool)
VKRAY_DEVICE_HANDLE(VkSemaphore, vkDestroySemaphore)
VKRAY_DEVICE_HANDLE(VkSwapchainKHR, vkDestroySwapchainKHR)
#undef VKRAY_DEVICE_HANDLE

/// VkInstance: destroyed with vkDestroyInstance.
template <> struct HandleTraits<VkInstance> {
  using Owner = NoOwner;
  static void destroy(NoOwner, VkInstance handle) { vkDestroyInstance(handle, nullptr); }
};

/// VkDevice: destroyed with vkDestroyDevice (after waiting for it to be idle).
template <> struct HandleTraits<VkDevice> {
  using Owner = NoOwner;
  static void destroy(NoOwner, VkDevice handle) {
    vkDeviceWaitIdle(handle); // a failure here has nowhere to go; destroy anyway
    vkDestroyDevice(handle, nullptr);
  }
};

/// VkDebugUtilsMessengerEXT: an extension function, looked up from the instance.
template <> struct HandleTraits<VkDebugUtilsMessengerEXT> {
  using Owner = VkInstance;
  static void destroy(VkInstance instance, VkDebugUtilsMessengerEXT handle) {
    const auto fn = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
    if (fn != nullptr) fn(instance, handle, nullptr);
  }
};

/// VkShaderEXT (VK_EXT_shader_object): an extension function, looked up from the device.
template <> struct HandleTraits<VkShaderEXT> {
  using Owner = VkDevice;
  static void destroy(VkDevice device, VkShaderEXT handle) {
    const auto fn = reinterpret_cast<PFN_vkDestroyShaderEXT>(
        vkGetDeviceProcAddr(device, "vkDestroyShaderEXT"));
    if (fn != nullptr) fn(device, handle, nullptr);
  }
};

/// VkSurfaceKHR: destroyed with vkDestroySurfaceKHR on its instance.
template <> struct HandleTraits<VkSurfaceKHR> {
  using Owner = VkInstance;
  static void destroy(VkInstance instance, VkSurfaceKHR handle) {
    vkDestroySurfaceKHR(instance, handle, nullptr);
  }
};

/// VkCommandBuffer: returned to its pool with vkFreeCommandBuffers.
template <> struct HandleTraits<VkCommandBuffer> {
  using Owner = CommandBufferOwner;
  static void destroy(CommandBufferOwner owner, VkCommandBuffer handle) {
    vkFreeCommandBuffers(owner.device, owner.pool, 1, &handle);
  }
};

// ---- Handle -----------------------------------------------------------------------

/// Move-only owner of one Vulkan handle of type T; frees it on destruction.
/// A default-constructed or moved-from Handle holds VK_NULL_HANDLE and frees nothing.
template <typename T> class Handle {
public:
  /// What the handle was created from (VkDevice, VkInstance, ...).
  using Owner = typename HandleTraits<T>::Owner;

  /// An empty handle.
  Handle() = default;
  /// Takes ownership of `handle`, created from `owner`.
  Handle(Owner owner, T handle) : owner_(owner), handle_(handle) {}
  /// Takes ownership of an owner-less handle (VkInstance, VkDevice).
  explicit Handle(T handle) requires std::is_same_v<Owner, NoOwner> : handle_(handle) {}

  /// Not copyable: one owner per handle.
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  /// Moves ownership; `other` becomes empty.
  Handle(Handle&& other) noexcept
      : owner_(other.owner_), handle_(std::exchange(other.handle_, VK_NULL_HANDLE)) {}
  /// Frees the current handle, then takes `other`'s.
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      owner_ = other.owner_;
      handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
    }
    return *this;
  }
  /// Frees the handle.
  ~Handle() { reset(); }

  /// The raw handle (VK_NULL_HANDLE when empty); ownership stays here.
  T get() const { return handle_; }
  /// The owner the handle was created from.
  const Owner& owner() const { return owner_; }
  /// True when a handle is held.
  explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }

  /// Frees the handle now; the Handle becomes empty.
  void reset() {
    if (handle_ != VK_NULL_HANDLE)
      HandleTraits<T>::destroy(owner_, std::exchange(handle_, VK_NULL_HANDLE));
  }
  /// Gives up ownership without freeing; returns the raw handle.
  [[nodiscard]] T release() { return std::exchange(handle_, VK_NULL_HANDLE); }

private:
  Owner owner_{};
  T handle_ = VK_NULL_HANDLE;
};

} // namespace vkray::gpu
