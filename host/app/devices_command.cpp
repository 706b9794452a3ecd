// devices_command.cpp — `vkray devices`: every Vulkan device the loader
// sees, and which one `--device auto` picks and why.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "app/render_command.h"
#include "gpu/context.h"

namespace vkray::app {

int run_devices(bool json) {
  std::vector<gpu::DeviceReport> reports = gpu::Context::list_devices();
  if (json) {
    nlohmann::json list = nlohmann::json::array();
    for (const gpu::DeviceReport& r : reports) {
      list.push_back({{"index", r.index},
                      {"name", r.name},
                      {"type", gpu::device_type_name(r.type)},
                      {"driver", r.driver_name},
                      {"driver_info", r.driver_info},
                      {"api_version", gpu::api_version_string(r.api_version)},
                      {"usable", r.usable},
                      {"chosen_by_auto", r.chosen},
                      {"reason", r.reason}});
    }
    std::printf("%s\n", list.dump().c_str());
    return 0;
  }
  if (reports.empty()) std::printf("no Vulkan devices (install mesa-vulkan-drivers for lavapipe)\n");
  for (const gpu::DeviceReport& r : reports) {
    std::printf("%u: %s\n   %s\n", r.index, r.describe().c_str(), r.reason.c_str());
  }
  std::printf("--device cpu: the C++ reference tracer\n");
  return 0;
}

} // namespace vkray::app
