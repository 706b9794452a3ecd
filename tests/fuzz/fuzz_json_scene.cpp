// fuzz_json_scene.cpp — the JSON scene importer (io/json_scene.h) on any text.
// The scene is named as a file of scenes/, so that the seeds' mesh and
// texture files (meshes/knot.obj, textures/tiles.png) are found and read.
#include "fuzz_target.h"
#include "io/json_scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  static const std::string filename = VKRAY_SOURCE_DIR "/scenes/fuzz-input.json";
  return vkray::fuzz::fuzz_importer(
      [&] { vkray::parse_json_scene(vkray::fuzz::text_of(data, size), filename); });
}
