// fuzz_xml.cpp — the CENG795 XML importer (io/xml_scene.h, through pugixml)
// on any text; relative paths (PLY files, images) resolve in tests/io/ceng795/.
#include "fuzz_target.h"
#include "io/xml_scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  static const std::filesystem::path directory = VKRAY_SOURCE_DIR "/tests/io/ceng795";
  return vkray::fuzz::fuzz_importer([&] {
    vkray::parse_xml_scene(std::string(vkray::fuzz::text_of(data, size)), "fuzz-input.xml", directory);
  });
}
