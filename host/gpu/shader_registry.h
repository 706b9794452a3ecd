// shader_registry.h — the kernels' SPIR-V, compiled at build time and
// embedded in the executable (cmake/shaders.cmake generates the table).
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace vkray {

/// The SPIR-V words of kernel `name` (whitted, debug, rng_test); empty if unknown.
std::span<const uint32_t> shader_spirv(std::string_view name);

} // namespace vkray
