// fuzz_obj.cpp — the OBJ mesh reader (io/mesh_file.h, assimp with the MTL
// checks) on any bytes, written to an .obj file beside a copy of
// scenes/meshes/knot.mtl, so that the seeds' "mtllib knot.mtl" is found.
#include "fuzz_target.h"
#include "io/mesh_file.h"

namespace {

const vkray::fuzz::InputFile& input_file() {
  static const vkray::fuzz::InputFile file = [] {
    vkray::fuzz::InputFile f("obj", "obj");
    f.add_beside(VKRAY_SOURCE_DIR "/scenes/meshes/knot.mtl");
    return f;
  }();
  return file;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const vkray::fuzz::InputFile& file = input_file();
  return vkray::fuzz::fuzz_importer([&] { vkray::load_mesh_file(file.write(data, size)); });
}
