// kernel_options.h — the switches a kernel takes as specialization
// constants, given the same way to the GPU and the CPU reference.
#pragma once

#include <cstdint>

#include "shared/scene_layout.h"

namespace vkray {

struct KernelOptions {
  bool shadows = true;                 ///< whitted.comp SPEC_SHADOWS
  uint32_t debug_mode = DEBUG_NORMALS; ///< debug.comp SPEC_DEBUG_MODE
};

} // namespace vkray
