// xml_errors_test.cpp — bad CENG795 files: each gives one message naming the
// file, the line and the element (or pugixml's reason, with its line), and
// `vkray render` exits with status 2 writing nothing.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/error.h"
#include "io/xml_scene.h"

#ifndef VKRAY_EXECUTABLE
#error "VKRAY_EXECUTABLE must name the vkray binary"
#endif

using namespace vkray;
namespace fs = std::filesystem;

namespace {

const std::string data_dir = VKRAY_SOURCE_DIR "/tests/io/ceng795/";

/// A minimal valid scene with `lights`, `materials` and `objects` spliced in
/// (the camera spans lines 2-11, so a splice's first line is 12).
std::string scene(const std::string& body) {
  return "<Scene>\n"
         "  <Cameras>\n"
         "    <Camera id=\"1\">\n"
         "      <Position>0 0 0</Position>\n"
         "      <Gaze>0 0 -1</Gaze>\n"
         "      <Up>0 1 0</Up>\n"
         "      <NearPlane>-1 1 -1 1</NearPlane>\n"
         "      <NearDistance>1</NearDistance>\n"
         "      <ImageResolution>8 8</ImageResolution>\n"
         "    </Camera>\n"
         "  </Cameras>\n" +
         body + "</Scene>\n";
}

/// `text` cut after its last "<Mesh id=\"1\">\n", as a file whose end is lost.
std::string truncated(const std::string& text) {
  const std::string mark = "<Mesh id=\"1\">\n";
  return text.substr(0, text.rfind(mark) + mark.size());
}

const std::string materials = "  <Materials><Material id=\"1\"><DiffuseReflectance>1 1 1</DiffuseReflectance></Material></Materials>\n"
                              "  <VertexData>0 0 -1  1 0 -1  0 1 -1</VertexData>\n";

std::string error_of(const std::string& text) {
  try {
    parse_xml_scene(text, "bad.xml", data_dir);
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

struct BadCase {
  const char* name;
  std::string text;
  std::string message;
};

std::vector<BadCase> bad_cases() {
  return {
      {"Truncated", truncated(scene(materials + "  <Objects>\n    <Mesh id=\"1\">\n")),
       "bad.xml:15: malformed XML: Start-end tags mismatch"},
      {"NotXml", "this is not XML\n", "bad.xml:1: malformed XML: No document element found"},
      {"WrongRoot", "<Scene2/>", "bad.xml:1: expected the root element <Scene>, got <Scene2>"},
      {"WrongType",
       scene(materials + "  <Objects>\n    <Sphere id=\"1\"><Material>1</Material><Center>1</Center>"
                         "<Radius>big</Radius></Sphere>\n  </Objects>\n"),
       "bad.xml:15: Scene/Objects/Sphere[id=1]/Radius: expected a number, got 'big'"},
      {"TooFewNumbers",
       scene("  <Lights>\n    <PointLight id=\"2\">\n      <Position>0 0</Position>\n"
             "      <Intensity>1 1 1</Intensity>\n    </PointLight>\n  </Lights>\n" + materials +
             "  <Objects/>\n"),
       "bad.xml:14: Scene/Lights/PointLight[id=2]/Position: expected 3 numbers, got 2"},
      {"IndexOutOfRange",
       scene(materials + "  <Objects>\n    <Mesh id=\"4\">\n      <Material>1</Material>\n"
                         "      <Faces>1 2 9</Faces>\n    </Mesh>\n  </Objects>\n"),
       "bad.xml:17: Scene/Objects/Mesh[id=4]/Faces: vertex index 9 is out of range (VertexData "
       "holds 3 vertices, indexed from 1)"},
      {"ZeroIndexOneBased",
       scene(materials + "  <Objects>\n    <Triangle id=\"1\"><Material>1</Material>"
                         "<Indices>0 1 2</Indices></Triangle>\n  </Objects>\n"),
       "bad.xml:15: Scene/Objects/Triangle[id=1]/Indices: vertex index 0 is out of range "
       "(VertexData holds 3 vertices, indexed from 1)"},
      {"MissingPlyFile",
       scene(materials + "  <Objects>\n    <Mesh id=\"1\">\n      <Material>1</Material>\n"
                         "      <Faces plyFile=\"missing.ply\"/>\n    </Mesh>\n  </Objects>\n"),
       "bad.xml:17: Scene/Objects/Mesh[id=1]/Faces: file 'missing.ply' not found (looked for " +
           data_dir + "missing.ply)"},
      {"UnknownElement",
       scene("  <Lights>\n    <AmbientLight>1 1 1</AmbientLight>\n    <LaserLight id=\"1\"/>\n"
             "  </Lights>\n" + materials + "  <Objects/>\n"),
       "bad.xml:14: Scene/Lights/LaserLight[id=1]: unknown element <LaserLight> (expected one of: "
       "AmbientLight, PointLight, AreaLight, DirectionalLight, SpotLight, "
       "SphericalDirectionalLight)"},
      {"UnknownChild",
       scene(materials + "  <Objects>\n    <Sphere id=\"1\"><Material>1</Material><Center>1</Center>"
                         "<Radius>1</Radius><Radiance>1 1 1</Radiance></Sphere>\n  </Objects>\n"),
       "bad.xml:15: Scene/Objects/Sphere[id=1]/Radiance: unknown element <Radiance> (expected one "
       "of: Material, Texture, Textures, Transformations, MotionBlur, Center, Radius)"},
      {"UnknownMaterial",
       scene(materials + "  <Objects>\n    <Sphere id=\"1\">\n      <Material>7</Material>\n"
                         "      <Center>1</Center><Radius>1</Radius>\n    </Sphere>\n  </Objects>\n"),
       "bad.xml:16: Scene/Objects/Sphere[id=1]/Material: unknown material '7'"},
      {"UnknownTransformation",
       scene(materials + "  <Objects>\n    <Sphere id=\"1\"><Material>1</Material><Center>1</Center>"
                         "<Radius>1</Radius>\n      <Transformations>t1</Transformations></Sphere>\n"
                         "  </Objects>\n"),
       "bad.xml:16: Scene/Objects/Sphere[id=1]/Transformations: unknown transformation 't1'"},
      {"UnknownBaseMesh",
       scene(materials + "  <Objects>\n    <MeshInstance id=\"2\" baseMeshId=\"1\"/>\n  </Objects>\n"),
       "bad.xml:15: Scene/Objects/MeshInstance[id=2]: attribute baseMeshId: unknown mesh '1'"},
      {"FractionalIndex",
       scene(materials + "  <Objects>\n    <Mesh id=\"1\"><Material>1</Material>\n"
                         "      <Faces>1 2 3.5</Faces></Mesh>\n  </Objects>\n"),
       "bad.xml:16: Scene/Objects/Mesh[id=1]/Faces: expected an integer, got '3.5'"},
      {"MissingCamera", "<Scene>\n  <Objects/>\n</Scene>\n", "bad.xml:1: Scene: missing <Cameras>"},
      {"BadNearPlane",
       "<Scene>\n<Cameras><Camera id=\"1\"><Position>0 0 0</Position><Gaze>0 0 -1</Gaze>"
       "<Up>0 1 0</Up>\n<NearPlane>1 -1 -1 1</NearPlane><NearDistance>1</NearDistance>"
       "<ImageResolution>8 8</ImageResolution></Camera></Cameras><Objects/></Scene>\n",
       "bad.xml:3: Scene/Cameras/Camera[id=1]/NearPlane: expected left < right and bottom < top, got "
       "1 -1 -1 1"},
  };
}

class XmlBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(XmlBadInput, ExactMessage) { EXPECT_EQ(error_of(GetParam().text), GetParam().message); }

INSTANTIATE_TEST_SUITE_P(Ceng795, XmlBadInput, ::testing::ValuesIn(bad_cases()),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(XmlBadInputCli, ExitsWithStatusTwoAndWritesNothing) {
  fs::path dir = fs::temp_directory_path() / ("vkray-xml-bad-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::path file = dir / "bad.xml", out = dir / "out.png", err = dir / "err.txt";
  std::ofstream(file) << scene(materials + "  <Objects>\n    <Mesh id=\"4\">\n      <Material>1</Material>\n"
                                           "      <Faces>1 2 9</Faces>\n    </Mesh>\n  </Objects>\n");
  std::string command = std::string(VKRAY_EXECUTABLE) + " render " + file.string() +
                        " --device cpu -o " + out.string() + " 2>" + err.string();
  int raw = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 2);
  std::ifstream in(err);
  std::string message((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(message.find(file.string() + ":17: Scene/Objects/Mesh[id=4]/Faces: vertex index 9 is out of range"),
            std::string::npos)
      << message;
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

} // namespace
