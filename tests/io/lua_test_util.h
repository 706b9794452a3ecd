// lua_test_util.h — helpers shared by the CS488 Lua importer tests.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "core/error.h"
#include "io/load_scene.h"
#include "io/lua_scene.h"

#ifndef VKRAY_SOURCE_DIR
#error "VKRAY_SOURCE_DIR must name the source tree"
#endif

namespace vkray::test_lua {

/// tests/io/lua/ and its bad/ folder, with a trailing slash.
inline const std::string lua_dir = VKRAY_SOURCE_DIR "/tests/io/lua/";
inline const std::string bad_dir = lua_dir + "bad/";

/// The message of the InputError that loading `path` throws, or "(no error)".
inline std::string load_error(const std::string& path) {
  try {
    load_scene(path);
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

/// The same for the script `text` run as if it were the file `path` (its
/// meshes and modules are looked for beside it), under `max_steps` (0: none).
inline std::string parse_error(const std::string& text, const std::string& path, int max_steps = 0) {
  try {
    parse_lua_scene(text, path, max_steps);
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

} // namespace vkray::test_lua
