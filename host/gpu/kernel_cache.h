// kernel_cache.h — vkray's cache of compiled kernels: the driver's own binary
// of each kernel (VK_EXT_shader_object's vkGetShaderBinaryDataEXT), one file
// per kernel and specialization, so that a second run starts from it.
//
// On lavapipe the binary is the kernel's NIR after spirv_to_nir and lowering:
// with it, vkCreateShadersEXT skips the 0.3-0.5 s those take for the path
// tracer's megakernel, and Mesa's own disk cache (MESA_SHADER_CACHE_DIR)
// supplies the LLVM machine code. The driver checks each binary (its UUID and
// a SHA-1 of the data) and refuses a stale or damaged one; vkray then compiles
// from SPIR-V and replaces the file.
//
// Where: $VKRAY_KERNEL_CACHE_DIR, else $XDG_CACHE_HOME/vkray/kernels, else
// ~/.cache/vkray/kernels. Off when VKRAY_KERNEL_CACHE_DIR is "off" or
// MESA_SHADER_CACHE_DISABLE is set (a cold start, as the benchmarks time it).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace vkray::gpu {

/// The cache directory, or nothing when the cache is off (see above).
std::optional<std::filesystem::path> kernel_cache_dir();

/// A 128-bit FNV-1a key (32 hex digits) of everything a binary depends on:
/// the bytes given (SPIR-V, specialization, layout, the driver's binary UUID).
class KernelKey {
public:
  /// Adds bytes to the key.
  void add(std::span<const std::byte> bytes);
  /// Adds a value's bytes.
  template <typename T> void add_value(const T& value) {
    add(std::as_bytes(std::span<const T>(&value, 1)));
  }
  /// The key as 32 lower-case hex digits.
  std::string hex() const;

private:
  uint64_t a_ = 0xcbf29ce484222325ull;
  uint64_t b_ = 0x84222325cbf29ce4ull;
};

/// The file of a kernel in `dir`: "<name>-<key>.bin".
std::filesystem::path kernel_cache_file(const std::filesystem::path& dir, std::string_view name,
                                        const KernelKey& key);

/// The bytes of a cached kernel; nothing when the file is absent or unreadable.
std::optional<std::string> read_cached_kernel(const std::filesystem::path& file);

/// Stores a kernel's binary (atomically: a temporary file renamed), and
/// removes the oldest files beyond `keep`. A cache is a convenience: a
/// failure is logged at debug level and otherwise ignored.
void store_cached_kernel(const std::filesystem::path& file, std::string_view bytes,
                         size_t keep = 64);

} // namespace vkray::gpu
