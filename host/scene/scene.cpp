// scene.cpp — the names of the scene model's enumerations, as files and the
// command line spell them.
#include "scene/scene.h"

#include <algorithm>

#include <utility>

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

constexpr std::pair<Aov, const char*> aov_table[] = {
    {Aov::albedo, "albedo"},
    {Aov::normal, "normal"},
    {Aov::depth, "depth"},
};

} // namespace

const char* aov_name(Aov aov) {
  for (const auto& [value, name] : aov_table)
    if (value == aov) return name;
  return "unknown";
}

std::optional<Aov> aov_from_name(std::string_view name) {
  for (const auto& [value, entry] : aov_table)
    if (name == entry) return value;
  return std::nullopt;
}

std::string aov_names() {
  std::string names;
  for (const auto& [value, name] : aov_table) {
    if (!names.empty()) names += ", ";
    names += name;
  }
  return names;
}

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

float glossiness_of_roughness(float r) { return r > 0 ? std::max(2 / (r * r) - 2, 1e-3f) : 0; }

} // namespace vkray
