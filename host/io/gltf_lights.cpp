// gltf_lights.cpp — see gltf_lights.h.
#include "io/gltf_lights.h"

#include <cmath>
#include <string>
#include <utility>

namespace vkray::gltf {

namespace {

glm::vec3 transform_point(const glm::dmat4& m, glm::dvec3 p) {
  return glm::vec3(m * glm::dvec4(p, 1.0));
}

/// A unit direction transformed by `m` (its linear part).
glm::vec3 transform_direction(const glm::dmat4& m, glm::dvec3 d) {
  return glm::vec3(glm::normalize(glm::dvec3(m * glm::dvec4(d, 0.0))));
}

} // namespace

NamedCamera convert_camera(const GltfFile& file, int index, const glm::dmat4& world) {
  const tinygltf::Camera& c = file.model.cameras[size_t(index)];
  const std::string where = "cameras[" + std::to_string(index) + "]";
  NamedCamera out;
  out.name = c.name;
  out.camera.position = transform_point(world, {0, 0, 0});
  out.camera.forward = transform_direction(world, {0, 0, -1});
  out.camera.up = transform_direction(world, {0, 1, 0});
  out.camera.model = CameraModel::fov;
  if (c.type == "perspective") {
    const double yfov = c.perspective.yfov;
    if (!(yfov > 0 && yfov < 3.14159265358979))
      file.fail(where + ".perspective.yfov",
                "must be in (0, pi) radians, got " + std::to_string(yfov));
    out.camera.fov_y_degrees = float(yfov * 180.0 / 3.14159265358979323846);
  } else if (c.type == "orthographic") {
    // the view volume's half-extents in camera space, times the node's scale
    // along its x and y: the film in world units
    const double xmag = c.orthographic.xmag, ymag = c.orthographic.ymag;
    for (auto [name, value] : {std::pair{"xmag", xmag}, std::pair{"ymag", ymag}})
      if (!(value != 0 && std::isfinite(value)))
        file.fail(where + ".orthographic." + name, "must be nonzero, got " + std::to_string(value));
    const float half_width = float(xmag * glm::length(glm::dvec3(world[0])));
    const float half_height = float(ymag * glm::length(glm::dvec3(world[1])));
    out.camera.model = CameraModel::orthographic;
    out.camera.window = {-half_width, half_width, -half_height, half_height};
  } else {
    out.unusable = "is " + c.type + ": vkray renders perspective and orthographic cameras";
  }
  return out;
}

int node_light(const GltfFile& file, const tinygltf::Node& node, const std::string& path) {
  auto it = node.extensions.find("KHR_lights_punctual");
  if (it == node.extensions.end()) return -1;
  const tinygltf::Value& light = it->second.Get("light");
  const std::string where = path + ".extensions.KHR_lights_punctual.light";
  if (!light.IsInt()) file.fail(where, "expected a light index");
  check_index(file, where, light.GetNumberAsInt(), file.model.lights.size(), "light");
  return light.GetNumberAsInt();
}

Light convert_light(const GltfFile& file, int index, const glm::dmat4& world,
                    const std::string& path) {
  const tinygltf::Light& g = file.model.lights[size_t(index)];
  const std::string where = "extensions.KHR_lights_punctual.lights[" + std::to_string(index) + "]";
  Light out;
  glm::vec3 colour(1);
  if (g.color.size() >= 3)
    colour = glm::vec3(float(g.color[0]), float(g.color[1]), float(g.color[2]));
  if (!(g.intensity >= 0)) file.fail(where + ".intensity", "must be >= 0");
  out.intensity = colour * float(g.intensity);
  out.position = transform_point(world, {0, 0, 0});
  out.direction = transform_direction(world, {0, 0, -1});
  out.attenuation = {0, 0, 1};
  if (g.type == "point") {
    out.type = LightType::point;
  } else if (g.type == "directional") {
    out.type = LightType::directional;
  } else if (g.type == "spot") {
    out.type = LightType::spot;
    const double inner = g.spot.innerConeAngle, outer = g.spot.outerConeAngle;
    if (!(inner >= 0 && inner < outer && outer <= 3.14159265358979 / 2))
      file.fail(where + ".spot", "expected 0 <= innerConeAngle < outerConeAngle <= pi / 2, got " +
                                     std::to_string(inner) + " and " + std::to_string(outer));
    out.cos_inner = float(std::cos(inner));
    out.cos_outer = float(std::cos(outer));
    out.spot_exponent = 2;
  } else {
    file.fail(where + ".type", "unknown light type '" + g.type +
                                   "' (expected point, spot or directional), placed by " + path);
  }
  return out;
}

} // namespace vkray::gltf
