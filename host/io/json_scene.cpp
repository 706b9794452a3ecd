// json_scene.cpp — the native JSON scene format v1 (docs/scene-format.md)
// read into a Scene, checking every field.
#include "io/json_scene.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <unordered_map>

#include "core/error.h"
#include "core/file.h"
#include "io/json_keyframes.h"
#include "io/json_reader.h"
#include "io/json_shapes.h"
#include "io/json_textures.h"
#include "shared/scene_layout.h"

namespace vkray {

namespace {

constexpr const char* format_name = "vkray-scene";
constexpr uint32_t format_version = 1;

std::string format_vec3(glm::vec3 v) {
  // Appends rather than "[" + ...: GCC 12 warns falsely (-Wrestrict) on that at -O2.
  std::string text = "[";
  for (int i = 0; i < 3; ++i)
    text.append(i ? ", " : "").append(format_number(v[i]));
  return text.append("]");
}

/// `v` (of length `length` > 0) scaled to unit length, unless it is unit
/// already within float rounding (a file written by `vkray convert`): then
/// `v` as it is, so that a unit vector reads back bit for bit.
glm::vec3 unit_length(glm::vec3 v, float length) {
  return std::abs(length - 1) <= 2 * std::numeric_limits<float>::epsilon() ? v : v / length;
}

// ---- Header -------------------------------------------------------------------

void read_header(const JsonReader& root) {
  root.expect_object();
  if (!root.has("format"))
    throw_input_error(root.filename(), "format",
                      "missing required field (a vkray scene starts with \"format\": \"" +
                          std::string(format_name) + "\", \"version\": 1)");
  JsonReader format = root.required("format");
  if (!format.json().is_string() || format.json().get<std::string>() != format_name)
    format.fail("expected \"" + std::string(format_name) + "\", got " +
                describe_json(format.json()));
  JsonReader version = root.required("version");
  uint32_t number = version.as_uint32();
  if (number != format_version)
    version.fail("unsupported version " + std::to_string(number) + " (this vkray reads version " +
                 std::to_string(format_version) + ")");
  root.expect_keys({"$schema", "format", "version", "camera", "background", "ambient_light",
                    "textures", "materials", "lights", "meshes", "shapes", "nodes", "render"});
  if (auto schema = root.optional("$schema")) schema->as_string();
}

// ---- Camera -------------------------------------------------------------------

/// An orthographic film [left, right, bottom, top]: finite, with left !=
/// right and bottom != top (left > right or bottom > top mirrors the image).
glm::vec4 read_window(const JsonReader& reader) {
  reader.expect_array_of(4, "numbers (left, right, bottom, top)");
  glm::vec4 w;
  for (int i = 0; i < 4; ++i) w[i] = reader.element(size_t(i)).as_float();
  auto text = [&] {
    std::string t = "[";
    for (int i = 0; i < 4; ++i) t.append(i ? ", " : "").append(format_number(w[i]));
    return t.append("]");
  };
  if (w.x == w.y || w.z == w.w)
    reader.fail("expected left != right and bottom != top, got " + text());
  if (!std::isfinite(w.y - w.x) || !std::isfinite(w.w - w.z))
    reader.fail("is too large to represent in single precision, got " + text());
  return w;
}

/// The camera's position, view direction and up.
void read_camera_pose(const JsonReader& reader, Camera& camera) {
  camera.position = reader.required("position").as_vec3();

  auto look_at = reader.optional("look_at");
  auto direction = reader.optional("direction");
  if (look_at && direction) reader.fail("give either look_at or direction, not both");
  if (!look_at && !direction) reader.fail("missing look_at or direction (give exactly one)");
  glm::vec3 forward = look_at ? look_at->as_vec3() - camera.position : direction->as_vec3();
  float length = glm::length(forward);
  const JsonReader& view = look_at ? *look_at : *direction;
  if (!(length > 0)) view.fail(look_at ? "must differ from camera.position" : "must be nonzero");
  if (!std::isfinite(length)) view.fail("is too far away to represent in single precision");
  camera.forward = unit_length(forward, length);

  auto up = reader.optional("up");
  if (up) {
    glm::vec3 value = up->as_vec3();
    float up_length = glm::length(value);
    if (!(up_length > 0) || !std::isfinite(up_length)) up->fail("must be nonzero");
    camera.up = unit_length(value, up_length);
  }
  if (glm::length(glm::cross(camera.up, camera.forward)) < 1e-5f)
    throw_input_error(reader.filename(), reader.member_path("up"),
                      std::string(up ? "must not be" : "the default [0, 1, 0] is") +
                          " parallel to the view direction " + format_vec3(camera.forward) +
                          (up ? "" : "; give an up vector"));
}

Camera read_camera(const JsonReader& reader, Scene& scene) {
  RenderSettings& settings = scene.settings;
  reader.expect_keys({"position", "look_at", "direction", "up", "projection", "fov",
                      "focal_length_mm", "sensor_width_mm", "sensor_fit", "window", "resolution",
                      "aperture_radius", "focus_distance", "keyframes"});
  Camera camera;
  if (auto keyframes = reader.optional("keyframes")) {
    for (std::string_view key : {"position", "look_at", "direction", "up"})
      if (reader.has(key))
        throw_input_error(reader.filename(), reader.member_path(key),
                          "not allowed with keyframes (each key gives the camera's position, "
                          "view and up)");
    read_camera_keyframes(*keyframes, scene, camera);
  } else {
    read_camera_pose(reader, camera);
  }

  bool orthographic = false;
  if (auto projection = reader.optional("projection"))
    orthographic = projection->as_enum({"perspective", "orthographic"}) == "orthographic";
  if (orthographic) {
    for (std::string_view key : {"fov", "focal_length_mm", "sensor_width_mm", "sensor_fit"})
      if (reader.has(key))
        throw_input_error(reader.filename(), reader.member_path(key),
                          "not allowed with an orthographic projection (its film is the window)");
    if (!reader.has("window"))
      throw_input_error(reader.filename(), reader.member_path("window"),
                        "missing required field (an orthographic camera's film, [left, right, "
                        "bottom, top] in world units)");
    camera.model = CameraModel::orthographic;
    camera.window = read_window(reader.required("window"));
  } else if (reader.has("window")) {
    throw_input_error(reader.filename(), reader.member_path("window"),
                      "only allowed together with \"projection\": \"orthographic\"");
  }

  auto fov = reader.optional("fov");
  auto focal_length = reader.optional("focal_length_mm");
  if (fov && focal_length) reader.fail("give either fov or focal_length_mm, not both");
  if (fov) {
    camera.model = CameraModel::fov;
    camera.fov_y_degrees = fov->as_float();
    if (!(camera.fov_y_degrees > 0 && camera.fov_y_degrees < 180))
      fov->fail("must be in (0, 180) degrees, got " + format_number(camera.fov_y_degrees));
  }
  if (focal_length) {
    camera.model = CameraModel::focal_length;
    camera.focal_length_mm = positive_float(*focal_length);
    if (auto sensor_width = reader.optional("sensor_width_mm"))
      camera.sensor_width_mm = positive_float(*sensor_width);
    if (auto fit = reader.optional("sensor_fit")) {
      std::string name = fit->as_enum({"auto", "horizontal", "vertical"});
      camera.sensor_fit = name == "auto"         ? SensorFit::automatic
                          : name == "horizontal" ? SensorFit::horizontal
                                                 : SensorFit::vertical;
    }
  } else {
    for (std::string_view key : {"sensor_width_mm", "sensor_fit"})
      if (reader.has(key))
        throw_input_error(reader.filename(), reader.member_path(key),
                          "only allowed together with focal_length_mm");
  }

  if (auto aperture = reader.optional("aperture_radius")) {
    camera.aperture_radius = aperture->as_float();
    if (!(camera.aperture_radius >= 0) || !std::isfinite(camera.aperture_radius))
      aperture->fail("must be >= 0 (0 is a pinhole), got " + format_number(camera.aperture_radius));
  }
  if (auto focus = reader.optional("focus_distance")) camera.focus_distance = positive_float(*focus);

  if (auto resolution = reader.optional("resolution")) {
    resolution->expect_array_of(2, "integers (width, height)");
    settings.width = resolution->element(0).as_uint32(1);
    settings.height = resolution->element(1).as_uint32(1);
  }
  return camera;
}

// ---- Background, materials, lights ---------------------------------------------

Background read_background(const JsonReader& reader, const std::vector<Texture>& textures) {
  Background background;
  if (reader.json().is_array()) {
    background.color = reader.as_color();
    return background;
  }
  if (!reader.json().is_object())
    reader.fail("expected an array of 3 numbers or an object, got " + describe_json(reader.json()));
  std::string type = reader.required("type").as_enum({"constant", "gradient", "image"});
  if (type == "image") return read_image_background(reader, textures);
  if (type == "constant") {
    reader.expect_keys({"type", "color"});
    background.type = BackgroundType::constant;
    background.color = reader.required("color").as_color();
  } else {
    reader.expect_keys({"type", "top", "bottom"});
    background.type = BackgroundType::gradient;
    background.top = reader.required("top").as_color();
    background.bottom = reader.required("bottom").as_color();
  }
  return background;
}

Material read_material(const std::string& name, const JsonReader& reader,
                       const std::vector<Texture>& textures) {
  if (name.empty()) reader.fail("a material name must not be empty");
  reader.expect_keys({"type", "ambient", "diffuse", "specular", "shininess", "reflectivity",
                      "transparency", "ior", "absorption", "fresnel", "eta", "k", "glossiness",
                      "roughness", "diffuse_texture", "specular_texture", "emission_texture",
                      "normal_map", "bump_map", "bump_scale", "emission", "bsdf", "metallic",
                      "sigma", "alpha_mode", "alpha", "alpha_cutoff"});
  Material material;
  material.name = name;
  if (auto type = reader.optional("type")) {
    std::string t = type->as_enum({"phong", "dielectric", "conductor"});
    material.type = t == "dielectric"  ? MaterialType::dielectric
                    : t == "conductor" ? MaterialType::conductor
                                       : MaterialType::phong;
  }
  material.reflectivity = reader.optional_color("reflectivity", material.reflectivity);
  material.transparency = reader.optional_color("transparency", material.transparency);
  if (auto ior = reader.optional("ior")) material.ior = positive_float(*ior);
  material.absorption = reader.optional_color("absorption", material.absorption);
  if (auto fresnel = reader.optional("fresnel"))
    material.fresnel =
        fresnel->as_enum({"exact", "schlick"}) == "schlick" ? FresnelMode::schlick : FresnelMode::exact;
  material.eta = reader.optional_color("eta", material.eta);
  material.k = reader.optional_color("k", material.k);
  material.ambient = reader.optional_color("ambient", material.ambient);
  material.diffuse = reader.optional_color("diffuse", material.diffuse);
  material.specular = reader.optional_color("specular", material.specular);
  if (auto shininess = reader.optional("shininess")) {
    // 0 is allowed (CS488 scripts use it): a flat highlight, (n·h)^0 = 1 where n·h > 0
    material.shininess = shininess->as_float();
    if (!(material.shininess >= 0)) shininess->fail("must be >= 0, got " + format_number(material.shininess));
  }
  // "roughness" r is the path tracer's microfacet roughness and, unless
  // "glossiness" is given too, the Whitted lobe's Phong exponent 2 / r^2 - 2
  // (Walter et al. 2007's Beckmann correspondence), r = 0 a mirror
  if (auto roughness = reader.optional("roughness")) {
    float r = roughness->as_float();
    if (!(r >= 0 && r <= 1)) roughness->fail("must be in [0, 1], got " + format_number(r));
    material.glossiness = glossiness_of_roughness(r);
    material.roughness = r;
  }
  if (auto glossiness = reader.optional("glossiness")) {
    material.glossiness = glossiness->as_float();
    if (!(material.glossiness >= 0) || !std::isfinite(material.glossiness))
      glossiness->fail("must be a Phong exponent >= 0 (0 is a mirror), got " +
                       format_number(material.glossiness));
  }
  if (auto bsdf = reader.optional("bsdf")) {
    std::string model_name = bsdf->as_enum({"lambert", "glossy", "phong", "blinn_phong", "conductor",
                                            "dielectric", "rough_dielectric", "metallic_roughness"});
    static const std::pair<const char*, PathBsdf> models[] = {
        {"lambert", PathBsdf::lambert},       {"glossy", PathBsdf::glossy},
        {"phong", PathBsdf::phong},           {"blinn_phong", PathBsdf::blinn_phong},
        {"conductor", PathBsdf::conductor},   {"dielectric", PathBsdf::dielectric},
        {"rough_dielectric", PathBsdf::rough_dielectric},
        {"metallic_roughness", PathBsdf::metallic_roughness}};
    for (const auto& [n, model] : models)
      if (model_name == n) material.bsdf = model;
  }
  for (auto [key, field] : {std::pair{"metallic", &material.metallic}, std::pair{"sigma", &material.sigma}})
    if (auto value = reader.optional(key)) {
      *field = value->as_float();
      if (!(*field >= 0 && *field <= 1)) value->fail("must be in [0, 1], got " + format_number(*field));
    }
  // coverage, as glTF's alphaMode: "mask" cuts holes where alpha < alpha_cutoff
  if (auto mode = reader.optional("alpha_mode")) {
    std::string m = mode->as_enum({"opaque", "mask", "blend"});
    material.alpha_mode = m == "mask"    ? AlphaMode::mask
                          : m == "blend" ? AlphaMode::blend
                                         : AlphaMode::opaque;
  }
  for (auto [key, field] : {std::pair{"alpha", &material.alpha},
                            std::pair{"alpha_cutoff", &material.alpha_cutoff}})
    if (auto value = reader.optional(key)) {
      *field = value->as_float();
      if (!(*field >= 0 && *field <= 1)) value->fail("must be in [0, 1], got " + format_number(*field));
    }
  read_material_textures(reader, textures, material);
  return material;
}

/// A unit vector, or an error naming its path.
glm::vec3 unit_vector(const JsonReader& reader) {
  glm::vec3 v = reader.as_vec3();
  float length = glm::length(v);
  if (!(length > 0) || !std::isfinite(length)) reader.fail("must be a nonzero vector");
  return unit_length(v, length);
}

/// An angle in degrees within [min, max] (min excluded when `open_min`).
float angle_degrees(const JsonReader& reader, float min, float max, bool open_min) {
  float a = reader.as_float();
  if (!((open_min ? a > min : a >= min) && a <= max))
    reader.fail("must be in " + std::string(open_min ? "(" : "[") + format_number(min) + ", " +
                format_number(max) + "] degrees, got " + format_number(a));
  return a;
}

/// A spot light's keys after its position: the axis (direction or look_at),
/// intensity, the cone's half-angles (0 <= inner <= outer <= 90, outer > 0)
/// and the falloff exponent (>= 0).
void read_spot_light(const JsonReader& reader, Light& light) {
  reader.expect_keys({"type", "position", "direction", "look_at", "intensity", "attenuation",
                      "inner_angle", "outer_angle", "falloff_exponent"});
  light.type = LightType::spot;
  light.intensity = reader.required("intensity").as_color();
  auto look_at = reader.optional("look_at");
  auto direction = reader.optional("direction");
  if (look_at && direction) reader.fail("give either look_at or direction, not both");
  if (!look_at && !direction) reader.fail("missing look_at or direction (give exactly one)");
  if (direction) {
    light.direction = unit_vector(*direction);
  } else {
    glm::vec3 axis = look_at->as_vec3() - light.position;
    float length = glm::length(axis);
    if (!(length > 0)) look_at->fail("must differ from position");
    if (!std::isfinite(length)) look_at->fail("is too far away to represent in single precision");
    light.direction = axis / length;
  }
  float outer = 45, inner = 22.5f;
  if (auto o = reader.optional("outer_angle")) outer = angle_degrees(*o, 0, 90, true);
  if (auto i = reader.optional("inner_angle")) {
    inner = angle_degrees(*i, 0, 90, false);
    if (inner > outer)
      i->fail("must not be more than outer_angle (" + format_number(outer) + " degrees), got " +
              format_number(inner));
  } else {
    inner = std::min(inner, outer);
  }
  light.cos_inner = std::cos(glm::radians(inner));
  light.cos_outer = std::cos(glm::radians(outer));
  if (auto e = reader.optional("falloff_exponent")) {
    light.spot_exponent = e->as_float();
    if (!(light.spot_exponent >= 0)) e->fail("must be >= 0, got " + format_number(light.spot_exponent));
  }
}

Light read_light(const JsonReader& reader) {
  reader.expect_object();
  std::string type = reader.required("type").as_enum(
      {"point", "sphere", "spot", "directional", "square", "rectangle", "disk"});
  Light light;
  if (type == "directional") {
    // at infinity: no position and no attenuation
    reader.expect_keys({"type", "direction", "irradiance"});
    light.type = LightType::directional;
    light.direction = unit_vector(reader.required("direction"));
    light.intensity = reader.required("irradiance").as_color();
    return light;
  }
  light.position = reader.required("position").as_vec3();
  if (type == "spot") {
    read_spot_light(reader, light);
  } else if (type == "point" || type == "sphere") {
    reader.expect_keys({"type", "position", "intensity", "attenuation", "radius"});
    if (type == "point" && reader.has("radius"))
      throw_input_error(reader.filename(), reader.member_path("radius"),
                        "a point light has no radius (use \"type\": \"sphere\")");
    light.type = type == "point" ? LightType::point : LightType::sphere;
    light.intensity = reader.required("intensity").as_color();
    if (type == "sphere") light.radius = positive_float(reader.required("radius"));
  } else {
    // area lights: a radiance over a square, a rectangle or a disk
    light.intensity = reader.required("radiance").as_color();
    if (type == "rectangle") {
      reader.expect_keys({"type", "position", "radiance", "attenuation", "edge_u", "edge_v"});
      light.type = LightType::quad;
      light.edge_u = reader.required("edge_u").as_vec3();
      light.edge_v = reader.required("edge_v").as_vec3();
      if (!(glm::length(glm::cross(light.edge_u, light.edge_v)) > 0))
        reader.fail("edge_u and edge_v must span a rectangle (nonzero and not parallel)");
    } else {
      reader.expect_keys({"type", "position", "radiance", "attenuation", "normal",
                          type == "square" ? "size" : "radius"});
      light.normal = unit_vector(reader.required("normal"));
      if (type == "disk") {
        light.type = LightType::disk;
        light.radius = positive_float(reader.required("radius"));
      } else {
        // a square of side `size` facing `normal`, edges along a frame of it
        light.type = LightType::quad;
        float size = positive_float(reader.required("size"));
        glm::vec3 n = light.normal;
        glm::vec3 t = glm::normalize(std::fabs(n.y) > 0.9f ? glm::cross(n, glm::vec3(1, 0, 0))
                                                           : glm::cross(n, glm::vec3(0, 1, 0)));
        light.edge_u = size * t;
        light.edge_v = size * glm::cross(t, n);
      }
    }
  }
  if (auto attenuation = reader.optional("attenuation")) {
    light.attenuation = attenuation->as_color();
    if (light.attenuation == glm::vec3(0))
      attenuation->fail("must not be all zero (the light would be infinitely bright)");
  }
  return light;
}

// ---- Render settings ------------------------------------------------------------

/// render.tonemap: the operator, exposure in stops, Reinhard's key, burn
/// percentage and δ, and a gamma (absent: the sRGB transfer function).
void read_tone_map(const JsonReader& reader, ToneMapSettings& tone) {
  reader.expect_keys({"operator", "exposure", "key", "burn", "delta", "gamma"});
  std::string name = "clamp";
  if (auto op = reader.optional("operator")) {
    name = op->as_enum({"clamp", "reinhard", "aces"});
    tone.op = name == "reinhard" ? ToneMapOperator::reinhard
              : name == "aces"   ? ToneMapOperator::aces
                                 : ToneMapOperator::clamp;
  }
  for (const char* key : {"key", "burn", "delta"})
    if (tone.op != ToneMapOperator::reinhard && reader.has(key))
      reader.optional(key)->fail("applies to operator \"reinhard\" only, not \"" + name + "\"");
  tone.exposure_stops = reader.optional_float("exposure", tone.exposure_stops);
  if (auto key = reader.optional("key")) tone.key = positive_float(*key);
  if (auto burn = reader.optional("burn")) {
    tone.burn_percent = burn->as_float();
    if (!(tone.burn_percent >= 0 && tone.burn_percent <= 100))
      burn->fail("must be in [0, 100], got " + format_number(tone.burn_percent));
  }
  if (auto delta = reader.optional("delta")) tone.delta = positive_float(*delta);
  if (auto gamma = reader.optional("gamma")) {
    tone.encoding = DisplayEncoding::gamma;
    tone.gamma = positive_float(*gamma);
  }
}

void read_render(const JsonReader& reader, RenderSettings& settings) {
  reader.expect_keys({"width", "height", "spp", "max_depth", "integrator", "seed",
                      "shadow_epsilon", "aa", "filter", "filter_radius", "gaussian_sigma",
                      "soft_shadows", "glossy_samples", "shutter", "motion_blur", "rr_depth",
                      "clamp", "aovs", "tonemap", "nee", "mis", "rr", "fps", "shade_exits"});
  if (auto fps = reader.optional("fps")) settings.fps = positive_float(*fps);
  if (auto tone = reader.optional("tonemap")) {
    tone->expect_object();
    read_tone_map(*tone, settings.tone_map);
  }
  settings.rr_depth = reader.optional_uint32("rr_depth", settings.rr_depth, 1, MAX_RAY_DEPTH);
  if (auto clamp = reader.optional("clamp")) settings.clamp = positive_float(*clamp);
  settings.width = reader.optional_uint32("width", settings.width, 1);
  settings.height = reader.optional_uint32("height", settings.height, 1);
  settings.spp = reader.optional_uint32("spp", settings.spp, 1);
  settings.max_depth = reader.optional_uint32("max_depth", settings.max_depth, 1, MAX_RAY_DEPTH);
  settings.seed = reader.optional_uint32("seed", settings.seed);
  if (auto integrator = reader.optional("integrator")) {
    std::string name = integrator->as_string();
    auto value = integrator_from_name(name);
    if (!value)
      integrator->fail("unknown integrator \"" + name +
                       "\" (expected one of: whitted, path, normals, heatmap, bounds)");
    settings.integrator = *value;
  }
  if (auto aa = reader.optional("aa")) {
    std::string name = aa->as_enum({"jitter", "grid", "none"});
    settings.aa = name == "grid" ? AaMode::grid : name == "none" ? AaMode::none : AaMode::jitter;
  }
  if (auto filter = reader.optional("filter")) {
    std::string name = filter->as_enum({"box", "tent", "gaussian"});
    settings.filter = name == "tent"       ? PixelFilter::tent
                      : name == "gaussian" ? PixelFilter::gaussian
                                           : PixelFilter::box;
  }
  if (auto radius = reader.optional("filter_radius")) settings.filter_radius = positive_float(*radius);
  if (auto sigma = reader.optional("gaussian_sigma")) settings.gaussian_sigma = positive_float(*sigma);
  settings.light_samples =
      reader.optional_uint32("soft_shadows", settings.light_samples, 0, MAX_LIGHT_SAMPLES);
  settings.glossy_samples =
      reader.optional_uint32("glossy_samples", settings.glossy_samples, 0, MAX_GLOSSY_SAMPLES);
  if (auto shutter = reader.optional("shutter")) {
    shutter->expect_array_of(2, "numbers (open, close)");
    settings.shutter_open = shutter->element(0).as_float();
    settings.shutter_close = shutter->element(1).as_float();
    if (!(settings.shutter_close >= settings.shutter_open))
      shutter->fail("close must not be before open, got [" + format_number(settings.shutter_open) +
                    ", " + format_number(settings.shutter_close) + "]");
  }
  if (auto motion = reader.optional("motion_blur")) settings.motion_blur = motion->as_bool();
  if (auto exits = reader.optional("shade_exits")) settings.shade_exits = exits->as_bool();
  // the path tracer's estimators; vkray render --nee/--no-nee, --mis/--no-mis, --rr/--no-rr override
  if (auto nee = reader.optional("nee")) settings.nee = nee->as_bool();
  if (auto mis = reader.optional("mis")) settings.mis = mis->as_bool();
  if (auto rr = reader.optional("rr")) settings.rr = rr->as_bool();
  if (auto aovs = reader.optional("aovs")) {
    aovs->expect_array();
    settings.aovs.clear();
    for (size_t i = 0; i < aovs->size(); ++i) {
      JsonReader element = aovs->element(i);
      Aov aov = *aov_from_name(element.as_enum({"albedo", "normal", "depth"}));
      if (std::find(settings.aovs.begin(), settings.aovs.end(), aov) != settings.aovs.end())
        element.fail(std::string("\"") + aov_name(aov) + "\" is listed twice");
      settings.aovs.push_back(aov);
    }
  }
  if (auto epsilon = reader.optional("shadow_epsilon")) {
    settings.shadow_epsilon = epsilon->as_float();
    if (settings.shadow_epsilon < 0)
      epsilon->fail("must be >= 0, got " + format_number(settings.shadow_epsilon));
  }
}

} // namespace

Scene parse_json_scene(std::string_view text, const std::string& filename) {
  Json document = parse_json_document(text, filename);
  JsonReader root(document, filename);
  read_header(root);

  Scene scene;
  scene.camera = read_camera(root.required("camera"), scene);
  const std::filesystem::path base_dir = std::filesystem::path(filename).parent_path();
  JsonTextures textures = read_textures(root, base_dir, scene);
  if (auto background = root.optional("background"))
    scene.background = read_background(*background, scene.textures);
  scene.ambient_light = root.optional_color("ambient_light", scene.ambient_light);
  if (auto materials = root.optional("materials"))
    for (const auto& [name, material] : materials->members())
      scene.materials.push_back(read_material(name, material, scene.textures));
  default_linear_maps(textures, scene);
  if (auto lights = root.optional("lights")) {
    lights->expect_array();
    for (std::size_t i = 0; i < lights->size(); ++i)
      scene.lights.push_back(read_light(lights->element(i)));
  }
  read_geometry(root, base_dir, scene);
  if (auto render = root.optional("render")) read_render(*render, scene.settings);
  return scene;
}

Scene load_json_scene(const std::filesystem::path& path) {
  const std::string filename = path.string();
  return parse_json_scene(read_input_file(path, filename), filename);
}

} // namespace vkray
