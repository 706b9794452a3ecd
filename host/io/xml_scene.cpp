// xml_scene.cpp — the CENG795 XML importer's top level: the document, the
// scene-wide settings and the order the sections are read in (ids are
// defined before they are used, whatever the file's order). See
// docs/ceng795-xml.md for the mapping.
#include "io/xml_scene.h"

#include <cctype>
#include <cmath>
#include <cstdio>

#include "core/color.h"
#include "core/error.h"
#include "core/file.h"
#include "io/xml_internal.h"

namespace vkray {

namespace xml {

uint32_t Builder::vertex_index(pugi::xml_node node, int64_t index, int64_t offset) const {
  int64_t i = index + offset - (zero_based ? 0 : 1);
  if (i < 0 || i >= int64_t(vertices.size()))
    file.fail(node, "vertex index " + std::to_string(index) +
                        (offset ? " (offset " + std::to_string(offset) + ")" : "") +
                        " is out of range (VertexData holds " + std::to_string(vertices.size()) +
                        " vertices, indexed from " + (zero_based ? "0" : "1") + ")");
  return uint32_t(i);
}

std::string Builder::resolve_file(pugi::xml_node node, const std::string& name) const {
  std::filesystem::path path = std::filesystem::path(name).is_absolute()
                                   ? std::filesystem::path(name)
                                   : file.directory() / name;
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    file.fail(node, "file '" + name + "' not found (looked for " + path.string() + ")");
  return path.string();
}

glm::vec3 degamma(glm::vec3 c) { return srgb_decode(c); }

namespace {

/// The 0-255 convention of the homeworks without <Tonemap>: the radiance is
/// written clamped, unencoded, 255 being white, truncated to 8 bits. Expressed
/// as an exposure of 1/255 and a gamma-1 encoding of the clamp operator.
// TONE MAPPING (joins RenderSettings::tone_map of the JSON `render` object).
ToneMapSettings ceng795_clamp_tone_map() {
  ToneMapSettings t;
  t.op = ToneMapOperator::clamp;
  t.exposure_stops = float(-std::log2(255.0));
  t.encoding = DisplayEncoding::gamma;
  t.gamma = 1;
  t.truncate = true;
  return t;
}

void read_vertex_data(Builder& b, pugi::xml_node node) {
  if (node.attribute("binaryFile"))
    b.file.fail(node, "attribute binaryFile: binary vertex files are not supported yet");
  std::vector<float> v = b.file.floats(node);
  if (v.size() % 3) b.file.fail(node, "expected x y z triples, got " + std::to_string(v.size()) + " numbers");
  for (size_t i = 0; i < v.size(); i += 3) b.vertices.push_back({v[i], v[i + 1], v[i + 2]});
}

void read_tex_coord_data(Builder& b, pugi::xml_node node) {
  std::vector<float> v = b.file.floats(node);
  if (v.size() % 2) b.file.fail(node, "expected u v pairs, got " + std::to_string(v.size()) + " numbers");
  // the course's v runs down the image; vkray's up (texel row 0 at the bottom)
  for (size_t i = 0; i < v.size(); i += 2) b.uvs.push_back({v[i], 1 - v[i + 1]});
}

/// Every <Camera>, each with its own settings (over the scene-wide ones
/// read so far) and its ImageName; the first is the scene's camera. A file of
/// several cameras renders them all (Scene::render_all_cameras).
void read_cameras(Builder& b, pugi::xml_node cameras) {
  XmlFile& f = b.file;
  const RenderSettings scene_wide = b.scene.settings;
  std::vector<NamedCamera> all;
  for (pugi::xml_node node : cameras.children("Camera")) {
    NamedCamera named;
    RenderSettings settings = scene_wide;
    read_camera(b, node, named.camera, settings);
    named.settings = settings;
    if (pugi::xml_node image = node.child("ImageName")) {
      named.output = f.text(image);
      if (named.output.empty()) f.fail(image, "must name a file");
      for (size_t i = 0; i < all.size(); ++i)
        if (all[i].output == named.output)
          f.warn(image, "'" + named.output + "' is camera " + std::to_string(i) +
                            "'s image too: this camera's render replaces it");
    }
    // an HDR homework's EXR comes with its tone-mapped PNG, as the course writes them
    std::filesystem::path image_path(named.output);
    std::string extension = image_path.extension().string();
    for (char& ch : extension) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    if (extension == ".exr" && node.child("Tonemap"))
      named.tone_mapped_output = image_path.replace_extension(".png").string();
    named.name = named.output;
    all.push_back(std::move(named));
  }
  Scene& s = b.scene;
  s.camera = all.front().camera;
  s.settings = *all.front().settings;
  s.output = all.front().output;
  s.tone_mapped_output = all.front().tone_mapped_output;
  if (all.size() > 1) {
    s.cameras = std::move(all);
    s.render_all_cameras = true;
  }
}

void read_scene(Builder& b, pugi::xml_node root) {
  XmlFile& f = b.file;
  f.expect_children(root, {"BackgroundColor", "BackgroundTexture", "ShadowRayEpsilon",
                           "IntersectionTestEpsilon", "MaxRecursionDepth", "ZeroBasedIndexing",
                           "Cameras", "Lights", "BRDFs", "Materials", "Transformations",
                           "VertexData", "TexCoordData", "Textures", "Objects"});
  Scene& s = b.scene;
  RenderSettings& r = s.settings;
  // the course's defaults
  r.shadow_epsilon = 1e-3f;
  r.max_depth = 1 + 5;
  r.aa = AaMode::jitter;
  s.background = {};
  s.ambient_light = glm::vec3(0);
  r.tone_map = ceng795_clamp_tone_map();
  // the course's ray tracer shades every hit, those inside glass too
  r.shade_exits = true;

  if (auto n = root.child("BackgroundColor")) s.background.color = f.vec3(n);
  if (auto n = root.child("ShadowRayEpsilon")) {
    r.shadow_epsilon = f.number(n);
    if (r.shadow_epsilon < 0) f.fail(n, "must be >= 0");
  }
  if (auto n = root.child("IntersectionTestEpsilon")) {
    f.number(n);
    f.warn(n, "not used: vkray's intersection tests need no epsilon");
  }
  if (auto n = root.child("MaxRecursionDepth")) {
    int64_t depth = f.integer(n);
    if (depth < 0 || depth > 16) f.fail(n, "must be 0 to 16, got " + std::to_string(depth));
    b.max_recursion_depth = uint32_t(depth);
  }
  r.max_depth = course_max_depth(b.max_recursion_depth, r.integrator, r.nee);
  if (auto n = root.child("ZeroBasedIndexing")) b.zero_based = f.boolean(n);
  for (auto n : root.children("VertexData")) read_vertex_data(b, n);
  for (auto n : root.children("TexCoordData")) read_tex_coord_data(b, n);

  pugi::xml_node cameras = f.required(root, "Cameras");
  f.expect_children(cameras, {"Camera"});
  f.required(cameras, "Camera");
  read_cameras(b, cameras);

  if (auto n = root.child("Textures")) read_textures(b, n); // images, for the lights too
  if (auto n = root.child("Lights")) read_lights(b, n);
  if (auto n = root.child("BRDFs")) read_brdfs(b, n);
  if (auto n = root.child("BackgroundTexture")) read_background_texture(b, n);
  if (auto n = root.child("Materials")) read_materials(b, n);
  if (auto n = root.child("Transformations")) read_transformations(b, n);
  read_objects(b, f.required(root, "Objects"));
}

} // namespace
} // namespace xml

XmlSceneImport parse_xml_scene(std::string text, const std::string& filename,
                               const std::filesystem::path& directory) {
  XmlFile file(std::move(text), filename, directory);
  pugi::xml_node root = file.document().document_element();
  if (!root || std::string(root.name()) != "Scene")
    throw InputError(filename + ":" + std::to_string(file.line_of(root.offset_debug())) +
                     ": expected the root element <Scene>, got <" + root.name() + ">");
  xml::Builder builder(file);
  xml::read_scene(builder, root);
  return {std::move(builder.scene), file.warnings()};
}

Scene load_xml_scene(const std::filesystem::path& path) {
  std::string text = read_input_file(path, path.string());
  XmlSceneImport result = parse_xml_scene(std::move(text), path.string(), path.parent_path());
  for (const std::string& w : result.warnings) std::fprintf(stderr, "vkray: warning: %s\n", w.c_str());
  return std::move(result.scene);
}

} // namespace vkray
