// lua_scene.cpp — see lua_scene.h: runs a CS488 script in a sandboxed Lua
// 5.4 state and reports its errors at the lines of the script and of the
// modules it requires (io/lua_modules.h).
#include "io/lua_scene.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include <lua.hpp>

#include "core/error.h"
#include "core/file.h"
#include "core/limits.h"
#include "io/lua_api.h"
#include "io/lua_budget.h"
#include "io/lua_modules.h"
#include "io/lua_patterns.h"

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

/// setmetatable without finalizers: Lua 5.4 runs __gc with debug hooks off
/// (lgc.c, GCTM), so a finalizer's endless loop would escape the step budget.
/// A metatable that has __gc when it is set is refused; one given __gc later
/// does not mark its object for finalization (Lua 5.4 manual, section 2.5.3).
int setmetatable_without_gc(lua_State* L) {
  lua_pushliteral(L, "__gc");
  if (lua_type(L, 2) == LUA_TTABLE && lua_rawget(L, 2) != LUA_TNIL)
    return luaL_error(L, "setmetatable: vkray's sandbox runs no finalizers (__gc): they escape "
                         "the step budget");
  lua_settop(L, 2);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, 2, 1);
  return 1;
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
  bound_lua_patterns(L); // matching runs in C, beyond the step budget's hook
  bound_lua_loops(L);    // and so do string.rep's and table.move's loops
  lua_getglobal(L, "setmetatable");
  lua_pushcclosure(L, setmetatable_without_gc, 1);
  lua_setglobal(L, "setmetatable");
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

/// Outside a protected call (opening the libraries) a Lua error has nowhere
/// to go: say so and stop, as Lua's own panic does, but in one line.
int panic(lua_State* L) {
  const char* message = lua_tostring(L, -1);
  std::fprintf(stderr, "vkray: error: Lua: %s\n", message != nullptr ? message : "unknown error");
  std::fflush(stderr);
  std::_Exit(1);
}

} // namespace

Background cs488_background() {
  Background background;
  background.type = BackgroundType::gradient;
  background.top = {0.2f, 0.35f, 0.75f};
  background.bottom = {0.95f, 0.95f, 1.0f};
  return background;
}

Scene parse_lua_scene(std::string_view text, const std::string& filename, uint64_t max_steps) {
  LuaSceneBuilder builder;
  builder.filename = filename;
  builder.base_dir = std::filesystem::path(filename).parent_path();
  builder.scene.background = cs488_background();
  builder.scene.settings.integrator = Integrator::whitted;

  // declared before the state, which its allocator uses until lua_close
  LuaBudget budget;
  budget.max_bytes = size_t(max_lua_bytes());
  budget.default_steps = max_steps == 0;
  budget.steps_left = max_steps > 0 ? max_steps : max_lua_steps();
  budget.hook_interval = int(std::min<uint64_t>(budget.steps_left, 1'000'000));
  std::unique_ptr<lua_State, StateCloser> state(lua_newstate(budget_alloc, &budget));
  if (!state) throw RuntimeError(filename + ": cannot create a Lua state (out of memory)");
  lua_State* L = state.get();
  lua_atpanic(L, panic);
  open_safe_libraries(L);
  open_gr(L, builder);
  open_require(L, builder);
  lua_sethook(L, budget_hook, LUA_MASKCOUNT, budget.hook_interval);

  // the script, as text only (binary chunks are refused)
  if (luaL_loadbufferx(L, text.data(), text.size(), lua_script_chunk, "t") != LUA_OK)
    throw InputError(lua_located(builder, lua_tostring(L, -1), ""));
  lua_pushcfunction(L, message_handler);
  lua_insert(L, -2);
  if (const int status = lua_pcall(L, 0, 0, -2); status != LUA_OK) {
    if (status == LUA_ERRMEM || budget.out_of_memory)
      throw InputError(filename + ": the script allocated more than the " +
                       format_bytes(budget.max_bytes) + " a Lua script may use " +
                       raise_memory_hint());
    const char* message = lua_tostring(L, -1);
    std::string raw = message != nullptr ? message : "\nthe error object is not a string";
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
