// fuzz_gltf.cpp — the glTF 2.0 importer (io/gltf_scene.h, through tinygltf)
// on any bytes, written to a .gltf file (a .glb when they start with "glTF").
#include "fuzz_target.h"
#include "io/gltf_scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  static const vkray::fuzz::InputFile gltf("gltf", "gltf"), glb("glb", "glb");
  const bool binary = size >= 4 && std::string_view(reinterpret_cast<const char*>(data), 4) == "glTF";
  const vkray::fuzz::InputFile& file = binary ? glb : gltf;
  return vkray::fuzz::fuzz_importer([&] {
    std::filesystem::path path = file.write(data, size);
    vkray::import_gltf(path, path.string());
  });
}
