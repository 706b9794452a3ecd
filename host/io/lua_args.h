// lua_args.h — reading the arguments of a gr.* function or node method from
// the Lua stack, with C++ exceptions for bad ones.
//
// Nothing here raises a Lua error: a bad argument throws InputError with a
// message such as "gr.nh_sphere: argument 3 (radius): expected a number, got
// a string"; the entry wrapper of lua_api.cpp turns it into a Lua error at
// the script's line. (A Lua error is a longjmp, which must not cross C++
// frames that own objects.)
#pragma once

#include <cstdint>
#include <string>

#include <glm/glm.hpp>
#include <lua.hpp>

namespace vkray {

/// The userdata behind a node, a material and a light: an index into the
/// builder's vectors, told apart by their metatables.
struct LuaHandle {
  int32_t index;
};

inline constexpr const char* lua_node_type = "vkray.cs488.node";
inline constexpr const char* lua_material_type = "vkray.cs488.material";
inline constexpr const char* lua_light_type = "vkray.cs488.light";

/// How a value reads in a message: "a number", "a string", "a table", "nil",
/// "no value", "a node", "a material", "a light", "a boolean" ...
std::string describe_lua_value(lua_State* L, int index);

/// The arguments of one call. Argument n (1-based, as the script writer
/// counts them: a method's self is not counted) is at stack index
/// first + n - 1.
class LuaArgs {
public:
  LuaArgs(lua_State* L, std::string function, int first = 1)
      : L_(L), function_(std::move(function)), first_(first) {}

  /// A string (a number is not accepted).
  std::string string(int n, const char* what) const;
  /// A finite number.
  double number(int n, const char* what) const;
  /// A finite number > 0.
  double positive(int n, const char* what) const;
  /// An integer >= 1 (a float with an integral value counts).
  uint32_t positive_integer(int n, const char* what) const;
  /// A table of exactly 3 finite numbers; `form` names them, e.g. "{x, y, z}".
  glm::dvec3 vec3(int n, const char* what, const char* form = "{x, y, z}") const;
  /// As vec3(), for the value at stack index `index`; messages say
  /// "FUNCTION: LABEL: problem".
  glm::dvec3 vec3_at(int index, const std::string& label, const char* form = "{x, y, z}") const;
  /// A colour {r, g, b}, each >= 0.
  glm::vec3 color(int n, const char* what) const;
  /// The index behind a handle of metatable `type` (lua_node_type ...).
  int32_t handle(int n, const char* what, const char* type) const;

  lua_State* state() const { return L_; }
  int stack_index(int n) const { return first_ + n - 1; }
  const std::string& function() const { return function_; }

  /// Throws InputError "FUNCTION: argument N (WHAT): PROBLEM".
  [[noreturn]] void fail(int n, const char* what, const std::string& problem) const;
  /// Throws InputError "FUNCTION: PROBLEM".
  [[noreturn]] void fail(const std::string& problem) const;

private:
  lua_State* L_;
  std::string function_;
  int first_;
};

/// The line of the script that is running (the innermost Lua function's), or 0.
int lua_current_line(lua_State* L);

/// A number as a message shows it: "3", "0.5", "1e+30".
std::string format_lua_number(double value);

} // namespace vkray
