// scene_compare.h — two Scene models compared field by field, for the
// round-trip tests of the JSON writer (json_writer_test.cpp).
//
// Floats must be equal bit for bit, except the spot light's direction and
// cone cosines (written as angles in degrees), which may differ by rounding
// (1e-6). Not compared: Mesh::name (a label for messages; a
// converted mesh is named after its PLY file) and the spelling of image
// texture paths (compared as canonical paths). Material and texture names
// are compared with the names the writer gives them (unique_names()).
#pragma once

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "io/json_writer.h"
#include "scene/scene.h"

namespace vkray::test {

class SceneComparer {
public:
  /// The differences found, one line each: "shapes[3].radius: 1 != 1.5".
  std::vector<std::string> differences;

  void compare(const Scene& a, const Scene& b) {
    camera(a.camera, b.camera);
    background(a.background, b.background);
    exact("ambient_light", a.ambient_light, b.ambient_light);
    if (count("materials", a.materials.size(), b.materials.size())) {
      std::vector<std::string> names;
      for (const Material& m : a.materials) names.push_back(m.name);
      names = unique_names(names, "material");
      for (std::size_t i = 0; i < a.materials.size(); ++i)
        material("materials[" + std::to_string(i) + "]", a.materials[i], names[i], b.materials[i]);
    }
    if (count("lights", a.lights.size(), b.lights.size()))
      for (std::size_t i = 0; i < a.lights.size(); ++i)
        light("lights[" + std::to_string(i) + "]", a.lights[i], b.lights[i]);
    if (count("textures", a.textures.size(), b.textures.size())) {
      std::vector<std::string> names;
      for (const Texture& t : a.textures) names.push_back(t.name);
      names = unique_names(names, "texture");
      for (std::size_t i = 0; i < a.textures.size(); ++i)
        texture("textures[" + std::to_string(i) + "]", a.textures[i], names[i], b.textures[i]);
    }
    if (count("shapes", a.shapes.size(), b.shapes.size()))
      for (std::size_t i = 0; i < a.shapes.size(); ++i)
        shape("shapes[" + std::to_string(i) + "]", a.shapes[i], b.shapes[i]);
    if (count("meshes", a.meshes.size(), b.meshes.size()))
      for (std::size_t i = 0; i < a.meshes.size(); ++i)
        mesh("meshes[" + std::to_string(i) + "]", a.meshes[i], b.meshes[i]);
    settings(a.settings, b.settings);
  }

private:
  template <typename T> static std::string text(const T& v) {
    std::ostringstream out;
    out.precision(9);
    if constexpr (std::is_same_v<T, glm::vec3>) out << "[" << v.x << ", " << v.y << ", " << v.z << "]";
    else if constexpr (std::is_same_v<T, glm::vec4>)
      out << "[" << v.x << ", " << v.y << ", " << v.z << ", " << v.w << "]";
    else if constexpr (std::is_same_v<T, glm::vec2>) out << "[" << v.x << ", " << v.y << "]";
    else if constexpr (std::is_same_v<T, glm::vec4>)
      out << "[" << v.x << ", " << v.y << ", " << v.z << ", " << v.w << "]";
    else if constexpr (std::is_enum_v<T>) out << int(v);
    else out << v;
    return out.str();
  }
  template <typename T> void exact(const std::string& path, const T& a, const T& b) {
    if (!(a == b)) differences.push_back(path + ": " + text(a) + " != " + text(b));
  }
  void near(const std::string& path, glm::vec3 a, glm::vec3 b) {
    for (int i = 0; i < 3; ++i)
      if (!(std::abs(a[i] - b[i]) <= 1e-6f)) {
        differences.push_back(path + ": " + text(a) + " != " + text(b) + " (beyond 1e-6)");
        return;
      }
  }
  void near(const std::string& path, float a, float b) { near(path, glm::vec3(a), glm::vec3(b)); }
  void matrix(const std::string& path, const glm::mat4& a, const glm::mat4& b) {
    for (int c = 0; c < 4; ++c) exact(path + "[column " + std::to_string(c) + "]", glm::vec4(a[c]) == glm::vec4(b[c]), true);
  }
  bool count(const std::string& path, std::size_t a, std::size_t b) {
    exact(path + ".size()", a, b);
    return a == b;
  }

  void camera(const Camera& a, const Camera& b) {
    exact("camera.position", a.position, b.position);
    exact("camera.forward", a.forward, b.forward);
    exact("camera.up", a.up, b.up);
    exact("camera.model", a.model, b.model);
    if (a.model == CameraModel::fov) {
      exact("camera.fov_y_degrees", a.fov_y_degrees, b.fov_y_degrees);
    } else if (a.model == CameraModel::orthographic) {
      exact("camera.window", a.window, b.window);
    } else {
      exact("camera.focal_length_mm", a.focal_length_mm, b.focal_length_mm);
      exact("camera.sensor_width_mm", a.sensor_width_mm, b.sensor_width_mm);
      exact("camera.sensor_fit", a.sensor_fit, b.sensor_fit);
    }
    exact("camera.aperture_radius", a.aperture_radius, b.aperture_radius);
    exact("camera.focus_distance set", a.focus_distance.has_value(), b.focus_distance.has_value());
    if (a.focus_distance && b.focus_distance)
      exact("camera.focus_distance", *a.focus_distance, *b.focus_distance);
  }

  void background(const Background& a, const Background& b) {
    exact("background.type", a.type, b.type);
    if (a.type == BackgroundType::constant) exact("background.color", a.color, b.color);
    if (a.type == BackgroundType::gradient) {
      exact("background.top", a.top, b.top);
      exact("background.bottom", a.bottom, b.bottom);
    }
    if (a.type == BackgroundType::image) {
      exact("background.texture", a.texture, b.texture);
      exact("background.mapping", a.mapping, b.mapping);
      exact("background.color", a.color, b.color);
    }
  }

  void material(const std::string& p, const Material& a, const std::string& name, const Material& b) {
    exact(p + ".name", name, b.name);
    exact(p + ".type", a.type, b.type);
    exact(p + ".ambient", a.ambient, b.ambient);
    exact(p + ".diffuse", a.diffuse, b.diffuse);
    exact(p + ".specular", a.specular, b.specular);
    exact(p + ".shininess", a.shininess, b.shininess);
    exact(p + ".reflectivity", a.reflectivity, b.reflectivity);
    exact(p + ".transparency", a.transparency, b.transparency);
    exact(p + ".ior", a.ior, b.ior);
    exact(p + ".absorption", a.absorption, b.absorption);
    exact(p + ".fresnel", a.fresnel, b.fresnel);
    exact(p + ".eta", a.eta, b.eta);
    exact(p + ".k", a.k, b.k);
    exact(p + ".glossiness", a.glossiness, b.glossiness);
    exact(p + ".emission", a.emission, b.emission);
    exact(p + ".diffuse_texture", a.diffuse_texture, b.diffuse_texture);
    exact(p + ".specular_texture", a.specular_texture, b.specular_texture);
    exact(p + ".emission_texture", a.emission_texture, b.emission_texture);
    exact(p + ".normal_texture", a.normal_texture, b.normal_texture);
    exact(p + ".bump_texture", a.bump_texture, b.bump_texture);
    exact(p + ".bump_scale", a.bump_scale, b.bump_scale);
    exact(p + ".bsdf", a.bsdf, b.bsdf);
    exact(p + ".roughness", a.roughness, b.roughness);
    exact(p + ".metallic", a.metallic, b.metallic);
    exact(p + ".sigma", a.sigma, b.sigma);
    exact(p + ".alpha_mode", a.alpha_mode, b.alpha_mode);
    exact(p + ".alpha", a.alpha, b.alpha);
    exact(p + ".alpha_cutoff", a.alpha_cutoff, b.alpha_cutoff);
  }

  void light(const std::string& p, const Light& a, const Light& b) {
    exact(p + ".type", a.type, b.type);
    exact(p + ".intensity", a.intensity, b.intensity);
    if (a.type != LightType::directional) {
      exact(p + ".position", a.position, b.position);
      exact(p + ".attenuation", a.attenuation, b.attenuation);
    }
    if (a.type == LightType::sphere || a.type == LightType::disk) exact(p + ".radius", a.radius, b.radius);
    if (a.type == LightType::quad) {
      exact(p + ".edge_u", a.edge_u, b.edge_u);
      exact(p + ".edge_v", a.edge_v, b.edge_v);
    }
    if (a.type == LightType::disk) exact(p + ".normal", a.normal, b.normal);
    if (a.type == LightType::spot || a.type == LightType::directional)
      near(p + ".direction", a.direction, b.direction);
    if (a.type == LightType::spot) {
      near(p + ".cos_inner", a.cos_inner, b.cos_inner);
      near(p + ".cos_outer", a.cos_outer, b.cos_outer);
      exact(p + ".spot_exponent", a.spot_exponent, b.spot_exponent);
    }
  }

  void texture(const std::string& p, const Texture& a, const std::string& name, const Texture& b) {
    exact(p + ".name", name, b.name);
    exact(p + ".type", a.type, b.type);
    if (a.type == TextureType::image) {
      std::error_code ec;
      exact(p + ".file", std::filesystem::weakly_canonical(a.file, ec).string(),
            std::filesystem::weakly_canonical(b.file, ec).string());
      exact(p + ".wrap", a.wrap, b.wrap);
      exact(p + ".filter", a.filter, b.filter);
      exact(p + ".srgb", a.srgb, b.srgb);
      return;
    }
    exact(p + ".scale", a.scale, b.scale);
    exact(p + ".color_a", a.color_a, b.color_a);
    exact(p + ".color_b", a.color_b, b.color_b);
    exact(p + ".space", a.space, b.space);
    if (a.type == TextureType::noise) {
      exact(p + ".noise", a.noise, b.noise);
      exact(p + ".octaves", a.octaves, b.octaves);
      exact(p + ".vein_strength", a.vein_strength, b.vein_strength);
    }
  }

  void shape(const std::string& p, const Shape& a, const Shape& b) {
    exact(p + ".type", a.type, b.type);
    exact(p + ".material", a.material, b.material);
    matrix(p + ".transform", a.transform, b.transform);
    exact(p + ".transform_end set", a.transform_end.has_value(), b.transform_end.has_value());
    if (a.transform_end && b.transform_end) matrix(p + ".transform_end", *a.transform_end, *b.transform_end);
    exact(p + ".velocity", a.velocity, b.velocity);
    switch (a.type) {
    case ShapeType::sphere:
      exact(p + ".center", a.center, b.center);
      exact(p + ".radius", a.radius, b.radius);
      break;
    case ShapeType::box:
      exact(p + ".min", a.min, b.min);
      exact(p + ".max", a.max, b.max);
      break;
    case ShapeType::quad:
      exact(p + ".corner", a.corner, b.corner);
      exact(p + ".edge_u", a.edge_u, b.edge_u);
      exact(p + ".edge_v", a.edge_v, b.edge_v);
      break;
    case ShapeType::disk:
      exact(p + ".radius", a.radius, b.radius);
      exact(p + ".inner_radius", a.inner_radius, b.inner_radius);
      break;
    case ShapeType::cylinder:
    case ShapeType::cone:
      exact(p + ".radius", a.radius, b.radius);
      exact(p + ".height", a.height, b.height);
      if (a.type == ShapeType::cone) exact(p + ".top_radius", a.top_radius, b.top_radius);
      exact(p + ".capped", a.capped, b.capped);
      break;
    case ShapeType::torus:
      exact(p + ".major_radius", a.major_radius, b.major_radius);
      exact(p + ".minor_radius", a.minor_radius, b.minor_radius);
      break;
    case ShapeType::mesh: exact(p + ".mesh", a.mesh, b.mesh); break;
    case ShapeType::plane:
      exact(p + ".point", a.point, b.point);
      exact(p + ".normal", a.normal, b.normal);
      break;
    }
  }

  void mesh(const std::string& p, const Mesh& a, const Mesh& b) {
    auto each = [&](const char* field, const auto& x, const auto& y) {
      if (!count(p + "." + field, x.size(), y.size())) return;
      for (std::size_t i = 0; i < x.size(); ++i)
        if (!(x[i] == y[i])) {
          exact(p + "." + field + "[" + std::to_string(i) + "] (the first of them)", x[i], y[i]);
          return;
        }
    };
    each("positions", a.positions, b.positions);
    each("normals", a.normals, b.normals);
    each("uvs", a.uvs, b.uvs);
    each("colors", a.colors, b.colors);
    if (count(p + ".triangles", a.triangles.size(), b.triangles.size()))
      for (std::size_t i = 0; i < a.triangles.size(); ++i)
        if (a.triangles[i] != b.triangles[i]) {
          differences.push_back(p + ".triangles[" + std::to_string(i) + "] differs (the first of them)");
          break;
        }
  }

  void settings(const RenderSettings& a, const RenderSettings& b) {
    const std::string p = "settings";
    exact(p + ".width", a.width, b.width);
    exact(p + ".height", a.height, b.height);
    exact(p + ".spp", a.spp, b.spp);
    exact(p + ".max_depth", a.max_depth, b.max_depth);
    exact(p + ".integrator", a.integrator, b.integrator);
    exact(p + ".seed", a.seed, b.seed);
    exact(p + ".shadow_epsilon", a.shadow_epsilon, b.shadow_epsilon);
    exact(p + ".aa", a.aa, b.aa);
    exact(p + ".filter", a.filter, b.filter);
    exact(p + ".filter_radius set", a.filter_radius.has_value(), b.filter_radius.has_value());
    if (a.filter_radius && b.filter_radius) exact(p + ".filter_radius", *a.filter_radius, *b.filter_radius);
    exact(p + ".gaussian_sigma", a.gaussian_sigma, b.gaussian_sigma);
    exact(p + ".light_samples", a.light_samples, b.light_samples);
    exact(p + ".glossy_samples", a.glossy_samples, b.glossy_samples);
    exact(p + ".depth_of_field", a.depth_of_field, b.depth_of_field);
    exact(p + ".shutter_open", a.shutter_open, b.shutter_open);
    exact(p + ".shutter_close", a.shutter_close, b.shutter_close);
    exact(p + ".motion_blur", a.motion_blur, b.motion_blur);
    exact(p + ".shade_exits", a.shade_exits, b.shade_exits);
    exact(p + ".fps", a.fps, b.fps);
    exact(p + ".textures", a.textures, b.textures);
    exact(p + ".rr_depth", a.rr_depth, b.rr_depth);
    exact(p + ".clamp", a.clamp, b.clamp);
    exact(p + ".nee", a.nee, b.nee);
    exact(p + ".mis", a.mis, b.mis);
    exact(p + ".rr", a.rr, b.rr);
    exact(p + ".aovs.size()", a.aovs.size(), b.aovs.size());
    for (std::size_t i = 0; i < std::min(a.aovs.size(), b.aovs.size()); ++i)
      exact(p + ".aovs[" + std::to_string(i) + "]", a.aovs[i], b.aovs[i]);
    exact(p + ".tone_map.op", a.tone_map.op, b.tone_map.op);
    exact(p + ".tone_map.exposure_stops", a.tone_map.exposure_stops, b.tone_map.exposure_stops);
    exact(p + ".tone_map.key", a.tone_map.key, b.tone_map.key);
    exact(p + ".tone_map.burn_percent", a.tone_map.burn_percent, b.tone_map.burn_percent);
    exact(p + ".tone_map.encoding", a.tone_map.encoding, b.tone_map.encoding);
    exact(p + ".tone_map.gamma", a.tone_map.gamma, b.tone_map.gamma);
  }
};

} // namespace vkray::test
