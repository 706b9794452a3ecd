// lua_modules.cpp — see lua_modules.h. require follows Lua 5.4's
// (Ierusalimschy, de Figueiredo and Celes, "Lua 5.4 Reference Manual" §6.3,
// loadlib.c ll_require): look in a table of loaded modules, else find the
// file, load it as a chunk, call it with (name, file), store its value.
#include "io/lua_modules.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <exception>
#include <filesystem>

#include "core/error.h"
#include "core/file.h"
#include "io/lua_args.h"

namespace vkray {

namespace {

/// Registry key of the table of loaded modules (Lua's package.loaded).
constexpr const char* loaded_key = "vkray.cs488.loaded";
/// Module chunk names: this and the module's number K.
constexpr std::string_view module_chunk = "vkray-cs488-module-";

bool is_module_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) {
           return std::isalnum(c) || c == '_' || c == '-';
         });
}

std::string module_file(const LuaSceneBuilder& b, const std::string& name) {
  return (b.base_dir / (name + ".lua")).string();
}

/// The C++ half of require: checks the name and reads the file. Pushes the
/// file's text, its chunk name and its file name and returns true; or pushes
/// a message and returns false, for the caller to raise once this frame's
/// C++ objects are gone (a Lua error is a longjmp).
bool read_module(lua_State* L, LuaSceneBuilder& b) {
  try {
    LuaArgs args(L, "require");
    std::string name = args.string(1, "name");
    if (name.size() > 4 && name.ends_with(".lua") && is_module_name(name.substr(0, name.size() - 4)))
      args.fail(1, "name", "'" + name + "': name the module without .lua");
    if (!is_module_name(name))
      args.fail(1, "name", "'" + name +
                               "' is not a module name (a module is NAME.lua in the script's "
                               "folder, NAME of letters, digits, '_' and '-': no paths)");
    std::string file = module_file(b, name);
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error))
      args.fail(1, "name", "no module '" + name + "' (" + file + " does not exist)");
    std::string text = read_input_file(file, file);
    auto k = size_t(std::find(b.modules.begin(), b.modules.end(), name) - b.modules.begin());
    if (k == b.modules.size()) b.modules.push_back(name);
    std::string chunk = "=" + std::string(module_chunk) + std::to_string(k);
    lua_pushlstring(L, text.data(), text.size());
    lua_pushstring(L, chunk.c_str());
    lua_pushstring(L, file.c_str());
    return true;
  } catch (const std::exception& e) {
    lua_pushstring(L, e.what());
  } catch (...) {
    lua_pushstring(L, "internal error");
  }
  return false;
}

/// Whether the main chunk named `chunk` is running (a module that requires
/// itself, directly or through others, while it loads).
bool chunk_is_running(lua_State* L, const char* chunk) {
  lua_Debug ar;
  for (int level = 0; lua_getstack(L, level, &ar); ++level)
    if (lua_getinfo(L, "S", &ar) && std::strcmp(ar.what, "main") == 0 &&
        std::strcmp(ar.source, chunk) == 0)
      return true;
  return false;
}

/// require(name): the cached value, else the module's, run once. Stack: 1
/// name, 2 the loaded table, then 3 text, 4 chunk name, 5 file name.
int require(lua_State* L) {
  auto& b = *static_cast<LuaSceneBuilder*>(lua_touserdata(L, lua_upvalueindex(1)));
  // no C++ object may live here: lua_error and lua_call longjmp
  lua_settop(L, 1);
  lua_getfield(L, LUA_REGISTRYINDEX, loaded_key);
  if (lua_type(L, 1) == LUA_TSTRING) {
    lua_pushvalue(L, 1);
    if (lua_rawget(L, 2) != LUA_TNIL) return 1;
    lua_pop(L, 1);
  }
  if (!read_module(L, b)) {
    luaL_where(L, 1); // "chunk:LINE: " of the line that called require
    lua_insert(L, -2);
    lua_concat(L, 2);
    return lua_error(L);
  }
  if (chunk_is_running(L, lua_tostring(L, 4)))
    return luaL_error(L, "require: module '%s' is required again while it loads (a circular "
                         "require)", lua_tostring(L, 1));
  size_t size = 0;
  const char* text = lua_tolstring(L, 3, &size);
  if (luaL_loadbufferx(L, text, size, lua_tostring(L, 4), "t") != LUA_OK) {
    // a syntax error names the chunk; "attempt to load a binary chunk" does not
    const char* chunk = lua_tostring(L, 4) + 1;
    if (std::strncmp(lua_tostring(L, -1), chunk, std::strlen(chunk)) != 0) {
      lua_pushfstring(L, "%s: ", chunk);
      lua_insert(L, -2);
      lua_concat(L, 2);
    }
    return lua_error(L);
  }
  lua_pushvalue(L, 1);
  lua_pushvalue(L, 5);
  lua_call(L, 2, 1);
  if (lua_isnil(L, -1)) {
    lua_pop(L, 1);
    lua_pushboolean(L, 1);
  }
  lua_pushvalue(L, 1);
  lua_pushvalue(L, -2);
  lua_rawset(L, 2);
  return 1;
}

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

/// "FILE:LINE: " (or "FILE: ") for a message that starts "CHUNK:LINE: "
/// ("CHUNK: ") with one of the script's chunks, and in `head` the length of
/// that start; "" if the message starts otherwise.
std::string file_prefix(const LuaSceneBuilder& b, std::string_view message, size_t& head) {
  size_t colon = message.find(':');
  if (colon == std::string_view::npos) return "";
  std::string file = lua_chunk_file(b, message.substr(0, colon));
  if (file.empty()) return "";
  head = colon + 1;
  size_t second = message.find(':', head);
  if (second != std::string_view::npos && all_digits(message.substr(head, second - head))) {
    file.append(":").append(message.substr(head, second - head));
    head = second + 1;
  }
  if (message.substr(head).starts_with(' ')) ++head;
  return file.append(": ");
}

} // namespace

void open_require(lua_State* L, LuaSceneBuilder& builder) {
  lua_newtable(L);
  lua_setfield(L, LUA_REGISTRYINDEX, loaded_key);
  lua_pushlightuserdata(L, &builder);
  lua_pushcclosure(L, require, 1);
  lua_setglobal(L, "require");
}

std::string lua_chunk_file(const LuaSceneBuilder& b, std::string_view chunk) {
  if (chunk.starts_with('=')) chunk.remove_prefix(1);
  if (chunk == std::string_view(lua_script_chunk + 1)) return b.filename;
  if (chunk.starts_with(module_chunk)) {
    std::string_view k = chunk.substr(module_chunk.size());
    if (all_digits(k) && k.size() < 9 && size_t(std::stoul(std::string(k))) < b.modules.size())
      return module_file(b, b.modules[std::stoul(std::string(k))]);
  }
  return "";
}

LuaLocation lua_location(lua_State* L, const LuaSceneBuilder& b) {
  lua_Debug ar;
  for (int level = 0; lua_getstack(L, level, &ar); ++level) {
    if (!lua_getinfo(L, "Sl", &ar) || ar.currentline <= 0) continue;
    std::string file = lua_chunk_file(b, ar.source);
    if (!file.empty()) return {file, ar.currentline};
  }
  return {b.filename, 0};
}

std::string lua_located(const LuaSceneBuilder& b, const std::string& message,
                        const std::string& where) {
  size_t head = 0;
  std::string prefix = file_prefix(b, message, head);
  if (!prefix.empty()) return prefix + message.substr(head);
  prefix = file_prefix(b, where + ": ", head);
  if (!prefix.empty()) return prefix + message;
  return b.filename + ": " + message;
}

} // namespace vkray
