// limits.h — how much of the machine one input may take, checked before
// allocating: each limit exceeded is bad input (exit 2) whose message names
// the file, the limit and, where raising it makes sense, how.
//
// The defaults are documented in docs/limits.md; VKRAY_MAX_MEMORY (bytes, or
// with a K, M, G suffix) raises or lowers the memory ones together.
#pragma once

#include <cstdint>
#include <string>

namespace vkray {

/// The memory budget that the byte limits below derive from: VKRAY_MAX_MEMORY
/// when set (bytes, or a number with a K, M or G suffix), else 8 GiB.
uint64_t max_memory_bytes();

/// The most bytes of one input file read into memory: max_memory_bytes() / 4.
uint64_t max_input_file_bytes();

/// The most pixels of one image, read (a texture) or rendered (the film),
/// each held as 16 bytes of float RGBA and copied: max_memory_bytes() / 32
/// (2^28 at the default).
uint64_t max_texels();

/// The most bytes a CS488 Lua script may allocate: max_memory_bytes() / 8.
uint64_t max_lua_bytes();

/// The most Lua VM instructions a CS488 script may run (3 10^8, a few seconds);
/// VKRAY_MAX_LUA_STEPS overrides it.
uint64_t max_lua_steps();

/// The most instances (shapes) a scene may hold once its hierarchy is
/// flattened: 2^24, or max_memory_bytes() / 2048 when that is less (4 Mi
/// at the default; a shape, its BVH entries, its GPU record and the copies
/// made on the way take about that).
uint64_t max_instances();

/// The deepest hierarchy (glTF nodes, Lua gr.node chains) and JSON nesting read.
inline constexpr int max_hierarchy_depth = 1000;

/// How to raise the memory limits, for the messages: "(set VKRAY_MAX_MEMORY to raise it)".
std::string raise_memory_hint();

/// "1.5 GiB", "300 MiB", "12 KiB", "17 bytes".
std::string format_bytes(uint64_t bytes);

} // namespace vkray
