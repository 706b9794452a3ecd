// lua_budget.cpp — see lua_budget.h.
#include "io/lua_budget.h"

#include <cstdlib>
#include <string>

#include <lua.hpp>

#include "core/error.h"
#include "core/limits.h"

namespace vkray {

namespace {

LuaBudget& budget_of(lua_State* L) {
  void* ud = nullptr;
  lua_getallocf(L, &ud);
  return *static_cast<LuaBudget*>(ud);
}

/// Takes `steps` from the budget; false, and the budget spent, when it has
/// fewer left.
bool spend(LuaBudget& budget, double steps) {
  if (steps < double(budget.steps_left)) {
    budget.steps_left -= uint64_t(steps);
    return true;
  }
  budget.steps_left = 0;
  return false;
}

/// The budget's message, as a Lua error at the calling line. Only C data
/// here: luaL_error longjmps.
int step_budget_error(lua_State* L) {
  if (budget_of(L).default_steps)
    return luaL_error(L, "the script ran past its step budget of %I Lua instructions (an endless loop? "
                         "set VKRAY_MAX_LUA_STEPS to raise it)",
                      static_cast<lua_Integer>(max_lua_steps()));
  return luaL_error(L, "the script ran past its step budget (an endless loop?)");
}

/// Calls the original function (upvalue 1) with all the arguments.
int call_original(lua_State* L) {
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

/// string.rep(s, n [, sep]): n copies of s and n - 1 of sep. Its loop runs
/// n times (lstrlib.c, str_rep) and copies n (|s| + |sep|) bytes: charged as
/// one step a copy and one a 64 bytes. Arguments of the wrong type go to the
/// original, which says what is wrong with them.
int bounded_rep(lua_State* L) {
  int is_integer = 0;
  const lua_Integer n = lua_tointegerx(L, 2, &is_integer);
  if (is_integer && n > 0 && lua_isstring(L, 1) &&
      (lua_isnoneornil(L, 3) || lua_isstring(L, 3))) {
    size_t length = 0, separator = 0;
    lua_tolstring(L, 1, &length);
    if (!lua_isnoneornil(L, 3)) lua_tolstring(L, 3, &separator);
    if (!spend(budget_of(L), double(n) * (1.0 + double(length + separator) / 64.0)))
      return step_budget_error(L);
  }
  return call_original(L);
}

/// table.move(a1, f, e, t [, a2]): e - f + 1 gets and sets (ltablib.c,
/// tmove), charged as one step each.
int bounded_move(lua_State* L) {
  int f_integer = 0, e_integer = 0;
  const lua_Integer f = lua_tointegerx(L, 2, &f_integer);
  const lua_Integer e = lua_tointegerx(L, 3, &e_integer);
  if (f_integer && e_integer && e >= f && !spend(budget_of(L), double(e) - double(f) + 1.0))
    return step_budget_error(L);
  return call_original(L);
}

void wrap(lua_State* L, const char* library, const char* name, lua_CFunction wrapper) {
  lua_getglobal(L, library);
  lua_getfield(L, -1, name); // upvalue 1: the original
  lua_pushcclosure(L, wrapper, 1);
  lua_setfield(L, -2, name);
  lua_pop(L, 1);
}

} // namespace

void* budget_alloc(void* ud, void* ptr, size_t osize, size_t nsize) {
  auto& budget = *static_cast<LuaBudget*>(ud);
  const size_t old_size = ptr != nullptr ? osize : 0; // for a new block, osize is a type tag
  if (nsize == 0) {
    std::free(ptr);
    budget.bytes -= old_size;
    return nullptr;
  }
  if (nsize > old_size && nsize - old_size > budget.max_bytes - budget.bytes) {
    budget.out_of_memory = true;
    return nullptr;
  }
  void* block = std::realloc(ptr, nsize);
  if (block != nullptr) budget.bytes = budget.bytes - old_size + nsize;
  return block;
}

void budget_hook(lua_State* L, lua_Debug*) {
  LuaBudget& budget = budget_of(L);
  if (!spend(budget, double(budget.hook_interval))) step_budget_error(L);
}

void charge_lua_steps(lua_State* L, uint64_t steps) {
  LuaBudget& budget = budget_of(L);
  if (spend(budget, double(steps))) return;
  if (budget.default_steps)
    throw InputError("the script ran past its step budget of " + std::to_string(max_lua_steps()) +
                     " Lua instructions (an endless loop? set VKRAY_MAX_LUA_STEPS to raise it)");
  throw InputError("the script ran past its step budget (an endless loop?)");
}

void bound_lua_loops(lua_State* L) {
  wrap(L, LUA_STRLIBNAME, "rep", bounded_rep);
  wrap(L, LUA_TABLIBNAME, "move", bounded_move);
}

} // namespace vkray
