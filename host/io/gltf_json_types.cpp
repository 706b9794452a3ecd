// gltf_json_types.cpp — see gltf_json_types.h.
#include "io/gltf_json_types.h"

#include <cstdint>
#include <cstring>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace vkray::gltf {

namespace {

using nlohmann::json;

struct Checker {
  const std::string& name;

  [[noreturn]] void fail(const std::string& path, const char* expected, const json& value) const {
    std::string got = value.dump();
    if (got.size() > 40) got = got.substr(0, 37) + "...";
    throw InputError(name + ": " + path + ": expected " + expected + ", got " +
                     std::string(value.type_name()) + " " + got);
  }
  void integer(const json& o, const char* key, const std::string& path) const {
    if (auto it = o.find(key); it != o.end() && !it->is_number_integer())
      fail(path + "." + key, "an integer", *it);
  }
  void numbers(const json& o, const char* key, const std::string& path) const {
    auto it = o.find(key);
    if (it == o.end()) return;
    if (!it->is_array()) fail(path + "." + key, "an array of numbers", *it);
    for (size_t i = 0; i < it->size(); ++i)
      if (!(*it)[i].is_number())
        fail(path + "." + key + "[" + std::to_string(i) + "]", "a number", (*it)[i]);
  }
  void number(const json& o, const char* key, const std::string& path) const {
    if (auto it = o.find(key); it != o.end() && !it->is_number())
      fail(path + "." + key, "a number", *it);
  }
  void integers(const json& o, const char* key, const std::string& path) const {
    auto it = o.find(key);
    if (it == o.end()) return;
    if (!it->is_array()) fail(path + "." + key, "an array of integers", *it);
    for (size_t i = 0; i < it->size(); ++i)
      if (!(*it)[i].is_number_integer())
        fail(path + "." + key + "[" + std::to_string(i) + "]", "an integer", (*it)[i]);
  }
  /// The objects of array `key` of `o`, each passed to `check` with its path.
  template <typename F>
  void each(const json& o, const char* key, const std::string& path, F check) const {
    auto it = o.find(key);
    if (it == o.end()) return;
    const std::string where = path.empty() ? key : path + "." + key;
    if (!it->is_array()) fail(where, "an array", *it);
    for (size_t i = 0; i < it->size(); ++i) {
      const std::string at = where + "[" + std::to_string(i) + "]";
      if (!(*it)[i].is_object()) fail(at, "an object", (*it)[i]);
      check((*it)[i], at);
    }
  }
  void texture_info(const json& o, const char* key, const std::string& path) const {
    auto it = o.find(key);
    if (it == o.end()) return;
    if (!it->is_object()) fail(path + "." + key, "an object", *it);
    integer(*it, "index", path + "." + key);
    integer(*it, "texCoord", path + "." + key);
  }
};

} // namespace

void check_json_types(const std::string& json_text, const std::string& name) {
  const json doc = json::parse(json_text, nullptr, /*allow_exceptions=*/false);
  if (!doc.is_object()) return; // tinygltf says why
  const Checker c{name};
  c.integer(doc, "scene", "");
  c.each(doc, "scenes", "",
         [&](const json& s, const std::string& p) { c.integers(s, "nodes", p); });
  c.each(doc, "nodes", "", [&](const json& n, const std::string& p) {
    for (const char* key : {"mesh", "camera", "skin"})
      c.integer(n, key, p);
    c.integers(n, "children", p);
    for (const char* key : {"matrix", "translation", "rotation", "scale"})
      c.numbers(n, key, p);
  });
  c.each(doc, "meshes", "", [&](const json& m, const std::string& p) {
    c.each(m, "primitives", p, [&](const json& prim, const std::string& pp) {
      for (const char* key : {"indices", "material", "mode"})
        c.integer(prim, key, pp);
      if (auto a = prim.find("attributes"); a != prim.end()) {
        if (!a->is_object()) c.fail(pp + ".attributes", "an object", *a);
        for (const auto& [key, value] : a->items())
          if (!value.is_number_integer()) c.fail(pp + ".attributes." + key, "an integer", value);
      }
    });
  });
  c.each(doc, "materials", "", [&](const json& m, const std::string& p) {
    c.numbers(m, "emissiveFactor", p);
    for (const char* key : {"normalTexture", "occlusionTexture", "emissiveTexture"})
      c.texture_info(m, key, p);
    if (auto pbr = m.find("pbrMetallicRoughness"); pbr != m.end() && pbr->is_object()) {
      const std::string pp = p + ".pbrMetallicRoughness";
      c.numbers(*pbr, "baseColorFactor", pp);
      c.number(*pbr, "metallicFactor", pp);
      c.number(*pbr, "roughnessFactor", pp);
      c.texture_info(*pbr, "baseColorTexture", pp);
      c.texture_info(*pbr, "metallicRoughnessTexture", pp);
    }
  });
  c.each(doc, "textures", "", [&](const json& t, const std::string& p) {
    c.integer(t, "source", p);
    c.integer(t, "sampler", p);
  });
}

std::string glb_json_chunk(const std::string& bytes) {
  if (bytes.size() < 20) return "";
  uint32_t length = 0, type = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  std::memcpy(&type, bytes.data() + 16, 4);
  if (type != 0x4E4F534Au || size_t(length) > bytes.size() - 20) return ""; // "JSON"
  return bytes.substr(20, length);
}

} // namespace vkray::gltf
