// lua_patterns.cpp — see lua_patterns.h.
#include "io/lua_patterns.h"

#include <cmath>
#include <cstddef>
#include <initializer_list>

#include <lua.hpp>

namespace vkray {

namespace {

/// The most match steps the estimate may reach.
constexpr double max_match_steps = 1e9;

/// The repetition items of a Lua pattern (Lua 5.4 manual, section 6.4.1):
/// *, +, - and ? outside sets, not escaped by %. Counting every one over-
/// estimates (a '-' may be a literal after nothing to repeat): safe.
int repetitions(const char* pattern, size_t length) {
  int count = 0;
  for (size_t i = 0; i < length; ++i) {
    const char c = pattern[i];
    if (c == '%') {
      ++i; // the escaped character
    } else if (c == '[') { // a set: up to the closing ], which may come first ("[]...]")
      ++i;
      if (i < length && pattern[i] == '^') ++i;
      if (i < length && pattern[i] == ']') ++i;
      while (i < length && pattern[i] != ']') {
        if (pattern[i] == '%') ++i;
        ++i;
      }
    } else if (c == '*' || c == '+' || c == '-' || c == '?') {
      ++count;
    }
  }
  return count;
}

/// The wrapper: checks arguments 1 (subject) and 2 (pattern), then calls the
/// original function, its upvalue, with all the arguments.
int bounded_match(lua_State* L) {
  const bool plain = lua_toboolean(L, 4) && lua_type(L, lua_upvalueindex(2)) == LUA_TBOOLEAN;
  if (!plain && lua_type(L, 1) == LUA_TSTRING && lua_type(L, 2) == LUA_TSTRING) {
    size_t subject = 0, length = 0;
    lua_tolstring(L, 1, &subject);
    const char* pattern = lua_tolstring(L, 2, &length);
    const int q = repetitions(pattern, length);
    if (q > 0 && std::pow(double(subject) + 1, double(q + 1)) > max_match_steps)
      return luaL_error(L,
                        "%s: a pattern with %d repetitions against %d characters could backtrack "
                        "for hours (vkray bounds pattern matching: use fewer repetitions or a "
                        "shorter string)",
                        lua_tostring(L, lua_upvalueindex(3)), q, int(subject));
  }
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

} // namespace

void bound_lua_patterns(lua_State* L) {
  lua_getglobal(L, "string");
  for (const char* name : {"find", "match", "gmatch", "gsub"}) {
    lua_getfield(L, -1, name); // upvalue 1: the original
    if (name[0] == 'f') lua_pushboolean(L, 1); // upvalue 2: find takes a plain flag
    else lua_pushnil(L);
    lua_pushfstring(L, "string.%s", name); // upvalue 3: the name, for the message
    lua_pushcclosure(L, bounded_match, 3);
    lua_setfield(L, -2, name);
  }
  lua_pop(L, 1);
}

} // namespace vkray
