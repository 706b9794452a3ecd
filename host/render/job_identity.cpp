// job_identity.cpp — see job_identity.h.
#include "render/job_identity.h"

#include <cstdint>
#include <cstdio>
#include <vector>

namespace vkray {

namespace {

/// FNV-1a, 64 bit (Fowler, Noll and Vo; http://www.isthe.com/chongo/tech/comp/fnv/):
/// xor each byte in, then multiply by the FNV prime.
struct Fnv1a {
  uint64_t state = 0xcbf29ce484222325ull;
  void add(const void* data, size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < bytes; ++i) state = (state ^ p[i]) * 0x100000001b3ull;
  }
  template <typename T> void add(const std::vector<T>& v) {
    const uint64_t n = v.size();
    add(&n, sizeof(n)); // [a][bc] and [ab][c] hash apart
    add(v.data(), v.size() * sizeof(T));
  }
};

} // namespace

std::string scene_hash(const SceneBuffers& s) {
  SceneGlobals globals = s.globals;
  globals.blas_address = globals.triangles_address = uvec2(0);
  globals.attributes_address = globals.colors_address = uvec2(0);
  Fnv1a h;
  h.add(&globals, sizeof(globals));
  h.add(s.materials);
  h.add(s.lights);
  h.add(s.instances);
  h.add(s.shapes);
  h.add(s.meshes);
  h.add(s.tlas);
  h.add(s.blas);
  h.add(s.triangles);
  h.add(s.attributes);
  h.add(s.colors);
  h.add(s.motions);
  h.add(s.textures);
  h.add(s.texels);
  h.add(&s.environment, sizeof(s.environment));
  h.add(s.env_cdf);
  h.add(s.emitters);
  h.add(s.instance_emitters);
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(h.state));
  return hex;
}

nlohmann::json settings_json(const RenderConfig& config) {
  const RenderSettings& s = config.settings;
  std::vector<std::string> aovs;
  for (Aov a : s.aovs) aovs.emplace_back(aov_name(a));
  return {
      {"width", s.width},
      {"height", s.height},
      {"spp", s.spp},
      {"seed", s.seed},
      {"integrator", integrator_name(s.integrator)},
      {"max_depth", s.max_depth},
      {"aa", int(s.aa)},
      {"filter", int(s.filter)},
      {"filter_radius", pixel_filter_radius(s)},
      {"light_samples", s.light_samples},
      {"glossy_samples", s.glossy_samples},
      {"shade_exits", s.shade_exits},
      {"depth_of_field", s.depth_of_field},
      {"shutter", {s.shutter_open, s.shutter_close}},
      {"motion_blur", s.motion_blur},
      {"textures", s.textures},
      {"rr_depth", s.rr_depth},
      {"clamp", s.clamp},
      {"nee", s.nee},
      {"mis", s.mis},
      {"rr", s.rr},
      {"aovs", aovs},
      {"shadows", config.shadows},
      {"accel", config.use_bvh ? "bvh" : "none"},
      {"denoise", config.denoise},
  };
}

std::string settings_difference(const nlohmann::json& theirs, const nlohmann::json& ours,
                                const std::string& theirs_name, const std::string& ours_name) {
  std::string out;
  auto add = [&](const std::string& key, const nlohmann::json& a, const nlohmann::json& b) {
    if (!out.empty()) out += "; ";
    out += key + ": " + theirs_name + " has " + (a.is_null() ? "none" : a.dump()) + ", " +
           ours_name + " has " + (b.is_null() ? "none" : b.dump());
  };
  for (auto it = ours.begin(); it != ours.end(); ++it) {
    const nlohmann::json a = theirs.contains(it.key()) ? theirs.at(it.key()) : nlohmann::json();
    if (a != it.value()) add(it.key(), a, it.value());
  }
  for (auto it = theirs.begin(); it != theirs.end(); ++it)
    if (!ours.contains(it.key())) add(it.key(), it.value(), nullptr);
  return out;
}

} // namespace vkray
