// device_select.cpp — reporting and ranking the physical devices.
#include "gpu/device_select.h"

#include <algorithm>
#include <cctype>

#include "gpu/vk_check.h"

namespace vkray::gpu {

namespace {

std::string lowercase(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

bool is_decimal(std::string_view text) {
  return !text.empty() && text.size() <= 9 &&
         std::all_of(text.begin(), text.end(),
                     [](unsigned char c) { return std::isdigit(c) != 0; });
}

/// Higher is better for "auto".
int type_rank(VkPhysicalDeviceType type) {
  switch (type) {
  case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
  case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
  case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
  case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
  default: return 0;
  }
}

bool has_device_extension(VkPhysicalDevice device, const char* name) {
  uint32_t count = 0;
  VK_CHECK(vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr));
  std::vector<VkExtensionProperties> extensions(count);
  VK_CHECK(vkEnumerateDeviceExtensionProperties(device, nullptr, &count, extensions.data()));
  return std::any_of(extensions.begin(), extensions.end(), [&](const VkExtensionProperties& e) {
    return std::string_view(e.extensionName) == name;
  });
}

/// Fills everything but `chosen` and `reason` (which says why it is unusable, if so).
DeviceReport report_device(VkPhysicalDevice device, uint32_t index) {
  VkPhysicalDeviceProperties properties{};
  vkGetPhysicalDeviceProperties(device, &properties);

  DeviceReport report;
  report.index = index;
  report.name = properties.deviceName;
  report.type = properties.deviceType;
  report.api_version = properties.apiVersion;

  // Driver identity: core in 1.2, else VK_KHR_driver_properties.
  if (properties.apiVersion >= VK_API_VERSION_1_2 ||
      has_device_extension(device, VK_KHR_DRIVER_PROPERTIES_EXTENSION_NAME)) {
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 properties2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2,
                                            &driver};
    vkGetPhysicalDeviceProperties2(device, &properties2);
    report.driver_id = driver.driverID;
    report.driver_name = driver.driverName;
    report.driver_info = driver.driverInfo;
  }

  // A compute queue family; prefer one with timestamps for GpuTimer.
  uint32_t family_count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &family_count, nullptr);
  std::vector<VkQueueFamilyProperties> families(family_count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &family_count, families.data());
  std::optional<uint32_t> compute_family;
  for (uint32_t i = 0; i < family_count; ++i) {
    if ((families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) == 0 || families[i].queueCount == 0)
      continue;
    if (!compute_family ||
        (families[*compute_family].timestampValidBits == 0 && families[i].timestampValidBits > 0))
      compute_family = i;
  }

  if (properties.apiVersion < min_device_api_version) {
    report.reason = "rejected: Vulkan " + api_version_string(properties.apiVersion) + " < " +
                    api_version_string(min_device_api_version) + " required";
  } else if (!compute_family) {
    report.reason = "rejected: no queue family with compute support";
  } else {
    report.usable = true;
    report.queue_family = *compute_family;
  }
  return report;
}

/// Does `report` match a selector other than "auto"?
bool matches(const DeviceReport& report, std::string_view selector) {
  if (lowercase(selector) == "lavapipe") return report.driver_id == VK_DRIVER_ID_MESA_LLVMPIPE;
  if (is_decimal(selector)) return std::to_string(report.index) == std::string(selector);
  return lowercase(report.name).find(lowercase(selector)) != std::string::npos;
}

/// "device 0 'llvmpipe (...)' (cpu)"
std::string device_label(const DeviceReport& report) {
  return "device " + std::to_string(report.index) + " '" + report.name + "' (" +
         device_type_name(report.type) + ")";
}

/// Shortens "Mesa 25.0.7-2~bpo12+1 (LLVM 15.0.6)" to "Mesa 25.0.7"; other
/// drivers report only a version in driverInfo, so prefix their name.
std::string short_driver(const DeviceReport& report) {
  const std::string_view info = report.driver_info;
  if (info.starts_with("Mesa ")) {
    const size_t end = info.find_first_of("-~ (", 5);
    return std::string(info.substr(0, end));
  }
  if (report.driver_name.empty()) return std::string(info);
  if (info.empty()) return report.driver_name;
  return report.driver_name + " " + std::string(info);
}

} // namespace

const char* device_type_name(VkPhysicalDeviceType type) {
  switch (type) {
  case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
  case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
  case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
  case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
  default: return "other";
  }
}

std::string api_version_string(uint32_t version) {
  return std::to_string(VK_API_VERSION_MAJOR(version)) + "." +
         std::to_string(VK_API_VERSION_MINOR(version)) + "." +
         std::to_string(VK_API_VERSION_PATCH(version));
}

std::string DeviceReport::describe() const {
  std::string driver = short_driver(*this);
  return name + " [" + device_type_name(type) + (driver.empty() ? "" : ", " + driver) +
         ", Vulkan " + api_version_string(api_version) + "]";
}

DeviceSelection select_device(VkInstance instance, std::string_view selector) {
  DeviceSelection selection;
  uint32_t count = 0;
  VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
  selection.devices.resize(count);
  VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, selection.devices.data()));
  selection.devices.resize(count);

  for (uint32_t i = 0; i < count; ++i)
    selection.reports.push_back(report_device(selection.devices[i], i));

  selection.chosen = apply_selector(selection.reports, selector);
  return selection;
}

std::optional<uint32_t> apply_selector(std::vector<DeviceReport>& reports,
                                       std::string_view selector) {
  // Apply the selector to the usable devices, then rank the candidates left.
  const bool automatic = lowercase(selector) == "auto";
  std::vector<bool> candidate(reports.size(), false);
  for (size_t i = 0; i < reports.size(); ++i) {
    DeviceReport& report = reports[i];
    const bool match = automatic || matches(report, selector);
    candidate[i] = report.usable && match;
    if (match) continue;
    const std::string mismatch = "does not match --device '" + std::string(selector) + "'";
    report.reason = report.usable ? "rejected: " + mismatch : report.reason + "; " + mismatch;
  }
  std::optional<size_t> chosen;
  for (size_t i = 0; i < reports.size(); ++i)
    if (candidate[i] && (!chosen || type_rank(reports[i].type) > type_rank(reports[*chosen].type)))
      chosen = i;
  if (!chosen) return std::nullopt;

  DeviceReport& best = reports[*chosen];
  best.chosen = true;
  best.reason = automatic ? std::string("chosen: best device type (") +
                                device_type_name(best.type) + ") for --device auto"
                          : "chosen: matches --device '" + std::string(selector) + "'";
  for (size_t i = 0; i < reports.size(); ++i) {
    if (!candidate[i] || i == *chosen) continue;
    reports[i].reason =
        type_rank(reports[i].type) < type_rank(best.type)
            ? "rejected: lower rank than " + device_label(best)
            : "rejected: same rank as " + device_label(best) + ", which comes first";
  }
  return static_cast<uint32_t>(*chosen);
}

std::string no_device_message(const DeviceSelection& selection, std::string_view selector) {
  std::string message;
  if (selection.reports.empty()) {
    message =
        "no Vulkan device found (for a CPU device, install Mesa's lavapipe: mesa-vulkan-drivers; "
        "or render with --device cpu)";
    return message;
  }
  message = "no usable Vulkan device matches --device '" + std::string(selector) + "'";
  if (is_decimal(selector) && std::stoul(std::string(selector)) >= selection.reports.size())
    message += " (index out of range: " + std::to_string(selection.reports.size()) + " device" +
               (selection.reports.size() == 1 ? "" : "s") + ")";
  message += "; devices seen:";
  for (const DeviceReport& report : selection.reports)
    message +=
        "\n  [" + std::to_string(report.index) + "] " + report.describe() + ": " + report.reason;
  message += "\n--device takes auto, cpu, lavapipe, a device index or part of a device name";
  return message;
}

} // namespace vkray::gpu
