// scene_to_json.cpp — Scene → the JSON document of docs/scene-format.md (see
// io/json_writer.h): camera, background, textures, materials, lights, meshes,
// shapes and render settings, each field with the key its reader reads.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <set>
#include <unordered_map>

#include <glm/gtc/constants.hpp>

#include "core/error.h"
#include "io/json_writer.h"
#include "scene/smooth_normals.h"

namespace vkray {

namespace {

// ---- Numbers, vectors, matrices ---------------------------------------------

/// A float as the JSON number that reads back as the same float: the shortest
/// decimal that does, unless that decimal rounds to another float by way of
/// a double (double rounding), when the float's exact value is written.
Json number(float value) {
  if (!std::isfinite(value))
    throw InputError("cannot write the number " + format_number(value) +
                     " (JSON has no NaN or infinity)");
  double shortest = 0;
  const std::string text = format_number(value);
  std::from_chars(text.data(), text.data() + text.size(), shortest);
  const bool fits = std::abs(shortest) <= double(std::numeric_limits<float>::max()); // the reader's check
  return fits && float(shortest) == value ? shortest : double(value);
}

Json vec3(glm::vec3 v) { return Json::array({number(v.x), number(v.y), number(v.z)}); }

/// A transform as one "matrix" operation, rows of the affine matrix.
Json transform(const glm::mat4& m) {
  Json rows = Json::array();
  for (int r = 0; r < 4; ++r)
    rows.push_back(Json::array({number(m[0][r]), number(m[1][r]), number(m[2][r]), number(m[3][r])}));
  return Json::array({Json{{"matrix", rows}}});
}

float degrees_of(float cosine) {
  return float(std::acos(std::clamp(double(cosine), -1.0, 1.0)) * 180.0 / glm::pi<double>());
}

// ---- Enumerations, as the reader spells them ------------------------------------

template <typename Enum, std::size_t N> const char* name_of(Enum value, const char* const (&names)[N]) {
  return names[std::size_t(value)];
}
constexpr const char* sensor_fits[] = {"auto", "horizontal", "vertical"};
constexpr const char* material_types[] = {"phong", "dielectric", "conductor"};
constexpr const char* fresnel_modes[] = {"exact", "schlick"};
constexpr const char* path_bsdfs[] = {"automatic", "lambert", "glossy", "phong", "blinn_phong",
                                      "conductor", "dielectric", "rough_dielectric",
                                      "metallic_roughness"};
constexpr const char* texture_types[] = {"image", "checker", "noise"};
constexpr const char* texture_wraps[] = {"repeat", "clamp", "mirror"};
constexpr const char* texture_filters[] = {"nearest", "bilinear"};
constexpr const char* texture_spaces[] = {"uv", "object"};
constexpr const char* noise_modes[] = {"perlin", "turbulence", "vein"};
constexpr const char* background_types[] = {"constant", "gradient", "image"};
constexpr const char* background_mappings[] = {"screen", "latlong"};
constexpr const char* shape_types[] = {"sphere", "box",   "quad",  "disk",
                                       "cylinder", "cone", "torus", "mesh", "plane"};
constexpr const char* aa_modes[] = {"jitter", "grid", "none"};
constexpr const char* pixel_filters[] = {"box", "tent", "gaussian"};

// ---- Sections ---------------------------------------------------------------------

Json background_json(const Background& b, const std::vector<std::string>& texture_names) {
  Json j = {{"type", name_of(b.type, background_types)}};
  switch (b.type) {
  case BackgroundType::constant: j["color"] = vec3(b.color); break;
  case BackgroundType::gradient:
    j["top"] = vec3(b.top);
    j["bottom"] = vec3(b.bottom);
    break;
  case BackgroundType::image:
    j["texture"] = texture_names.at(std::size_t(b.texture));
    j["mapping"] = name_of(b.mapping, background_mappings);
    j["color"] = vec3(b.color);
    break;
  }
  return j;
}

Json texture_json(const Texture& t, const std::string& file) {
  Json j = {{"type", name_of(t.type, texture_types)}};
  if (t.type == TextureType::image) {
    j["file"] = file;
    j["wrap"] = name_of(t.wrap, texture_wraps);
    j["filter"] = name_of(t.filter, texture_filters);
    j["srgb"] = t.srgb;
    return j;
  }
  if (t.type == TextureType::noise) {
    j["mode"] = name_of(t.noise, noise_modes);
    j["octaves"] = t.octaves;
    j["vein_strength"] = number(t.vein_strength);
  }
  j["scale"] = number(t.scale);
  j["color_a"] = vec3(t.color_a);
  j["color_b"] = vec3(t.color_b);
  j["space"] = name_of(t.space, texture_spaces);
  return j;
}

/// A material with every key; a glossiness that does not follow from the
/// roughness is written beside it (the reader sets it after the roughness).
Json material_json(const Material& m, const std::vector<std::string>& texture_names) {
  Json j = {{"type", name_of(m.type, material_types)},
            {"ambient", vec3(m.ambient)},
            {"diffuse", vec3(m.diffuse)},
            {"specular", vec3(m.specular)},
            {"shininess", number(m.shininess)},
            {"reflectivity", vec3(m.reflectivity)},
            {"transparency", vec3(m.transparency)},
            {"ior", number(m.ior)},
            {"absorption", vec3(m.absorption)},
            {"fresnel", name_of(m.fresnel, fresnel_modes)},
            {"eta", vec3(m.eta)},
            {"k", vec3(m.k)}};
  // "roughness" sets both roughness and glossiness; "glossiness" after it only the latter
  if (m.roughness > 0) j["roughness"] = number(m.roughness);
  if (m.roughness == 0 || glossiness_of_roughness(m.roughness) != m.glossiness)
    j["glossiness"] = number(m.glossiness);
  const std::pair<const char*, int32_t> slots[] = {{"diffuse_texture", m.diffuse_texture},
                                                   {"specular_texture", m.specular_texture},
                                                   {"emission_texture", m.emission_texture},
                                                   {"normal_map", m.normal_texture},
                                                   {"bump_map", m.bump_texture}};
  for (const auto& [key, slot] : slots)
    if (slot != invalid_id) j[key] = texture_names.at(std::size_t(slot));
  j["bump_scale"] = number(m.bump_scale);
  j["emission"] = vec3(m.emission);
  if (m.bsdf != PathBsdf::automatic) j["bsdf"] = name_of(m.bsdf, path_bsdfs);
  j["metallic"] = number(m.metallic);
  j["sigma"] = number(m.sigma);
  if (m.alpha_mode != AlphaMode::opaque)
    j["alpha_mode"] = m.alpha_mode == AlphaMode::mask ? "mask" : "blend";
  j["alpha"] = number(m.alpha);
  j["alpha_cutoff"] = number(m.alpha_cutoff);
  return j;
}

Json light_json(const Light& l) {
  Json j;
  switch (l.type) {
  case LightType::point:
  case LightType::sphere:
    j = {{"type", l.type == LightType::point ? "point" : "sphere"},
         {"position", vec3(l.position)},
         {"intensity", vec3(l.intensity)}};
    if (l.type == LightType::sphere) j["radius"] = number(l.radius);
    break;
  case LightType::quad:
    j = {{"type", "rectangle"},    {"position", vec3(l.position)}, {"radiance", vec3(l.intensity)},
         {"edge_u", vec3(l.edge_u)}, {"edge_v", vec3(l.edge_v)}};
    break;
  case LightType::disk:
    j = {{"type", "disk"},           {"position", vec3(l.position)}, {"radiance", vec3(l.intensity)},
         {"normal", vec3(l.normal)}, {"radius", number(l.radius)}};
    break;
  case LightType::spot:
    // the keys of the spot light: cone half-angles in degrees
    j = {{"type", "spot"},
         {"position", vec3(l.position)},
         {"direction", vec3(l.direction)},
         {"intensity", vec3(l.intensity)},
         {"inner_angle", number(degrees_of(l.cos_inner))},
         {"outer_angle", number(degrees_of(l.cos_outer))},
         {"falloff_exponent", number(l.spot_exponent)}};
    break;
  case LightType::directional:
    return {{"type", "directional"}, {"direction", vec3(l.direction)}, {"irradiance", vec3(l.intensity)}};
  }
  j["attenuation"] = vec3(l.attenuation);
  return j;
}

/// "smooth_normals" as the scene file gave it: true (no crease) or
/// {"crease_angle": DEGREES}.
Json smooth_normals_json(float crease_degrees) {
  if (crease_degrees == smooth_normals_no_crease) return true;
  return {{"crease_angle", number(crease_degrees)}};
}

/// A mesh as inline "vertices", "indices" and, where it has them, "normals"
/// (or the "smooth_normals" key that computed them), "uvs" and "colors" (RGBA).
Json inline_mesh_json(const Mesh& mesh) {
  Json vertices = Json::array(), indices = Json::array();
  for (glm::vec3 p : mesh.positions) vertices.push_back(vec3(p));
  for (glm::uvec3 t : mesh.triangles) indices.push_back(Json::array({t.x, t.y, t.z}));
  Json j = {{"vertices", vertices}, {"indices", indices}};
  if (mesh.smooth_crease_degrees) {
    j["smooth_normals"] = smooth_normals_json(*mesh.smooth_crease_degrees);
  } else if (!mesh.normals.empty()) {
    Json normals = Json::array();
    for (glm::vec3 n : mesh.normals) normals.push_back(vec3(n));
    j["normals"] = normals;
  }
  if (!mesh.uvs.empty()) {
    Json uvs = Json::array();
    for (glm::vec2 uv : mesh.uvs) uvs.push_back(Json::array({number(uv.x), number(uv.y)}));
    j["uvs"] = uvs;
  }
  Json colors = Json::array();
  for (glm::vec4 c : mesh.colors)
    colors.push_back(Json::array({number(c.x), number(c.y), number(c.z), number(c.w)}));
  j["colors"] = colors;
  return j;
}

/// A mesh written to `file` (its normals left out when "smooth_normals" computes them).
Json file_mesh_json(const Mesh& mesh, const std::string& file) {
  Json j = {{"file", file}};
  if (mesh.smooth_crease_degrees) j["smooth_normals"] = smooth_normals_json(*mesh.smooth_crease_degrees);
  return j;
}

Json shape_json(const Shape& s, const std::vector<std::string>& material_names) {
  Json j = {{"type", name_of(s.type, shape_types)}};
  if (s.material != invalid_id) j["material"] = material_names.at(std::size_t(s.material));
  if (s.transform != glm::mat4(1.0f)) j["transform"] = transform(s.transform);
  if (s.transform_end) j["transform_end"] = transform(*s.transform_end);
  if (s.velocity != glm::vec3(0)) j["velocity"] = vec3(s.velocity);
  switch (s.type) {
  case ShapeType::sphere:
    j["center"] = vec3(s.center);
    j["radius"] = number(s.radius);
    break;
  case ShapeType::box:
    j["min"] = vec3(s.min);
    j["max"] = vec3(s.max);
    break;
  case ShapeType::quad:
    j["corner"] = vec3(s.corner);
    j["edge_u"] = vec3(s.edge_u);
    j["edge_v"] = vec3(s.edge_v);
    break;
  case ShapeType::disk:
    j["radius"] = number(s.radius);
    j["inner_radius"] = number(s.inner_radius);
    break;
  case ShapeType::cylinder:
  case ShapeType::cone:
    j["radius"] = number(s.radius);
    j["height"] = number(s.height);
    if (s.type == ShapeType::cone) j["top_radius"] = number(s.top_radius);
    j["capped"] = s.capped;
    break;
  case ShapeType::torus:
    j["major_radius"] = number(s.major_radius);
    j["minor_radius"] = number(s.minor_radius);
    break;
  case ShapeType::mesh: j["mesh"] = "mesh" + std::to_string(s.mesh); break;
  case ShapeType::plane:
    j["point"] = vec3(s.point);
    j["normal"] = vec3(s.normal);
    break;
  }
  return j;
}

Json render_json(const RenderSettings& r, std::vector<std::string>& warnings) {
  Json j = {{"width", r.width},
            {"height", r.height},
            {"spp", r.spp},
            {"max_depth", r.max_depth},
            {"integrator", integrator_name(r.integrator)},
            {"seed", r.seed},
            {"shadow_epsilon", number(r.shadow_epsilon)},
            {"aa", name_of(r.aa, aa_modes)},
            {"filter", name_of(r.filter, pixel_filters)}};
  if (r.filter_radius) j["filter_radius"] = number(*r.filter_radius);
  j["gaussian_sigma"] = number(r.gaussian_sigma);
  j["soft_shadows"] = r.light_samples;
  j["glossy_samples"] = r.glossy_samples;
  j["shutter"] = Json::array({number(r.shutter_open), number(r.shutter_close)});
  j["motion_blur"] = r.motion_blur;
  if (r.shade_exits) j["shade_exits"] = true;
  j["fps"] = number(r.fps);
  j["rr_depth"] = r.rr_depth;
  if (r.clamp > 0) j["clamp"] = number(r.clamp);
  if (!r.aovs.empty()) {
    Json aovs = Json::array();
    for (Aov aov : r.aovs) aovs.push_back(aov_name(aov));
    j["aovs"] = aovs;
  }
  const ToneMapSettings& t = r.tone_map;
  const char* operators[] = {"clamp", "reinhard", "aces"};
  Json tone = {{"operator", operators[int(t.op)]}, {"exposure", number(t.exposure_stops)}};
  if (t.op == ToneMapOperator::reinhard) {
    tone["key"] = number(t.key);
    tone["burn"] = number(t.burn_percent);
    if (t.delta != ToneMapSettings{}.delta) tone["delta"] = number(t.delta);
  }
  if (t.encoding == DisplayEncoding::gamma) tone["gamma"] = number(t.gamma);
  j["tonemap"] = tone;
  if (t.truncate)
    warnings.push_back("render.tonemap: 8-bit codes rounded down (CENG795's convention) are written "
                       "as rounded to nearest");
  j["nee"] = r.nee;
  j["mis"] = r.mis;
  j["rr"] = r.rr;
  // command-line switches only (--no-dof, --no-textures): no key in the format
  if (!r.depth_of_field) warnings.push_back("render: depth of field off is not written (use --no-dof)");
  if (!r.textures) warnings.push_back("render: textures off is not written (use --no-textures)");
  return j;
}

} // namespace

std::vector<std::string> unique_names(const std::vector<std::string>& names,
                                      const std::string& fallback) {
  std::set<std::string> taken(names.begin(), names.end());
  std::set<std::string> used;
  std::vector<std::string> out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::string name = names[i].empty() ? fallback + " " + std::to_string(i) : names[i];
    if (used.contains(name) || (names[i].empty() && taken.contains(name))) {
      std::string base = name;
      for (int n = 2; used.contains(name) || taken.contains(name); ++n)
        name = base + " (" + std::to_string(n) + ")";
    }
    used.insert(name);
    out.push_back(name);
  }
  return out;
}

Json camera_to_json(const Camera& c, const RenderSettings& r, std::vector<std::string>& warnings) {
  if (c.model == CameraModel::window) {
    const glm::vec4 w = c.window;
    if (w.x + w.y != 0 || w.z + w.w != 0)
      warnings.push_back("camera: an off-centre image window (CENG795 NearPlane) is written as the centred one");
    if (std::abs((w.y - w.x) / (w.w - w.z) * float(r.height) / float(r.width) - 1) > 1e-4f)
      warnings.push_back("camera: the image window's aspect differs from the image's; the field of view "
                         "written is the vertical one");
  }
  Json j = {{"position", vec3(c.position)}, {"direction", vec3(c.forward)}, {"up", vec3(c.up)}};
  if (c.model == CameraModel::orthographic) {
    j["projection"] = "orthographic";
    j["window"] = Json::array({number(c.window.x), number(c.window.y), number(c.window.z),
                               number(c.window.w)});
  } else if (c.model == CameraModel::window) {
    // a centred window is a vertical field of view; the pixels' aspect then
    // follows the image, which matches when the window has the image's aspect
    j["fov"] = number(glm::degrees(2.0f * std::atan(0.5f * (c.window.w - c.window.z))));
  } else if (c.model == CameraModel::fov) {
    j["fov"] = number(c.fov_y_degrees);
  } else {
    j["focal_length_mm"] = number(c.focal_length_mm);
    j["sensor_width_mm"] = number(c.sensor_width_mm);
    j["sensor_fit"] = name_of(c.sensor_fit, sensor_fits);
  }
  j["aperture_radius"] = number(c.aperture_radius);
  if (c.focus_distance) j["focus_distance"] = number(*c.focus_distance);
  return j;
}

Json scene_to_json(const Scene& scene, const JsonFileNames& files, std::vector<std::string>& warnings) {
  if (!scene.camera.animation.empty() ||
      std::any_of(scene.shapes.begin(), scene.shapes.end(), [](const Shape& s) { return !s.animation.empty(); }))
    warnings.push_back("keyframes are not written: the shapes and the camera are written as they stand "
                       "at time 0");
  std::vector<std::string> texture_names, material_names;
  for (const Texture& t : scene.textures) texture_names.push_back(t.name);
  for (const Material& m : scene.materials) material_names.push_back(m.name);
  texture_names = unique_names(texture_names, "texture");
  material_names = unique_names(material_names, "material");

  Json j = {{"format", "vkray-scene"}, {"version", 1}, {"camera", camera_to_json(scene.camera, scene.settings, warnings)}};
  j["background"] = background_json(scene.background, texture_names);
  j["ambient_light"] = vec3(scene.ambient_light);
  Json textures = Json::object();
  for (std::size_t i = 0; i < scene.textures.size(); ++i)
    textures[texture_names[i]] =
        texture_json(scene.textures[i], i < files.texture_files.size() ? files.texture_files[i] : "");
  j["textures"] = textures;
  Json materials = Json::object();
  for (std::size_t i = 0; i < scene.materials.size(); ++i)
    materials[material_names[i]] =
        material_json(scene.materials[i], texture_names);
  j["materials"] = materials;
  Json lights = Json::array();
  for (const Light& l : scene.lights) lights.push_back(light_json(l));
  j["lights"] = lights;
  Json meshes = Json::object();
  for (std::size_t i = 0; i < scene.meshes.size(); ++i)
    meshes["mesh" + std::to_string(i)] = files.mesh_files.at(i).empty()
                                             ? inline_mesh_json(scene.meshes[i])
                                             : file_mesh_json(scene.meshes[i], files.mesh_files.at(i));
  j["meshes"] = meshes;
  Json shapes = Json::array();
  bool unassigned = false;
  for (const Shape& s : scene.shapes) {
    shapes.push_back(shape_json(s, material_names));
    unassigned = unassigned || s.material == invalid_id;
  }
  if (unassigned)
    warnings.push_back("shapes without a material are written without one: they read back with "
                       "the material \"default\"");
  j["shapes"] = shapes;
  j["render"] = render_json(scene.settings, warnings);
  return j;
}

} // namespace vkray
