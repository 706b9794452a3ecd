// image_codec.cpp — finding and loading libvkray_oiio.so (see image_codec.h).
#include "core/image_codec.h"

#include <dlfcn.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <system_error>

#include "core/error.h"

#ifndef VKRAY_IMAGE_MODULE_DIR
#define VKRAY_IMAGE_MODULE_DIR ""
#endif

namespace vkray {

namespace {

namespace fs = std::filesystem;

constexpr const char* module_name = "libvkray_oiio.so";

std::atomic<const ImageCodec*> loaded{nullptr};

/// The codec of the module at `path`, or nullptr with the reason appended
/// to `tried`.
const ImageCodec* load_from(const std::string& path, const std::string& where, std::string& tried) {
  // RTLD_LOCAL: OpenImageIO's libraries stay out of the global scope, which
  // the loader searches for every symbol of every later library (Vulkan's ICDs)
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    tried += "\n  " + where + ": " + (why ? why : path + ": not loadable");
    return nullptr;
  }
  auto entry = reinterpret_cast<ImageCodecEntry>(dlsym(handle, IMAGE_CODEC_ENTRY));
  const ImageCodec* codec = entry ? entry(IMAGE_CODEC_ABI) : nullptr;
  if (!codec) {
    tried += "\n  " + where + ": " + path +
             (entry ? ": built for another vkray (its interface differs)" : ": not vkray's image module");
    dlclose(handle);
  }
  return codec; // the handle stays open for the process's life
}

const ImageCodec* load_module() {
  std::string tried;
  if (const char* path = std::getenv("VKRAY_IMAGE_MODULE"); path && *path) {
    if (const ImageCodec* codec = load_from(path, "VKRAY_IMAGE_MODULE", tried)) return codec;
    throw RuntimeError("cannot load vkray's image module (OpenImageIO) from $VKRAY_IMAGE_MODULE:" +
                       tried);
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  std::vector<std::pair<fs::path, std::string>> places;
  if (!ec) places.push_back({exe.parent_path() / module_name, "beside the executable"});
  if (*VKRAY_IMAGE_MODULE_DIR)
    places.push_back({fs::path(VKRAY_IMAGE_MODULE_DIR) / module_name, "the build folder"});
  for (const auto& [path, where] : places) {
    if (!fs::exists(path, ec)) {
      tried += "\n  " + where + ": no " + path.string();
      continue;
    }
    if (const ImageCodec* codec = load_from(path.string(), where, tried)) return codec;
  }
  throw RuntimeError("cannot load vkray's image module (OpenImageIO, needed to read images and to "
                     "write formats other than PNG); build it with vkray (cmake --build BUILD), or "
                     "set VKRAY_IMAGE_MODULE to its path. Looked in:" + tried);
}

} // namespace

const ImageCodec& image_codec() {
  if (const ImageCodec* codec = loaded.load(std::memory_order_acquire)) return *codec;
  static std::mutex mutex; // a failed load is tried again by the next call
  std::lock_guard lock(mutex);
  if (const ImageCodec* codec = loaded.load(std::memory_order_acquire)) return *codec;
  const ImageCodec* codec = load_module();
  loaded.store(codec, std::memory_order_release);
  return *codec;
}

bool image_codec_loaded() { return loaded.load(std::memory_order_acquire) != nullptr; }

} // namespace vkray
