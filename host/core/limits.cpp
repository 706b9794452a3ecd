// limits.cpp — see limits.h.
#include "core/limits.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace vkray {
namespace {

/// VKRAY_MAX_... as a count with an optional K, M, G (powers of 1024) suffix;
/// `fallback` when unset, empty or not a positive number.
uint64_t env_amount(const char* name, uint64_t fallback) {
  const char* text = std::getenv(name);
  if (text == nullptr || *text == '\0') return fallback;
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text, &end, 10);
  uint64_t scale = 1;
  switch (*end) {
  case 'k': case 'K': scale = uint64_t(1) << 10; ++end; break;
  case 'm': case 'M': scale = uint64_t(1) << 20; ++end; break;
  case 'g': case 'G': scale = uint64_t(1) << 30; ++end; break;
  default: break;
  }
  if (value == 0 || *end != '\0' || value > UINT64_MAX / scale) return fallback;
  return uint64_t(value) * scale;
}

} // namespace

uint64_t max_memory_bytes() { return env_amount("VKRAY_MAX_MEMORY", uint64_t(8) << 30); }
uint64_t max_input_file_bytes() { return max_memory_bytes() / 4; }
uint64_t max_texels() { return max_memory_bytes() / 32; }
uint64_t max_lua_bytes() { return max_memory_bytes() / 8; }
uint64_t max_lua_steps() { return env_amount("VKRAY_MAX_LUA_STEPS", uint64_t(300'000'000)); }

uint64_t max_instances() {
  const uint64_t by_memory = max_memory_bytes() / 2048;
  return by_memory < (uint64_t(1) << 24) ? by_memory : uint64_t(1) << 24;
}

std::string raise_memory_hint() { return "(set VKRAY_MAX_MEMORY to raise it)"; }

std::string format_bytes(uint64_t bytes) {
  const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB"};
  double value = double(bytes);
  int unit = 0;
  while (value >= 1024.0 && unit < 4) {
    value /= 1024.0;
    ++unit;
  }
  char text[32];
  if (unit == 0) std::snprintf(text, sizeof text, "%llu bytes", static_cast<unsigned long long>(bytes));
  else std::snprintf(text, sizeof text, "%.4g %s", value, units[unit]);
  return text;
}

} // namespace vkray
