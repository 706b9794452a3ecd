// scene.cpp — the names of the scene model's enumerations, as files and the
// command line spell them.
#include "scene/scene.h"

namespace vkray {

namespace {

struct IntegratorName {
  Integrator integrator;
  const char* name;
};

constexpr IntegratorName integrator_names[] = {
    {Integrator::whitted, "whitted"},
    {Integrator::normals, "normals"},
    {Integrator::heatmap, "heatmap"},
    {Integrator::bounds, "bounds"},
    {Integrator::path, "path"},
};

} // namespace

const char* integrator_name(Integrator integrator) {
  for (const auto& entry : integrator_names)
    if (entry.integrator == integrator) return entry.name;
  return "unknown";
}

std::optional<Integrator> integrator_from_name(std::string_view name) {
  for (const auto& entry : integrator_names)
    if (name == entry.name) return entry.integrator;
  return std::nullopt;
}

} // namespace vkray
