// lua_errors_test.cpp — each broken script in tests/io/lua/bad/ and the
// exact message it gets: the script, the line, the call and the argument.
#include <string>

#include "io/lua_test_util.h"

using namespace vkray;
using namespace vkray::test_lua;

namespace {

struct BadScript {
  const char* file;
  const char* message; ///< after "DIR/FILE"; "{DIR}" stands for the folder
};

std::string expand(std::string text) {
  for (size_t at; (at = text.find("{DIR}")) != std::string::npos;) text.replace(at, 5, bad_dir);
  return text;
}

} // namespace

TEST(LuaSceneErrors, EachBadScript) {
  const BadScript cases[] = {
      {"truncated.lua", ":4: unexpected symbol near <eof>"},
      {"wrong_type.lua", ":3: gr.nh_sphere: argument 3 (radius): expected a number, got a string"},
      {"short_vector.lua",
       ":2: gr.light: argument 1 (position): expected {x, y, z}, a table of 3 numbers, got a table "
       "of 2 elements"},
      {"bad_light_list.lua",
       ":4: gr.render: argument 10 (lights): element 2 is a number, expected a light (gr.light)"},
      {"index_out_of_range.lua",
       ":3: gr.mesh: argument 2 (objfile): {DIR}bad_index.obj: a face's vertex index is out of range"},
      {"missing_file.lua",
       ":4: gr.mesh: argument 2 (objfile): mesh file {DIR}no_such_mesh.obj does not exist"},
      {"unknown_function.lua",
       ":3: gr.torus: unknown function (gr has: cube, joint, light, material, mesh, nh_box, "
       "nh_sphere, node, render, sphere)"},
      {"unknown_method.lua",
       ":3: node:shear: unknown method (a node has: add_child, rotate, scale, set_material, "
       "translate)"},
      {"runtime_error.lua", ":3: attempt to perform arithmetic on a nil value (global 'radius')"},
      {"error_call.lua", ":4: x is too big"},
      {"no_render.lua",
       ": the script never calls gr.render (it hands over the root node, the camera, the ambient "
       "light and the lights)"},
      {"bad_axis.lua", ":3: node:rotate: argument 1 (axis): expected 'x', 'y' or 'z' (any case), got 'w'"},
      {"cycle.lua",
       ":5: node:add_child: argument 1 (child): adding 'a' under 'b' would make a cycle ('b' is "
       "below it)"},
      {"material_on_node.lua",
       ":4: node:set_material: 'root' is a transform node; only geometry nodes (sphere, cube, "
       "nh_sphere, nh_box, mesh) take a material"},
      {"dot_call.lua",
       ":3: node:translate: called on a number, not a node (call it with a colon: "
       "node:translate(...))"},
      {"sandbox.lua", ":2: attempt to index a nil value (global 'io')"},
  };
  for (const BadScript& c : cases) {
    std::string path = bad_dir + c.file;
    EXPECT_EQ(load_error(path), path + expand(c.message)) << c.file;
  }
}

TEST(LuaSceneErrors, ArgumentChecks) {
  // scripts given as text: "bad.lua:LINE: ..."
  auto error = [](const std::string& text) {
    try {
      parse_lua_scene(text, "bad.lua");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string render_args = "{0, 0, 10}, {0, 0, -1}, {0, 1, 0}, 50, {0, 0, 0}, {})";
  EXPECT_EQ(error("r = gr.node('r')\ngr.render(r, 'x.png', 0, 8, " + render_args),
            "bad.lua:2: gr.render: argument 3 (width): must be an integer in [1, 65536], got 0");
  EXPECT_EQ(error("r = gr.node('r')\ngr.render(r, 'x.png', 8, 8, {0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 50, {0, 0, 0}, {})"),
            "bad.lua:2: gr.render: argument 6 (view): must be a nonzero direction");
  EXPECT_EQ(error("r = gr.node('r')\ngr.render(r, 'x.png', 8, 8, {0, 0, 10}, {0, 2, 0}, {0, 1, 0}, 50, {0, 0, 0}, {})"),
            "bad.lua:2: gr.render: argument 7 (up): must not be parallel to view");
  EXPECT_EQ(error("r = gr.node('r')\ngr.render(r, 'x.png', 8, 8, {0, 0, 10}, {0, 0, -1}, {0, 1, 0}, 180, {0, 0, 0}, {})"),
            "bad.lua:2: gr.render: argument 8 (fov): must be in (0, 180) degrees, got 180");
  EXPECT_EQ(error("gr.render(gr.material({1, 1, 1}, {0, 0, 0}, 0), 'x.png', 8, 8, " + render_args),
            "bad.lua:1: gr.render: argument 1 (root): expected a node, got a material");
  EXPECT_EQ(error("m = gr.material({1, -1, 1}, {0, 0, 0}, 0)"),
            "bad.lua:1: gr.material: argument 1 (kd): element 2 must not be negative, got -1");
  EXPECT_EQ(error("m = gr.material({1, 1, 1}, {0, 0, 0})"),
            "bad.lua:1: gr.material: argument 3 (shininess): expected a number, got no value");
  EXPECT_EQ(error("l = gr.light({0, 0, 0}, {1, 1, 1}, {0, 0, 0})"),
            "bad.lua:1: gr.light: argument 3 (falloff): must not be all zero (the light would be "
            "infinitely bright)");
  EXPECT_EQ(error("b = gr.nh_box('b', {0, 0, 0}, -1)"),
            "bad.lua:1: gr.nh_box: argument 3 (size): must be > 0, got -1");
  EXPECT_EQ(error("j = gr.joint('j', {0, 50, 40}, {0, 0, 0})"),
            "bad.lua:1: gr.joint: argument 2 (x range): expected min <= init <= max, got {0, 50, 40}");
  EXPECT_EQ(error("n = gr.node(7)"), "bad.lua:1: gr.node: argument 1 (name): expected a string, got a number");
  EXPECT_EQ(error("n = gr.node('n')\nn:scale(1, 0, 1)"),
            "bad.lua:2: node:scale: argument 2 (y): must be nonzero (a zero scale flattens the node)");
  EXPECT_EQ(error("n = gr.node('n')\nn:add_child(n)"),
            "bad.lua:2: node:add_child: argument 1 (child): adding 'n' under 'n' would make a cycle "
            "('n' is that node itself)");
  EXPECT_EQ(error("m = gr.mesh('m', {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 3}})"),
            "bad.lua:1: gr.mesh: argument 3 (faces): face 1: vertex index 3 out of range (the mesh "
            "has 3 vertices; indices are 0-based)");
  EXPECT_EQ(error("m = gr.mesh('m', {{0, 0, 0}, {1, 0}, {0, 1, 0}}, {{0, 1, 2}})"),
            "bad.lua:1: gr.mesh: argument 2 (vertices): vertex 2: expected {x, y, z}, a table of 3 "
            "numbers, got a table of 2 elements");
  EXPECT_EQ(error("error({})"), "bad.lua:1: error object is a table value");
  EXPECT_EQ(error("\x1bLua"), "bad.lua: attempt to load a binary chunk (mode is 't')");
}

TEST(LuaSceneErrors, MissingScript) {
  std::string path = bad_dir + "no_such_script.lua";
  EXPECT_EQ(load_error(path).rfind(path + ": cannot open file", 0), 0u) << load_error(path);
}
