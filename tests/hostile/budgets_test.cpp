// budgets_test.cpp — inputs that would take all the memory or all the time:
// Lua scripts under the step and memory budgets, image headers that declare
// billions of pixels, render sizes past the film's limit. Each runs under an
// address-space limit set here (RLIMIT_AS), so a limit that did not hold
// shows as a signal or exit 1 rather than as a machine out of memory.
#include <array>
#include <cstdint>

#include "hostile/hostile_fixture.h"

namespace vkray::hostile {
namespace {

using Budgets = Hostile;

/// A budget small enough to reach quickly: 1 GiB of memory in all (a Lua
/// script 128 MiB of it), 10^7 Lua steps.
Limits small_budgets() {
  Limits limits;
  limits.address_space = 3ull << 30;
  limits.env = {{"VKRAY_MAX_MEMORY", "1G"}, {"VKRAY_MAX_LUA_STEPS", "10000000"}};
  limits.timeout_s = 60;
  return limits;
}

void expect_exit_2(const Outcome& run, const std::string& first_line) {
  EXPECT_EQ(run.signal, 0) << run.describe();
  EXPECT_FALSE(run.timed_out) << run.describe();
  EXPECT_EQ(run.status, 2) << run.describe();
  EXPECT_EQ(run.first_line(), first_line) << run.describe();
}

const std::string lua_memory = "the script allocated more than the 128 MiB a Lua script may use "
                               "(set VKRAY_MAX_MEMORY to raise it)";

TEST_F(Budgets, LuaStringDoublingStopsAtTheMemoryBudget) {
  write_file(dir / "double.lua", "local s = 'x'\nwhile true do s = s .. s end\n");
  expect_exit_2(vkray(render_args("double.lua"), small_budgets()),
                "vkray: error: double.lua: " + lua_memory);
  EXPECT_FALSE(fs::exists(dir / "out.png"));
}

TEST_F(Budgets, LuaHugeTableStopsAtTheMemoryBudget) {
  write_file(dir / "table.lua", "local t = {}\nfor i = 1, 1e12 do t[i] = i end\n");
  Limits limits = small_budgets();
  limits.env["VKRAY_MAX_LUA_STEPS"] = "1000000000";
  expect_exit_2(vkray(render_args("table.lua"), limits), "vkray: error: table.lua: " + lua_memory);
}

TEST_F(Budgets, LuaEndlessLoopStopsAtTheStepBudget) {
  write_file(dir / "loop.lua", "local n = 0\nwhile true do n = n + 1 end\n");
  expect_exit_2(vkray(render_args("loop.lua"), small_budgets()),
                "vkray: error: loop.lua:2: the script ran past its step budget of 10000000 Lua "
                "instructions (an endless loop? set VKRAY_MAX_LUA_STEPS to raise it)");
}

TEST_F(Budgets, LuaEndlessToStringStopsAtTheStepBudget) {
  write_file(dir / "tostring.lua",
             "error(setmetatable({}, {__tostring = function() while true do end end}))\n");
  const Outcome run = vkray(render_args("tostring.lua"), small_budgets());
  EXPECT_EQ(run.status, 2) << run.describe();
  EXPECT_FALSE(run.timed_out) << run.describe();
  EXPECT_TRUE(run.first_line().starts_with("vkray: error: tostring.lua")) << run.describe();
}

TEST_F(Budgets, LuaFinalizersAreRefused) {
  // Lua runs __gc with hooks off: an endless finalizer would escape the step budget
  write_file(dir / "gc.lua",
             lua_scene("setmetatable({}, {__gc = function() while true do end end})\n"
                       "root = gr.node('root')"));
  expect_exit_2(vkray(render_args("gc.lua"), small_budgets()),
                "vkray: error: gc.lua:1: setmetatable: vkray's sandbox runs no finalizers (__gc): "
                "they escape the step budget");
}

/// A PNG of one row whose header declares `width` x `height` (a valid IHDR, CRC included).
std::string png_declaring(uint32_t width, uint32_t height) {
  std::array<uint32_t, 256> table{};
  for (uint32_t n = 0; n < 256; ++n) {
    uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
    table[n] = c;
  }
  const auto crc = [&](const std::string& bytes) {
    uint32_t c = 0xffffffffu;
    for (unsigned char b : bytes) c = table[(c ^ b) & 0xff] ^ (c >> 8);
    return c ^ 0xffffffffu;
  };
  const auto be32 = [](uint32_t v) {
    return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
  };
  const std::string ihdr = "IHDR" + be32(width) + be32(height) + std::string{8, 2, 0, 0, 0};
  const std::string idat = "IDAT" + std::string{0x78, 0x01}; // a zlib header, no data
  return std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + ihdr + be32(crc(ihdr)) + be32(2) + idat +
         be32(crc(idat)) + be32(0) + "IEND" + be32(crc("IEND"));
}

TEST_F(Budgets, TextureDeclaring100000SquaredIsRefusedBeforeAllocating) {
  write_file(dir / "huge.png", png_declaring(100000, 100000));
  write_file(dir / "scene.json",
             small_json_scene(R"("textures": {"t": {"type": "image", "file": "huge.png"}},
  "materials": {"m": {"diffuse_texture": "t"}},)",
                              R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"})"));
  const Outcome run = vkray(render_args("scene.json"), small_budgets());
  EXPECT_EQ(run.signal, 0) << run.describe();
  EXPECT_EQ(run.status, 2) << run.describe();
  EXPECT_NE(run.first_line().find("huge.png': the image is 100000 x 100000 pixels, more than the "
                                  "33554432 pixels an image may have (set VKRAY_MAX_MEMORY to raise it)"),
            std::string::npos)
      << run.describe();
}

// OpenImageIO 2.4's read_image converts through a buffer of at least 64
// scanlines whatever the height: 7.7 GB for this one-row file (the image
// fuzzer's find). Read in its own type and converted, it is 150 MB, and its
// missing pixels are bad input.
TEST_F(Budgets, AOneRowImageTenMillionPixelsWideIsReadWithinTheBudget) {
  write_file(dir / "wide.ppm", "P6\n10000001 1 255\n 1");
  const Outcome run = vkray({"denoise", "wide.ppm", "-o", "out.exr"}, small_budgets());
  EXPECT_EQ(run.signal, 0) << run.describe();
  EXPECT_EQ(run.status, 2) << run.describe();
  EXPECT_EQ(run.first_line().rfind("vkray: error: cannot read image 'wide.ppm': ", 0), 0u) << run.describe();
  EXPECT_FALSE(fs::exists(dir / "out.exr"));
}

TEST_F(Budgets, HugeRenderSizeIsBadInputNotBadAlloc) {
  write_file(dir / "scene.json", small_json_scene());
  std::vector<std::string> args = render_args("scene.json");
  args.insert(args.end(), {"--width", "1000000", "--height", "1000000"});
  expect_exit_2(vkray(args, small_budgets()),
                "vkray: error: --width, --height: the image is 1000000 x 1000000 pixels, more than "
                "the 33554432 pixels an image may have (set VKRAY_MAX_MEMORY to raise it)");
  EXPECT_FALSE(fs::exists(dir / "out.png"));
}

TEST_F(Budgets, InputFileOverTheSizeLimitIsRefusedBeforeReading) {
  // a sparse file: 300 MiB declared, nothing on disk
  { std::ofstream(dir / "big.json", std::ios::binary).seekp((300 << 20) - 1) << ' '; }
  expect_exit_2(vkray(render_args("big.json"), small_budgets()),
                "vkray: error: big.json: the file holds 300 MiB, more than the 256 MiB an input file "
                "may hold (set VKRAY_MAX_MEMORY to raise it)");
}

} // namespace
} // namespace vkray::hostile

namespace vkray::hostile {
namespace {

TEST_F(Budgets, LuaPatternBacktrackingIsRefusedBeforeMatching) {
  write_file(dir / "pattern.lua",
             "local s = string.rep('a', 40)\nprint(s:match(string.rep('a*', 40) .. 'b'))\n");
  expect_exit_2(vkray(render_args("pattern.lua"), small_budgets()),
                "vkray: error: pattern.lua:2: string.match: a pattern with 40 repetitions against 40 "
                "characters could backtrack for hours (vkray bounds pattern matching: use fewer "
                "repetitions or a shorter string)");
}

const std::string lua_steps = "the script ran past its step budget of 10000000 Lua instructions (an "
                              "endless loop? set VKRAY_MAX_LUA_STEPS to raise it)";

// string.rep and table.move loop in C, where the count hook never fires:
// without their charge, these ran for hours (the first, found by fuzz.lua,
// allocates nothing; the second moves nils)
TEST_F(Budgets, LuaRepOfAnEmptyStringStopsAtTheStepBudget) {
  write_file(dir / "rep.lua", "local n = 1e12\nlocal s = ('').rep('', n)\n");
  expect_exit_2(vkray(render_args("rep.lua"), small_budgets()), "vkray: error: rep.lua:2: " + lua_steps);
}

TEST_F(Budgets, LuaTableMoveOfNilsStopsAtTheStepBudget) {
  write_file(dir / "move.lua", "local t = {}\ntable.move(t, 1, 1e12, 1)\n");
  expect_exit_2(vkray(render_args("move.lua"), small_budgets()), "vkray: error: move.lua:2: " + lua_steps);
}

// node:add_child walks the child's subtree for a cycle: a walk of 5000 nodes
// 4000 times is 2 10^7 steps of C++, past the budget of 10^7
TEST_F(Budgets, LuaCycleChecksAreChargedToTheStepBudget) {
  write_file(dir / "walk.lua",
             "local chain = gr.node('c0')\nlocal n = chain\n"
             "for i = 1, 5000 do local m = gr.node('c' .. i); n:add_child(m); n = m end\n"
             "local top, under = gr.node('top'), gr.node('under')\ntop:add_child(under)\n"
             "for i = 1, 4000 do under:add_child(chain) end\n");
  expect_exit_2(vkray(render_args("walk.lua"), small_budgets()), "vkray: error: walk.lua:6: " + lua_steps);
}

// the charges leave ordinary uses alone
TEST_F(Budgets, LuaRepAndMoveStillWork) {
  write_file(dir / "ok.lua",
             lua_scene("assert(('ab'):rep(3, ',') == 'ab,ab,ab')\n"
                       "assert(#string.rep('x', 100000) == 100000)\n"
                       "assert(table.concat(table.move({1, 2, 3}, 1, 3, 2), ' ') == '1 1 2 3')\n"
                       "root = gr.node('root')"));
  const Outcome run = vkray(render_args("ok.lua"), small_budgets());
  EXPECT_EQ(run.status, 0) << run.describe();
}

TEST_F(Budgets, LuaPlainFindAndSmallPatternsStillWork) {
  write_file(dir / "ok.lua",
             lua_scene("assert(('a.b'):find('.', 1, true) == 2)\n"
                       "assert(('mesh_12'):match('%d+') == '12')\n"
                       "assert(('x-y'):gsub('%-', '+') == 'x+y')\n"
                       "root = gr.node('root')"));
  const Outcome run = vkray(render_args("ok.lua"), small_budgets());
  EXPECT_EQ(run.status, 0) << run.describe();
}

} // namespace
} // namespace vkray::hostile
