// vk_check.h — VK_CHECK: turn a failed Vulkan call into a vkray::RuntimeError.
//
//   VK_CHECK(vkCreateBuffer(device, &info, nullptr, &buffer));
//
// throws RuntimeError("vkCreateBuffer(device, &info, nullptr, &buffer) failed:
// VK_ERROR_OUT_OF_DEVICE_MEMORY (host/gpu/buffer.cpp:42)").
#pragma once

#include <vulkan/vulkan.h>

#include "core/error.h"

namespace vkray::gpu {

/// The enumerator's name of `result` ("VK_ERROR_DEVICE_LOST"), or
/// "VK_RESULT_<number>" for a value this build does not know.
const char* vk_result_name(VkResult result);

/// Throws RuntimeError naming the failed call, its VkResult, file and line.
/// Called by VK_CHECK; use it directly where a call needs its own handling.
[[noreturn]] void throw_vk_error(VkResult result, const char* call, const char* file, int line);

} // namespace vkray::gpu

/// Evaluates a Vulkan call once; anything but VK_SUCCESS (including the
/// positive codes VK_INCOMPLETE, VK_TIMEOUT, VK_NOT_READY) throws
/// vkray::RuntimeError with the call text, the VkResult name, file and line.
#define VK_CHECK(call)                                                                             \
  do {                                                                                             \
    const VkResult vkray_vk_check_result_ = (call);                                                \
    if (vkray_vk_check_result_ != VK_SUCCESS)                                                      \
      ::vkray::gpu::throw_vk_error(vkray_vk_check_result_, #call, __FILE__, __LINE__);             \
  } while (false)
