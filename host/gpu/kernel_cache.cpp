// kernel_cache.cpp — see kernel_cache.h.
#include "gpu/kernel_cache.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>
#include <vector>

#include <spdlog/spdlog.h>

#include "core/file.h"

namespace vkray::gpu {

namespace fs = std::filesystem;

std::optional<fs::path> kernel_cache_dir() {
  if (const char* disable = std::getenv("MESA_SHADER_CACHE_DISABLE");
      disable != nullptr && std::string_view(disable) != "false" && std::string_view(disable) != "0")
    return std::nullopt;
  if (const char* dir = std::getenv("VKRAY_KERNEL_CACHE_DIR"); dir != nullptr) {
    if (std::string_view(dir) == "off" || *dir == '\0') return std::nullopt;
    return fs::path(dir);
  }
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg == '/')
    return fs::path(xdg) / "vkray" / "kernels";
  if (const char* home = std::getenv("HOME"); home != nullptr && *home == '/')
    return fs::path(home) / ".cache" / "vkray" / "kernels";
  return std::nullopt;
}

void KernelKey::add(std::span<const std::byte> bytes) {
  // FNV-1a (Fowler, Noll and Vo), twice with different offsets and the
  // second stream's bytes rotated, for 128 bits
  constexpr uint64_t prime = 0x100000001b3ull;
  for (std::byte byte : bytes) {
    const auto v = static_cast<uint8_t>(byte);
    a_ = (a_ ^ v) * prime;
    b_ = (b_ ^ static_cast<uint8_t>((v << 3) | (v >> 5))) * prime;
  }
}

std::string KernelKey::hex() const {
  char text[33];
  std::snprintf(text, sizeof text, "%016llx%016llx", static_cast<unsigned long long>(a_),
                static_cast<unsigned long long>(b_));
  return text;
}

fs::path kernel_cache_file(const fs::path& dir, std::string_view name, const KernelKey& key) {
  return dir / (std::string(name) + "-" + key.hex() + ".bin");
}

std::optional<std::string> read_cached_kernel(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad() || bytes.empty()) return std::nullopt;
  return bytes;
}

namespace {

/// Removes the oldest "*.bin" files of `dir` beyond `keep`.
void prune(const fs::path& dir, size_t keep) {
  std::error_code error;
  std::vector<std::pair<fs::file_time_type, fs::path>> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, error))
    if (entry.is_regular_file(error) && entry.path().extension() == ".bin")
      files.emplace_back(entry.last_write_time(error), entry.path());
  if (files.size() <= keep) return;
  std::sort(files.begin(), files.end());
  for (size_t i = 0; i + keep < files.size(); ++i) fs::remove(files[i].second, error);
}

} // namespace

void store_cached_kernel(const fs::path& file, std::string_view bytes, size_t keep) {
  try {
    fs::create_directories(file.parent_path());
    write_file_atomically(file, bytes);
    prune(file.parent_path(), keep);
  } catch (const std::exception& e) {
    spdlog::debug("kernel cache: not stored ({})", e.what());
  }
}

} // namespace vkray::gpu
