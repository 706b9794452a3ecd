// make_renderer.cpp — see make_renderer.h.
#include "app/make_renderer.h"

#include "cpu/autofocus.h"
#include "cpu/cpu_renderer.h"
#include "gpu/gpu_renderer.h"

namespace vkray::app {

std::unique_ptr<Renderer> make_renderer(const SceneBuffers& scene, Integrator integrator,
                                        const KernelOptions& kernel,
                                        const DeviceOptions& device) {
  if (cpu::needs_autofocus(scene)) {
    SceneBuffers focused = scene;
    cpu::resolve_autofocus(focused);
    return make_renderer(focused, integrator, kernel, device);
  }
  if (device.device == "cpu") return std::make_unique<cpu::CpuRenderer>(scene, integrator, kernel);
  gpu::ContextOptions options;
  options.device = device.device;
  options.validate = device.validate;
  options.verbose = device.verbose;
  return std::make_unique<gpu::GpuRenderer>(scene, integrator, kernel, options);
}

} // namespace vkray::app
