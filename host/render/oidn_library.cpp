// oidn_library.cpp — see oidn_library.h.
#include "render/oidn_library.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <type_traits>
#include <vector>

#include <dlfcn.h>

#include "core/error.h"

namespace vkray {

namespace {

namespace fs = std::filesystem;

constexpr const char* soname = "libOpenImageDenoise.so.2";

std::string install_hint() {
  return "install it with scripts/install-deps.sh (it puts the pinned pyoidn wheel, Intel's "
         "OIDN 2.5.1 build, into " + oidn_venv_dir() +
         "), or set VKRAY_OIDN_LIBRARY to the path of a libOpenImageDenoise.so.2";
}

/// libOpenImageDenoise.so.2 inside the pyoidn wheel of the environment
/// `venv`, or empty when none is there.
std::string venv_library(const fs::path& venv) {
  std::error_code ec;
  std::vector<fs::path> found;
  for (const fs::directory_entry& e : fs::directory_iterator(venv / "lib", ec)) {
    if (e.path().filename().string().rfind("python3", 0) != 0) continue;
    fs::path lib = e.path() / "site-packages/pyoidn/oidn/lib" / soname;
    if (fs::exists(lib, ec)) found.push_back(lib);
  }
  if (found.empty()) return {};
  std::sort(found.begin(), found.end());
  return found.back().string();
}

/// Fills `lib`'s function pointers from `handle`; the name of the first
/// missing one, or empty.
std::string bind_functions(void* handle, OidnLibrary& lib) {
  std::string missing;
  auto bind = [&](auto& fn, const char* name) {
    void* symbol = ::dlsym(handle, name);
    if (!symbol && missing.empty()) missing = name;
    fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(symbol);
  };
  bind(lib.oidnNewDevice, "oidnNewDevice");
  bind(lib.oidnCommitDevice, "oidnCommitDevice");
  bind(lib.oidnReleaseDevice, "oidnReleaseDevice");
  bind(lib.oidnGetDeviceInt, "oidnGetDeviceInt");
  bind(lib.oidnGetDeviceError, "oidnGetDeviceError");
  bind(lib.oidnNewBuffer, "oidnNewBuffer");
  bind(lib.oidnWriteBuffer, "oidnWriteBuffer");
  bind(lib.oidnReadBuffer, "oidnReadBuffer");
  bind(lib.oidnReleaseBuffer, "oidnReleaseBuffer");
  bind(lib.oidnNewFilter, "oidnNewFilter");
  bind(lib.oidnSetFilterImage, "oidnSetFilterImage");
  bind(lib.oidnSetFilterBool, "oidnSetFilterBool");
  bind(lib.oidnCommitFilter, "oidnCommitFilter");
  bind(lib.oidnExecuteFilter, "oidnExecuteFilter");
  bind(lib.oidnReleaseFilter, "oidnReleaseFilter");
  return missing;
}

/// The first library found, in the order of oidn_library.h; throws
/// RuntimeError when none loads. The handle is never closed: OIDN's
/// devices live until the process ends.
OidnLibrary open_library() {
  OidnLibrary lib;
  void* handle = nullptr;
  std::string why;
  if (const char* given = std::getenv("VKRAY_OIDN_LIBRARY"); given && *given) {
    handle = ::dlopen(given, RTLD_NOW | RTLD_LOCAL);
    if (!handle)
      throw RuntimeError(std::string("VKRAY_OIDN_LIBRARY=") + given +
                         ": cannot load Intel Open Image Denoise: " + ::dlerror() + "; " +
                         install_hint());
    lib.path = given;
    lib.source = "VKRAY_OIDN_LIBRARY";
  } else {
    const std::string venv = oidn_venv_dir();
    if (std::string path = venv_library(venv); !path.empty()) {
      handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle) why = std::string("; ") + path + ": " + ::dlerror();
      lib.path = path;
      lib.source = "the Python environment " + venv;
    }
    if (!handle) {
      handle = ::dlopen(soname, RTLD_NOW | RTLD_LOCAL);
      lib.path = soname;
      lib.source = "the system library path";
    }
    if (!handle)
      throw RuntimeError(std::string("Intel Open Image Denoise (") + soname +
                         ") was not found: VKRAY_OIDN_LIBRARY is not set, the Python environment " +
                         venv + " has no pyoidn wheel, and the system library path has no " +
                         soname + why + "; " + install_hint());
  }
  if (std::string missing = bind_functions(handle, lib); !missing.empty())
    throw RuntimeError(lib.path + ": not an Open Image Denoise 2 library (it has no " + missing +
                       "); " + install_hint());
  return lib;
}

std::mutex load_mutex;
std::optional<OidnLibrary> loaded;

} // namespace

std::string oidn_venv_dir() {
  if (const char* venv = std::getenv("VKRAY_OIDN_VENV"); venv && *venv) return venv;
  const char* home = std::getenv("HOME");
  return (fs::path(home ? home : "") / ".local/share/vkray/oidn-venv").string();
}

const OidnLibrary& load_oidn() {
  std::lock_guard lock(load_mutex);
  if (!loaded) loaded = open_library();
  return *loaded;
}

std::optional<std::string> oidn_unavailable_reason() {
  try {
    load_oidn();
    return std::nullopt;
  } catch (const RuntimeError& e) {
    return e.what();
  }
}

} // namespace vkray
