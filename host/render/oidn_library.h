// oidn_library.h — Intel Open Image Denoise (OIDN 2.x), loaded at run time.
//
// vkray does not link OIDN: `--denoise` and `vkray denoise` dlopen
// libOpenImageDenoise.so.2 the first time they need it, from the first of
//   1. $VKRAY_OIDN_LIBRARY (the path of the library; set, it must load),
//   2. the Python environment scripts/install-deps.sh installs the pinned
//      pyoidn wheel into, $VKRAY_OIDN_VENV (default
//      ~/.local/share/vkray/oidn-venv): lib/python3.*/site-packages/pyoidn/oidn/lib/,
//   3. the system's library path (dlopen of the bare name).
// Only the few functions of OIDN's C API (OpenImageDenoise/oidn.h) that
// render/denoise.cpp calls are declared here, with OIDN's own names and
// argument order.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace vkray {

// ---- The part of OIDN's C API that vkray calls ------------------------------

using OIDNDevice = struct OIDNDeviceImpl*;
using OIDNFilter = struct OIDNFilterImpl*;
using OIDNBuffer = struct OIDNBufferImpl*;

/// OIDNDeviceType (oidn.h).
enum OIDNDeviceType : int {
  OIDN_DEVICE_TYPE_DEFAULT = 0,
  OIDN_DEVICE_TYPE_CPU = 1,
  OIDN_DEVICE_TYPE_SYCL = 2,
  OIDN_DEVICE_TYPE_CUDA = 3,
  OIDN_DEVICE_TYPE_HIP = 4,
  OIDN_DEVICE_TYPE_METAL = 5,
};

/// OIDNError (oidn.h); OIDN_ERROR_NONE is 0.
enum OIDNError : int { OIDN_ERROR_NONE = 0 };

/// OIDNFormat (oidn.h): vkray passes RGB float pixels only.
enum OIDNFormat : int { OIDN_FORMAT_FLOAT3 = 3 };

/// The loaded library: its functions, and where it came from.
struct OidnLibrary {
  std::string path;   ///< the file dlopen'ed (or the bare soname, from the system path)
  std::string source; ///< "VKRAY_OIDN_LIBRARY", "the Python environment DIR", "the system library path"

  OIDNDevice (*oidnNewDevice)(OIDNDeviceType type) = nullptr;
  void (*oidnCommitDevice)(OIDNDevice device) = nullptr;
  void (*oidnReleaseDevice)(OIDNDevice device) = nullptr;
  int (*oidnGetDeviceInt)(OIDNDevice device, const char* name) = nullptr;
  OIDNError (*oidnGetDeviceError)(OIDNDevice device, const char** out_message) = nullptr;
  OIDNBuffer (*oidnNewBuffer)(OIDNDevice device, size_t byte_size) = nullptr;
  void (*oidnWriteBuffer)(OIDNBuffer buffer, size_t byte_offset, size_t byte_size,
                          const void* src_host_ptr) = nullptr;
  void (*oidnReadBuffer)(OIDNBuffer buffer, size_t byte_offset, size_t byte_size,
                         void* dst_host_ptr) = nullptr;
  void (*oidnReleaseBuffer)(OIDNBuffer buffer) = nullptr;
  OIDNFilter (*oidnNewFilter)(OIDNDevice device, const char* type) = nullptr;
  void (*oidnSetFilterImage)(OIDNFilter filter, const char* name, OIDNBuffer buffer,
                             OIDNFormat format, size_t width, size_t height, size_t byte_offset,
                             size_t pixel_byte_stride, size_t row_byte_stride) = nullptr;
  void (*oidnSetFilterBool)(OIDNFilter filter, const char* name, bool value) = nullptr;
  void (*oidnCommitFilter)(OIDNFilter filter) = nullptr;
  void (*oidnExecuteFilter)(OIDNFilter filter) = nullptr;
  void (*oidnReleaseFilter)(OIDNFilter filter) = nullptr;
};

/// The library, loaded on the first call (later calls return the same one).
/// Throws RuntimeError when it cannot be found or lacks a function: the
/// message names the places looked in and how to install it.
const OidnLibrary& load_oidn();

/// Why load_oidn() would fail, or nothing when it loads (for tests that
/// skip without OIDN).
std::optional<std::string> oidn_unavailable_reason();

/// The Python environment searched second: $VKRAY_OIDN_VENV, else
/// $HOME/.local/share/vkray/oidn-venv.
std::string oidn_venv_dir();

} // namespace vkray
