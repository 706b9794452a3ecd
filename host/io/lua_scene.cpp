// lua_scene.cpp — see lua_scene.h: runs a CS488 script in a sandboxed Lua
// 5.4 state and reports its errors at the lines of the script and of the
// modules it requires (io/lua_modules.h).
#include "io/lua_scene.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include <lua.hpp>

#include "core/error.h"
#include "core/file.h"
#include "io/lua_api.h"
#include "io/lua_modules.h"

namespace vkray {

namespace {

struct StateCloser {
  void operator()(lua_State* L) const { lua_close(L); }
};

/// print, to stderr: stdout carries only vkray's --json summary.
int print_to_stderr(lua_State* L) {
  int n = lua_gettop(L);
  for (int i = 1; i <= n; ++i) {
    size_t length = 0;
    const char* text = luaL_tolstring(L, i, &length);
    if (i > 1) std::fputc('\t', stderr);
    std::fwrite(text, 1, length, stderr);
    lua_pop(L, 1);
  }
  std::fputc('\n', stderr);
  return 0;
}

/// The safe standard libraries: no io, os, package or debug, and no way to
/// read files or load bytecode from the base library (require, which reads
/// only NAME.lua beside the script, is io/lua_modules.h's).
void open_safe_libraries(lua_State* L) {
  const luaL_Reg libraries[] = {{LUA_GNAME, luaopen_base},        {LUA_TABLIBNAME, luaopen_table},
                                {LUA_STRLIBNAME, luaopen_string}, {LUA_MATHLIBNAME, luaopen_math},
                                {LUA_UTF8LIBNAME, luaopen_utf8},  {LUA_COLIBNAME, luaopen_coroutine}};
  for (const luaL_Reg& library : libraries) {
    luaL_requiref(L, library.name, library.func, 1);
    lua_pop(L, 1);
  }
  for (const char* unsafe : {"dofile", "loadfile", "load"}) {
    lua_pushnil(L);
    lua_setglobal(L, unsafe);
  }
  lua_pushcfunction(L, print_to_stderr);
  lua_setglobal(L, "print");
}

/// The message handler of lua_pcall: prepends "CHUNK:LINE\n" to the
/// message, for the innermost line of the script or of a module on the stack
/// ("\n" if none), for errors whose message carries no position (error(x, 0),
/// error objects). Uses no C++ objects: anything here may raise a Lua error.
int message_handler(lua_State* L) {
  const char* message = nullptr;
  if (lua_type(L, 1) == LUA_TSTRING) {
    message = lua_tostring(L, 1);
  } else if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING) {
    message = lua_tostring(L, -1);
  } else {
    message = lua_pushfstring(L, "error object is a %s value", luaL_typename(L, 1));
  }
  lua_Debug ar;
  for (int level = 1; lua_getstack(L, level, &ar); ++level) {
    if (lua_getinfo(L, "Sl", &ar) && ar.currentline > 0 &&
        std::strncmp(ar.source, lua_chunk_prefix, std::strlen(lua_chunk_prefix)) == 0) {
      lua_pushfstring(L, "%s:%d\n%s", ar.source + 1, ar.currentline, message);
      return 1;
    }
  }
  lua_pushfstring(L, "\n%s", message);
  return 1;
}

/// The count hook of a step budget: a Lua error, located at the line the
/// script had reached, once the budget is spent.
void budget_hook(lua_State* L, lua_Debug*) {
  luaL_error(L, "the script ran past its step budget (an endless loop?)");
}

} // namespace

Background cs488_background() {
  Background background;
  background.type = BackgroundType::gradient;
  background.top = {0.2f, 0.35f, 0.75f};
  background.bottom = {0.95f, 0.95f, 1.0f};
  return background;
}

Scene parse_lua_scene(std::string_view text, const std::string& filename, int max_steps) {
  LuaSceneBuilder builder;
  builder.filename = filename;
  builder.base_dir = std::filesystem::path(filename).parent_path();
  builder.scene.background = cs488_background();
  builder.scene.settings.integrator = Integrator::whitted;

  std::unique_ptr<lua_State, StateCloser> state(luaL_newstate());
  if (!state) throw RuntimeError(filename + ": cannot create a Lua state (out of memory)");
  lua_State* L = state.get();
  open_safe_libraries(L);
  open_gr(L, builder);
  open_require(L, builder);
  if (max_steps > 0) lua_sethook(L, budget_hook, LUA_MASKCOUNT, max_steps);

  // the script, as text only (binary chunks are refused)
  if (luaL_loadbufferx(L, text.data(), text.size(), lua_script_chunk, "t") != LUA_OK)
    throw InputError(lua_located(builder, lua_tostring(L, -1), ""));
  lua_pushcfunction(L, message_handler);
  lua_insert(L, -2);
  if (lua_pcall(L, 0, 0, -2) != LUA_OK) {
    std::string raw = lua_tostring(L, -1);
    size_t newline = raw.find('\n');
    throw InputError(lua_located(builder, raw.substr(newline + 1), raw.substr(0, newline)));
  }

  if (builder.render_at.line == 0)
    throw InputError(filename +
                     ": the script never calls gr.render (it hands over the root node, the "
                     "camera, the ambient light and the lights)");
  const LuaLocation& first = builder.render_at;
  for (const LuaLocation& at : builder.ignored_renders) {
    std::string rendered = at.file == first.file ? "line " + std::to_string(first.line)
                                                 : first.file + ":" + std::to_string(first.line);
    std::fprintf(stderr, "vkray: %s:%d: note: another gr.render call; vkray renders the first (%s)\n",
                 at.file.c_str(), at.line, rendered.c_str());
  }
  return std::move(builder.scene);
}

Scene load_lua_scene(const std::filesystem::path& path) {
  const std::string filename = path.string();
  return parse_lua_scene(read_input_file(path, filename), filename);
}

} // namespace vkray
