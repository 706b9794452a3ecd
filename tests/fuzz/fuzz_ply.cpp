// fuzz_ply.cpp — the PLY mesh reader (io/mesh_file.h: check_ply() and then
// assimp) on any bytes, written to a .ply file.
#include "fuzz_target.h"
#include "io/mesh_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  static const vkray::fuzz::InputFile file("ply", "ply");
  return vkray::fuzz::fuzz_importer([&] { vkray::load_mesh_file(file.write(data, size)); });
}
