// device_select.h — which physical device vkray runs on, and why.
//
// Every physical device gets a DeviceReport: whether vkray could use it
// (Vulkan >= 1.2, a queue family with compute) and whether it was chosen, with
// the reason in words. The selector is the `--device` option:
//   "auto"       the best type: discrete GPU > integrated > virtual > CPU;
//                ties go to the lower index
//   "lavapipe"   the device whose driver is Mesa's llvmpipe
//   "2"          the device at that index of vkEnumeratePhysicalDevices
//   "rtx"        any other text: a case-insensitive substring of the name
// ("cpu", the C++ reference tracer, is handled before Vulkan is touched.)
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <vulkan/vulkan.h>

namespace vkray::gpu {

/// Oldest device Vulkan version vkray runs on.
inline constexpr uint32_t min_device_api_version = VK_API_VERSION_1_2;

/// What device selection found out about one physical device.
struct DeviceReport {
  uint32_t index = 0; ///< position in vkEnumeratePhysicalDevices
  std::string name;   ///< deviceName
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER; ///< deviceType
  VkDriverId driver_id = static_cast<VkDriverId>(0);         ///< 0 when the driver does not say
  std::string driver_name;                                   ///< "llvmpipe", "NVIDIA", ...
  std::string driver_info;   ///< "Mesa 25.0.7-2~bpo12+1 (LLVM 15.0.6)"
  uint32_t api_version = 0;  ///< the device's Vulkan version
  uint32_t queue_family = 0; ///< the compute queue family vkray would use (when usable)
  bool usable = false;       ///< vkray could run on it (Vulkan >= 1.2, a compute queue)
  bool chosen = false;       ///< the device selected
  std::string reason;        ///< "chosen: ..." or "rejected: ..."

  /// One line: "llvmpipe (LLVM 15.0.6, 256 bits) [cpu, Mesa 25.0.7, Vulkan 1.4.305]".
  std::string describe() const;
};

/// "discrete GPU", "integrated GPU", "virtual GPU", "cpu" or "other".
const char* device_type_name(VkPhysicalDeviceType type);

/// "1.4.305" for a VK_MAKE_API_VERSION value.
std::string api_version_string(uint32_t version);

/// The outcome of selection: a report per device, and the chosen one if any.
struct DeviceSelection {
  std::vector<VkPhysicalDevice> devices; ///< in enumeration order, parallel to `reports`
  std::vector<DeviceReport> reports;     ///< one per device
  std::optional<uint32_t> chosen;        ///< index into both vectors; empty when nothing fits
};

/// Enumerates and reports every physical device of `instance` and applies
/// `selector` (see above). Does not throw when nothing matches: `chosen` is
/// empty then, and no_device_message() says why. Throws on Vulkan errors.
DeviceSelection select_device(VkInstance instance, std::string_view selector);

/// The selection step of select_device, on reports already filled in (index,
/// name, type, driver_id, usable, and `reason` for the unusable ones): sets
/// `chosen` and `reason` on every report and returns the position of the
/// chosen one. Touches no Vulkan object, so tests can feed it made-up devices.
std::optional<uint32_t> apply_selector(std::vector<DeviceReport>& reports,
                                       std::string_view selector);

/// The error text for a selection with nothing chosen: the selector, and
/// every device seen with the reason it was rejected.
std::string no_device_message(const DeviceSelection& selection, std::string_view selector);

} // namespace vkray::gpu
