// lua_budget.h — what a CS488 script may take: bytes allocated and steps
// run, in the Lua state's allocator and count hook (io/lua_scene.h).
//
// A step is a Lua VM instruction, counted by the hook. Work done in C, where
// the hook never fires, is charged to the same budget by the functions that
// do it: string.rep and table.move (wrapped here: string.rep("", 1e12) loops
// 10^12 times without allocating a byte, table.move({}, 1, 1e12, 1) moves
// 10^12 nils) and the cycle check of node:add_child (io/lua_api.cpp), so
// that no script runs longer than its step budget allows, whatever it calls.
// Pattern matching is bounded apart (io/lua_patterns.h).
#pragma once

#include <cstddef>
#include <cstdint>

struct lua_State;
struct lua_Debug;

namespace vkray {

/// The state's budget; the allocator and the count hook find it as the
/// allocator's userdata (lua_newstate(budget_alloc, &budget)).
struct LuaBudget {
  size_t bytes = 0;           ///< allocated now
  size_t max_bytes = 0;
  bool out_of_memory = false; ///< an allocation was refused
  uint64_t steps_left = 0;    ///< counted down by hook_interval and by charges
  int hook_interval = 0;
  bool default_steps = true;  ///< the CLI's budget (its message says how to raise it)
};

/// lua_Alloc under the memory budget: an allocation past it fails, which
/// Lua reports as a memory error (LUA_ERRMEM) and unwinds cleanly.
void* budget_alloc(void* ud, void* ptr, size_t osize, size_t nsize);

/// The count hook (LUA_MASKCOUNT, every hook_interval instructions): a Lua
/// error at the line the script had reached once the budget is spent. Once
/// spent it stays spent, so that a __tostring loop run later stops at its
/// next count.
void budget_hook(lua_State* L, lua_Debug* ar);

/// Charges `steps` of work done in C++ code called from the script; throws
/// InputError with the budget's message (the caller's entry wrapper puts it
/// at the script's line) when the budget cannot pay for them.
void charge_lua_steps(lua_State* L, uint64_t steps);

/// Replaces string.rep and table.move (and so the strings' rep method)
/// with wrappers that charge their loops' length before running them.
void bound_lua_loops(lua_State* L);

} // namespace vkray
