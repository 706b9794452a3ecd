// lua_patterns.h — Lua's pattern matching under a bound on its backtracking.
//
// string.find, match, gmatch and gsub run in C, where the step budget's
// count hook never fires, and Lua's matcher backtracks: "a*a*a*b" against a
// long run of "a" takes time exponential in the repetitions. The wrappers
// here estimate the worst case before matching, n^(q+1) steps for a subject
// of n characters and a pattern of q repetition items (*, +, -, ?), and
// refuse a match past 10^9 with a Lua error at the script's line. Plain
// finds (string.find(s, p, init, true)) and patterns without repetitions
// are always matched.
#pragma once

struct lua_State;

namespace vkray {

/// Replaces string.find, match, gmatch and gsub in the open string library
/// (and so the methods of strings) with the bounded wrappers.
void bound_lua_patterns(lua_State* L);

} // namespace vkray
