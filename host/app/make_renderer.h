// make_renderer.h — picks the back end for a --device string.
#pragma once

#include <memory>
#include <string>

#include "cpu/integrators.h"
#include "render/renderer.h"
#include "render/scene_buffers.h"

namespace vkray::app {

struct DeviceOptions {
  std::string device = "auto"; ///< auto | lavapipe | cpu | INDEX | NAME-SUBSTRING
  bool validate = false;       ///< Khronos validation layer
  bool verbose = false;        ///< print every device seen and why it was chosen or rejected
};

/// "cpu" gives the C++ reference; anything else a Vulkan renderer. A thin
/// lens without a focus distance is autofocused first (cpu/autofocus.h).
std::unique_ptr<Renderer> make_renderer(const SceneBuffers& scene, Integrator integrator,
                                        const KernelOptions& kernel,
                                        const DeviceOptions& device);

} // namespace vkray::app
