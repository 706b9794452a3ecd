// fuzz_lua.cpp — the CS488 Lua importer (io/lua_scene.h) on any text, with a
// step budget so that an endless loop the fuzzer writes is an InputError
// rather than a hang. The script is named as a file of tests/io/lua/, so the
// seeds' mesh paths resolve.
#include "fuzz_target.h"
#include "io/lua_scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  static const std::string filename = VKRAY_SOURCE_DIR "/tests/io/lua/fuzz-input.lua";
  return vkray::fuzz::fuzz_importer(
      [&] { vkray::parse_lua_scene(vkray::fuzz::text_of(data, size), filename, 2'000'000); });
}
