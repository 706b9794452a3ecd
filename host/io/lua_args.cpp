// lua_args.cpp — see lua_args.h.
#include "io/lua_args.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace vkray {

namespace {

/// Whether the value at `index` is a userdata with metatable `type`; never raises.
bool is_handle(lua_State* L, int index, const char* type) {
  return luaL_testudata(L, index, type) != nullptr;
}

} // namespace

std::string describe_lua_value(lua_State* L, int index) {
  int type = lua_type(L, index);
  if (type == LUA_TNONE) return "no value";
  if (type == LUA_TNIL) return "nil";
  if (type == LUA_TUSERDATA) {
    if (is_handle(L, index, lua_node_type)) return "a node";
    if (is_handle(L, index, lua_material_type)) return "a material";
    if (is_handle(L, index, lua_light_type)) return "a light";
  }
  return std::string("a ") + lua_typename(L, type);
}

std::string format_lua_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

void LuaArgs::fail(int n, const char* what, const std::string& problem) const {
  throw InputError(function_ + ": argument " + std::to_string(n) + " (" + what + "): " + problem);
}

void LuaArgs::fail(const std::string& problem) const { throw InputError(function_ + ": " + problem); }

std::string LuaArgs::string(int n, const char* what) const {
  int i = stack_index(n);
  if (lua_type(L_, i) != LUA_TSTRING)
    fail(n, what, "expected a string, got " + describe_lua_value(L_, i));
  size_t length = 0;
  const char* text = lua_tolstring(L_, i, &length);
  return std::string(text, length);
}

double LuaArgs::number(int n, const char* what) const {
  int i = stack_index(n);
  if (lua_type(L_, i) != LUA_TNUMBER)
    fail(n, what, "expected a number, got " + describe_lua_value(L_, i));
  double value = lua_tonumber(L_, i);
  if (!std::isfinite(value)) fail(n, what, "must be finite, got " + format_lua_number(value));
  return value;
}

double LuaArgs::positive(int n, const char* what) const {
  double value = number(n, what);
  if (!(value > 0)) fail(n, what, "must be > 0, got " + format_lua_number(value));
  return value;
}

uint32_t LuaArgs::positive_integer(int n, const char* what) const {
  double value = number(n, what);
  if (!(value >= 1 && value <= 65536 && value == std::floor(value)))
    fail(n, what, "must be an integer in [1, 65536], got " + format_lua_number(value));
  return uint32_t(value);
}

glm::dvec3 LuaArgs::vec3(int n, const char* what, const char* form) const {
  return vec3_at(stack_index(n), "argument " + std::to_string(n) + " (" + what + ")", form);
}

glm::dvec3 LuaArgs::vec3_at(int i, const std::string& label, const char* form) const {
  auto fail_here = [&](const std::string& problem) { fail(label + ": " + problem); };
  const std::string expected = std::string("expected ") + form + ", a table of 3 numbers, got ";
  if (lua_type(L_, i) != LUA_TTABLE) fail_here(expected + describe_lua_value(L_, i));
  auto length = lua_rawlen(L_, i);
  if (length != 3)
    fail_here(expected + "a table of " + std::to_string(length) +
              (length == 1 ? " element" : " elements"));
  glm::dvec3 v;
  for (int k = 0; k < 3; ++k) {
    lua_rawgeti(L_, i, k + 1);
    bool numeric = lua_type(L_, -1) == LUA_TNUMBER;
    std::string got = numeric ? "" : describe_lua_value(L_, -1);
    v[k] = numeric ? lua_tonumber(L_, -1) : 0;
    lua_pop(L_, 1);
    if (!numeric) fail_here("element " + std::to_string(k + 1) + " is " + got + ", expected a number");
    if (!std::isfinite(v[k]))
      fail_here("element " + std::to_string(k + 1) + " must be finite, got " + format_lua_number(v[k]));
  }
  return v;
}

glm::vec3 LuaArgs::color(int n, const char* what) const {
  glm::dvec3 c = vec3(n, what, "{r, g, b}");
  for (int k = 0; k < 3; ++k)
    if (c[k] < 0)
      fail(n, what, "element " + std::to_string(k + 1) + " must not be negative, got " +
                        format_lua_number(c[k]));
  return glm::vec3(c);
}

int32_t LuaArgs::handle(int n, const char* what, const char* type) const {
  int i = stack_index(n);
  auto* h = static_cast<LuaHandle*>(luaL_testudata(L_, i, type));
  if (!h) {
    std::string wanted = type == lua_node_type       ? "a node"
                         : type == lua_material_type ? "a material (gr.material)"
                                                     : "a light (gr.light)";
    fail(n, what, "expected " + wanted + ", got " + describe_lua_value(L_, i));
  }
  return h->index;
}

int lua_current_line(lua_State* L) {
  lua_Debug ar;
  for (int level = 0; lua_getstack(L, level, &ar); ++level) {
    if (!lua_getinfo(L, "l", &ar)) continue;
    if (ar.currentline > 0) return ar.currentline;
  }
  return 0;
}

} // namespace vkray
