// lua_scene.h — CS488 A4 Lua scene scripts (docs/cs488-lua.md).
//
// The script runs in an embedded Lua 5.4 with only the safe standard
// libraries (base without dofile, loadfile and load; string, table, math,
// utf8, coroutine; print writes to stderr), a sandboxed require that loads
// NAME.lua from the script's folder only (io/lua_modules.h), and the `gr`
// table of io/lua_api.h. What the first gr.render call hands over becomes the Scene:
// camera, image size, output name (Scene::output), ambient light, point
// lights and the node tree flattened into shapes. Misses see a vertical
// gradient background; the integrator is Whitted.
//
// Every error throws InputError "FILE:LINE: problem", LINE being the
// script's line (of the call that failed, of a Lua runtime error, or where a
// syntax error was found), or "FILE: problem" where no line applies; FILE is
// the module's file (DIR/NAME.lua) for an error inside a required module.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "scene/scene.h"

namespace vkray {

/// The background of CS488 scenes: by ray direction, from `bottom` straight
/// down to `top` straight up.
Background cs488_background();

/// Runs the script at `path`; messages and mesh paths start from `path` as
/// spelled. A missing or unreadable file: "FILE: cannot open file: reason".
Scene load_lua_scene(const std::filesystem::path& path);

/// Runs the script `text`; `filename` names it in messages and its folder
/// is where mesh paths start. A script that runs more than `max_steps` Lua
/// VM instructions (0: max_lua_steps(), core/limits.h) stops with an
/// InputError at its line, the modules it requires counted in; one that
/// allocates more than max_lua_bytes() stops with an InputError naming the
/// limit. Both bound what a hostile script can do (endless loops, string
/// doubling).
Scene parse_lua_scene(std::string_view text, const std::string& filename, uint64_t max_steps = 0);

} // namespace vkray
