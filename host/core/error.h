// error.h — the two kinds of failure vkray reports, with their exit codes.
#pragma once

#include <stdexcept>
#include <string>

namespace vkray {

/// Exit status for bad input (a scene or option the user must fix).
inline constexpr int exit_bad_input = 2;
/// Exit status for a runtime failure (no device, out of memory, I/O).
inline constexpr int exit_runtime_failure = 1;

/// Bad input: the message names the file and the line, element or JSON path.
class InputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// A failure that is not the user's input: Vulkan, memory, the file system.
class RuntimeError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace vkray
