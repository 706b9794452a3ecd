// view_pixel_info.cpp — see view_pixel_info.h.
#include "app/view_pixel_info.h"

#include <cmath>
#include <cstdio>

#include "cpu/camera.h"
#include "cpu/scene_intersect.h"
#include "cpu/surface.h"

namespace vkray::app {

namespace {

const char* shape_type_name(ShapeType type) {
  static constexpr const char* names[] = {"sphere", "box",  "quad",  "disk",
                                          "cylinder", "cone", "torus", "mesh", "plane"};
  return names[size_t(type)];
}

std::string format_vec(const float* v, int n) {
  std::string s = "(";
  char part[32];
  for (int i = 0; i < n; ++i) {
    std::snprintf(part, sizeof part, "%s%.6g", i > 0 ? ", " : "", v[i] + 0.0f); // no "-0"
    s += part;
  }
  return s + ")";
}

} // namespace

PixelInfo pixel_info(const Scene& source, const SceneBuffers& scene, const RenderConfig& config,
                     const Film& film, uint32_t x, uint32_t y) {
  PixelInfo info;
  info.x = x;
  info.y = y;
  if (x < film.width && y < film.height) {
    const glm::vec4& sum = film.sums[size_t(y) * film.width + x];
    info.samples = uint32_t(sum.w);
    if (sum.w > 0) info.radiance = glm::vec3(sum) / sum.w;
  }
  const CameraData& camera = scene.globals.camera;
  glm::vec2 film_point = (glm::vec2(x, y) + 0.5f) / glm::vec2(scene.width(), scene.height());
  cpu::Ray ray = cpu::camera_ray(camera, film_point, glm::vec2(0), camera.focus_distance,
                                 scene.globals.shutter_open);
  const bool mesh_bounds = config.settings.integrator == Integrator::bounds;
  cpu::TraversalOptions options{config.use_bvh, mesh_bounds};
  cpu::Hit hit;
  if (!cpu::intersect_scene(scene, options, ray, 0.0f, INFINITY, 0, true, hit)) return info;
  info.hit = true;
  info.instance = hit.instance;
  info.distance = hit.t * glm::length(ray.direction);
  const InstanceData& instance = scene.instances[hit.instance];
  info.shape = hit.instance < scene.instance_shapes.size() ? scene.instance_shapes[hit.instance] : 0;
  if (info.shape < source.shapes.size()) info.shape_type = shape_type_name(source.shapes[info.shape].type);
  if (instance.type == INSTANCE_MESH) {
    if (instance.index < source.meshes.size()) info.mesh = source.meshes[instance.index].name;
    if (instance.index < scene.meshes.size())
      info.triangle = hit.primitive - scene.meshes[instance.index].first_triangle;
  }
  cpu::SurfaceHit surface = cpu::surface_at(scene, mesh_bounds, ray, hit);
  cpu::face_forward(surface, ray.direction); // the side the camera sees
  info.material = surface.material;
  if (surface.material < source.materials.size()) info.material_name = source.materials[surface.material].name;
  info.position = surface.position;
  info.normal = surface.shading_normal;
  info.uv = surface.uv;
  return info;
}

std::string describe_pixel_info(const PixelInfo& i) {
  char text[160];
  std::snprintf(text, sizeof text, "pixel (%u, %u): ", i.x, i.y);
  std::string s = text;
  if (!i.hit) {
    s += "nothing (the background)";
  } else {
    std::snprintf(text, sizeof text, "instance %u, shape %u (%s", i.instance, i.shape, i.shape_type.c_str());
    s += text;
    if (!i.mesh.empty()) s += " \"" + i.mesh + "\"";
    if (i.triangle) s += ", triangle " + std::to_string(*i.triangle);
    std::snprintf(text, sizeof text, "), material %u \"%s\", distance %.6g, position ", i.material,
                  i.material_name.c_str(), i.distance);
    s += text;
    s += format_vec(&i.position.x, 3) + ", normal " + format_vec(&i.normal.x, 3) + ", uv " +
         format_vec(&i.uv.x, 2);
  }
  s += ", radiance " + format_vec(&i.radiance.x, 3) + " over " + std::to_string(i.samples) + " samples";
  return s;
}

} // namespace vkray::app
