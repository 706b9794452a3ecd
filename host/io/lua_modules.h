// lua_modules.h — the Lua chunks a CS488 script runs as: the script itself
// and the modules it loads with vkray's sandboxed `require`
// (docs/cs488-lua.md), and where in them a message or a call belongs.
//
// Each chunk runs under a fixed short name ("=vkray-cs488-script",
// "=vkray-cs488-module-K"): Lua prefixes its messages with "NAME:LINE:" and
// shortens long names, so a fixed one is recognised and replaced by the file
// as the user spelled it, however long.
//
// require(name) loads NAME.lua from the script's own folder only: NAME is
// letters, digits, '_' and '-' (no paths, no "..", no dots: Lua's "a.b" for
// a/b.lua is refused), the file is Lua text (no binary chunks, no C
// modules). The module runs once, in the script's state and globals and
// under its step budget, with the arguments (NAME, FILE) as Lua 5.4's
// loaders get; its value (true for nil) is cached by NAME as in Lua's
// package.loaded, and each later require returns it. A module that requires
// itself while it loads is an error.
#pragma once

#include <string>
#include <string_view>

#include <lua.hpp>

#include "io/lua_api.h"

namespace vkray {

/// The start of every chunk name of the script's.
inline constexpr const char* lua_chunk_prefix = "=vkray-cs488-";
/// The chunk name of the script.
inline constexpr const char* lua_script_chunk = "=vkray-cs488-script";

/// Registers the global `require` in `L`; `builder` must outlive the state.
void open_require(lua_State* L, LuaSceneBuilder& builder);

/// The file chunk `chunk` stands for (a lua_Debug source or the head of a
/// message, with or without the leading '='), as the user spelled it; "" if
/// it is none of the script's chunks.
std::string lua_chunk_file(const LuaSceneBuilder& builder, std::string_view chunk);

/// The innermost running line of the script or of a module; line 0 if none.
LuaLocation lua_location(lua_State* L, const LuaSceneBuilder& builder);

/// "FILE:LINE: problem" from a Lua message that starts "CHUNK:LINE: " (or
/// "CHUNK: ") of one of the script's chunks; else "WHERE: message" (WHERE a
/// "CHUNK:LINE" of the message handler, or "" for the script's name).
std::string lua_located(const LuaSceneBuilder& builder, const std::string& message,
                        const std::string& where);

} // namespace vkray
