// context.h — the Vulkan instance, the chosen device, its compute queue.
//
//   gpu::Context ctx({.device = "auto", .validate = true});
//   spdlog::info("GPU: {}", ctx.describe());
//   ctx.submit_and_wait([&](VkCommandBuffer cmd) { pipeline.record_dispatch(cmd, ...); });
//
// Device selection reports, for every physical device, whether it was chosen
// and why the others were not (vk-bootstrap style); see DeviceReport. With
// `validate`, the Khronos validation layer is enabled and every warning or
// error it emits is printed to stderr and counted (validation_message_count()),
// so tests can fail on any message.
//
// Buffers, pipelines and timers keep a reference to their Context: it is
// neither copyable nor movable, and must outlive them. Not thread-safe.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/device_select.h"
#include "gpu/handle.h"
#include "gpu/shader_object_ext.h"

namespace vkray::gpu {

// ---- Options and reports ------------------------------------------------------

/// How to create a Context.
struct ContextOptions {
  /// Which device: "auto" (discrete GPU > integrated > virtual > CPU),
  /// "lavapipe" (Mesa's llvmpipe driver), a decimal index into the device
  /// list, or a case-insensitive substring of the device name.
  std::string device = "auto";
  /// Enable VK_LAYER_KHRONOS_validation (with synchronization validation)
  /// and count its messages. Throws if the layer is not installed.
  bool validate = false;
  /// Print every device's report to stderr.
  bool verbose = false;
  /// For tests: Buffer transfers go through staging buffers even where device
  /// memory is host-visible, as on a discrete GPU.
  bool force_staging = false;
  /// Instance extensions to enable beyond vkray's own (the viewer's window
  /// surface: glfwGetRequiredInstanceExtensions). Throws if one is missing.
  std::vector<std::string> instance_extensions;
  /// Device extensions to enable beyond vkray's own (VK_KHR_swapchain for the
  /// viewer). Throws if the chosen device lacks one.
  std::vector<std::string> device_extensions;
  /// Enable VK_KHR_acceleration_structure and VK_KHR_ray_query (with
  /// VK_KHR_deferred_host_operations, which the first needs) where the device
  /// offers them; DeviceFeatures::ray_query says whether it did. Off by
  /// default: only the ray-query benchmark (bench/rq_raycast.h) uses them.
  bool ray_query = false;
};

/// Optional device features, enabled at device creation where supported.
struct DeviceFeatures {
  bool shader_int64 = false;        ///< GL_ARB_gpu_shader_int64
  bool shader_float64 = false;      ///< double in shaders
  bool shader_int16 = false;        ///< int16_t in shaders
  bool scalar_block_layout = false; ///< GL_EXT_scalar_block_layout
  /// GL_EXT_shader_realtime_clock / subgroup clock (VK_KHR_shader_clock)
  bool shader_clock = false;
  /// GL_EXT_buffer_reference: the renderer reaches its large arrays by address
  bool buffer_device_address = false;
  /// VK_EXT_shader_object, for the kernel cache (gpu/kernel_cache.h); enabled
  /// only without the validation layer, whose Debian 12 release (1.3.239)
  /// predates the extension and would not see a shader bound by it
  bool shader_object = false;
  /// VK_KHR_acceleration_structure + VK_KHR_ray_query (accelerationStructure,
  /// rayQuery, and bufferDeviceAddress, which building them needs); enabled
  /// only when ContextOptions::ray_query asks
  bool ray_query = false;
};

/// The VK_EXT_shader_object entry points and the driver's binary identity
/// (valid when DeviceFeatures::shader_object).
struct ShaderObjectApi {
  PFN_vkCreateShadersEXT create_shaders = nullptr;
  PFN_vkGetShaderBinaryDataEXT get_binary = nullptr;
  PFN_vkCmdBindShadersEXT bind_shaders = nullptr;
  uint8_t binary_uuid[VK_UUID_SIZE] = {}; ///< shaderBinaryUUID
  uint32_t binary_version = 0;            ///< shaderBinaryVersion
};

// ---- Context ---------------------------------------------------------------------

/// Owns the instance, the (optional) debug messenger, the logical device,
/// one compute queue, its command pool and a fence.
class Context {
public:
  /// Creates the instance and device; throws RuntimeError when no device
  /// matches `options.device` (listing the devices seen) or Vulkan fails.
  explicit Context(const ContextOptions& options);
  /// Waits for the device to be idle, then frees everything.
  ~Context();
  /// Neither copyable nor movable: buffers and pipelines point to it.
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  Context(Context&&) = delete;
  Context& operator=(Context&&) = delete;

  /// The reports of every physical device for selection "auto", without
  /// creating a device: for `vkray devices`. Throws only on Vulkan errors.
  static std::vector<DeviceReport> list_devices();

  // ---- The device ----
  /// Properties of the chosen device (limits included).
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  /// Memory types and heaps of the chosen device.
  const VkPhysicalDeviceMemoryProperties& memory_properties() const { return memory_properties_; }
  /// The chosen device's name ("llvmpipe (LLVM 15.0.6, 256 bits)").
  std::string device_name() const;
  /// One line describing the chosen device; see DeviceReport::describe().
  std::string describe() const;
  /// One report per physical device, in enumeration order; exactly one is `chosen`.
  const std::vector<DeviceReport>& device_reports() const { return reports_; }
  /// The optional features that were enabled.
  const DeviceFeatures& features() const { return features_; }
  /// VK_EXT_shader_object's functions (null unless features().shader_object).
  const ShaderObjectApi& shader_object_api() const { return shader_object_api_; }
  /// Subgroup size of compute shaders (8 on lavapipe).
  uint32_t subgroup_size() const { return subgroup_size_; }
  /// ContextOptions::force_staging.
  bool force_staging() const { return force_staging_; }
  /// Valid bits of the queue's timestamps; 0 means no timestamp support.
  uint32_t timestamp_valid_bits() const { return timestamp_valid_bits_; }

  // ---- Raw handles (owned here) ----
  VkInstance instance() const { return instance_.get(); }               ///< the instance
  VkPhysicalDevice physical_device() const { return physical_device_; } ///< the chosen device
  VkDevice device() const { return device_.get(); }                     ///< the logical device
  VkQueue queue() const { return queue_; }                              ///< the compute queue
  uint32_t queue_family() const { return queue_family_; }               ///< its family index

  // ---- Work ----
  /// Records commands into a fresh one-time command buffer, submits it and
  /// waits for it to finish. A final barrier makes every device write visible
  /// to the host, so mapped memory can be read right after. Rethrows what
  /// `record` throws (nothing is submitted then).
  void submit_and_wait(const std::function<void(VkCommandBuffer)>& record);

  /// Index of a memory type allowed by `type_bits` (VkMemoryRequirements::
  /// memoryTypeBits) that has all `required` flags, preferring one that also
  /// has the `preferred` flags. Throws RuntimeError when none has `required`.
  uint32_t choose_memory_type(uint32_t type_bits, VkMemoryPropertyFlags required,
                              VkMemoryPropertyFlags preferred = 0) const;

  // ---- Validation ----
  /// True when the validation layer is on (ContextOptions::validate).
  bool validating() const { return validating_; }
  /// Validation warnings and errors seen since creation (0 when not validating).
  uint32_t validation_message_count() const;
  /// Validation warnings and errors of every Context of the process, those
  /// already destroyed included: catches what the layer reports while a
  /// Context is torn down (leaked objects at vkDestroyDevice).
  static uint32_t total_validation_message_count();
  /// Names a Vulkan object in validation messages and debuggers
  /// (vkSetDebugUtilsObjectNameEXT); does nothing when not validating.
  void set_debug_name(VkObjectType type, uint64_t handle, const std::string& name) const;

private:
  void create_instance(const ContextOptions& options);
  void choose_device(const ContextOptions& options);
  void create_device(const std::vector<std::string>& extra_extensions, bool ray_query);
  void load_shader_object_api();

  /// Validation messages seen; the debug callback holds its address (a
  /// Context never moves). Declared first, so that it outlives the instance.
  std::atomic<uint32_t> message_count_{0};
  Handle<VkInstance> instance_;
  Handle<VkDebugUtilsMessengerEXT> messenger_;
  VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_properties_{};
  std::vector<DeviceReport> reports_;
  DeviceFeatures features_;
  ShaderObjectApi shader_object_api_;
  uint32_t subgroup_size_ = 0;
  uint32_t timestamp_valid_bits_ = 0;
  uint32_t queue_family_ = 0;
  bool validating_ = false;
  bool force_staging_ = false;
  Handle<VkDevice> device_;
  VkQueue queue_ = VK_NULL_HANDLE;
  Handle<VkCommandPool> command_pool_;
  Handle<VkFence> fence_;
  PFN_vkSetDebugUtilsObjectNameEXT set_object_name_ = nullptr;
};

} // namespace vkray::gpu
