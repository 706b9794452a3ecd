// lua_require_test.cpp — the sandboxed require of CS488 scripts
// (io/lua_modules.h): a script whose scene a helper module builds (loaded
// once, cached, its material named at the module's line), a module that
// returns nothing, and the exact messages of a missing module, a forbidden
// name, and errors inside a module (runtime, syntax, a binary chunk, a gr
// call, a circular require, the step budget), each at the module's file and
// line.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/lua_test_util.h"

using namespace vkray;
using namespace vkray::test_lua;

namespace {

const char* render_call = "gr.render(gr.node('root'), 'x.png', 8, 8, {0, 0, 10}, {0, 0, -1}, "
                          "{0, 1, 0}, 50, {0.1, 0.1, 0.1}, {})\n";

} // namespace

TEST(LuaRequire, AHelperModuleBuildsTheNodesOnce) {
  Scene s = load_scene(lua_dir + "require_scene.lua");
  ASSERT_EQ(s.shapes.size(), 4u);
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].name, lua_dir + "shapes_helper.lua:5 gr.material")
      << "named at the module's line";
  for (int i = 0; i < 4; ++i) {
    const Shape& shape = s.shapes[size_t(i)];
    EXPECT_EQ(shape.type, ShapeType::sphere);
    EXPECT_EQ(shape.material, 0);
    glm::vec3 centre(shape.transform * glm::vec4(0, 0, 0, 1));
    float angle = 2 * 3.14159265f * float(i) / 4;
    EXPECT_NEAR(centre.x, 3 * std::cos(angle), 1e-5f) << i;
    EXPECT_NEAR(centre.y, 3 * std::sin(angle), 1e-5f) << i;
    EXPECT_NEAR(centre.z, 0, 1e-5f) << i;
  }
  EXPECT_EQ(s.output, "require_scene.png");
}

TEST(LuaRequire, AModuleWithoutAValueGivesTrueAndRunsOnce) {
  EXPECT_EQ(parse_error("assert(require('no_value_helper') == true)\n"
                        "assert(require('no_value_helper') == true)\n"
                        "assert(no_value_loads == 1)\n" +
                            std::string(render_call),
                        lua_dir + "inline.lua"),
            "(no error)");
}

TEST(LuaRequire, MissingModuleAndForbiddenNames) {
  EXPECT_EQ(load_error(bad_dir + "require_missing.lua"),
            bad_dir + "require_missing.lua:3: require: argument 1 (name): no module "
                      "'no_such_module' (" + bad_dir + "no_such_module.lua does not exist)");
  const std::string not_a_name =
      "' is not a module name (a module is NAME.lua in the script's folder, NAME of letters, "
      "digits, '_' and '-': no paths)";
  EXPECT_EQ(load_error(bad_dir + "require_forbidden.lua"),
            bad_dir + "require_forbidden.lua:2: require: argument 1 (name): '../every_call" +
                not_a_name);
  const std::string inline_lua = lua_dir + "inline.lua";
  for (const char* name : {"/etc/passwd", "..", "bad/error_module", "a.b", "", "shapes helper"})
    EXPECT_EQ(parse_error("m = require('" + std::string(name) + "')", inline_lua),
              inline_lua + ":1: require: argument 1 (name): '" + name + not_a_name)
        << name;
  EXPECT_EQ(parse_error("m = require('shapes_helper.lua')", inline_lua),
            inline_lua + ":1: require: argument 1 (name): 'shapes_helper.lua': name the module "
                         "without .lua");
  EXPECT_EQ(parse_error("m = require(3)", inline_lua),
            inline_lua + ":1: require: argument 1 (name): expected a string, got a number");
}

TEST(LuaRequire, ErrorsInAModuleAreAtTheModulesLine) {
  EXPECT_EQ(load_error(bad_dir + "require_error.lua"),
            bad_dir + "error_module.lua:4: attempt to index a nil value (global 'undefined_table')");
  const std::string inline_lua = bad_dir + "inline.lua";
  EXPECT_EQ(parse_error("m = require('syntax_module')", inline_lua),
            bad_dir + "syntax_module.lua:3: unexpected symbol near 'return'");
  EXPECT_EQ(parse_error("m = require('gr_error_module')", inline_lua),
            bad_dir + "gr_error_module.lua:2: gr.nh_sphere: argument 3 (radius): expected a "
                      "number, got a string");
  EXPECT_EQ(parse_error("m = require('cycle_module')", inline_lua),
            bad_dir + "cycle_module.lua:2: require: module 'cycle_module' is required again while "
                      "it loads (a circular require)");
  // a precompiled module is refused as the script would be
  std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "vkray_lua_require_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "binary.lua") << "\x1bLua";
  EXPECT_EQ(parse_error("m = require('binary')", (dir / "inline.lua").string()),
            (dir / "binary.lua").string() + ": attempt to load a binary chunk (mode is 't')");
  std::filesystem::remove_all(dir);
  // a failed require can be caught; the module is not cached and fails again
  EXPECT_EQ(parse_error("ok, e = pcall(require, 'error_module')\nassert(not ok)\n"
                        "m = require('error_module')",
                        inline_lua),
            bad_dir + "error_module.lua:4: attempt to index a nil value (global 'undefined_table')");
}

TEST(LuaRequire, StepBudgetCountsTheModules) {
  // the budget of the fuzzer's kind ends a module's endless loop at its line
  EXPECT_EQ(parse_error("x = 1\nm = require('endless_module')", bad_dir + "inline.lua", 100000),
            bad_dir + "endless_module.lua:2: the script ran past its step budget (an endless loop?)");
  // and leaves a module that ends alone
  EXPECT_EQ(parse_error("local shapes = require('shapes_helper')\n" + std::string(render_call),
                        lua_dir + "inline.lua", 100000),
            "(no error)");
}
