// scene_buffers.cpp — Scene -> SceneBuffers.
#include "render/scene_buffers.h"

#include <cmath>

#include <glm/gtc/constants.hpp>

namespace vkray {

// The layouts are std430 in GLSL; these sizes are what the shaders see.
static_assert(sizeof(CameraData) == 64 && alignof(CameraData) == 4);
static_assert(sizeof(MaterialData) == 48);
static_assert(sizeof(LightData) == 48);
static_assert(sizeof(ShapeData) == 64);
static_assert(sizeof(TriangleData) == 48);
static_assert(sizeof(SceneGlobals) == 64 + 6 * 16 + 16);
static_assert(sizeof(PushConstants) == 32);

namespace {

vec4 v4(glm::vec3 v, float w = 0) { return vec4(v, w); }

/// tan(fov / 2) of the horizontal and vertical axes.
glm::vec2 tan_half_fov(const Camera& camera, float aspect) {
  if (camera.model == CameraModel::fov) {
    float v = std::tan(glm::radians(camera.fov_y_degrees) * 0.5f);
    return {v * aspect, v};
  }
  // Blender: the sensor width spans the axis picked by the sensor fit
  float t = camera.sensor_width_mm / (2 * camera.focal_length_mm);
  bool horizontal = camera.sensor_fit == SensorFit::horizontal ||
                    (camera.sensor_fit == SensorFit::automatic && aspect >= 1);
  return horizontal ? glm::vec2(t, t / aspect) : glm::vec2(t * aspect, t);
}

} // namespace

CameraData compile_camera(const Camera& camera, uint32_t width, uint32_t height) {
  float aspect = float(width) / float(height);
  glm::vec2 tan_half = tan_half_fov(camera, aspect);
  glm::vec3 forward = glm::normalize(camera.forward);
  glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
  glm::vec3 up = glm::cross(right, forward);
  CameraData data{};
  data.origin = v4(camera.position, 1);
  data.forward = v4(forward);
  data.right = v4(right * tan_half.x);
  data.up = v4(up * tan_half.y);
  return data;
}

SceneBuffers compile_scene(const Scene& scene, const RenderSettings& settings) {
  SceneBuffers out;

  for (const Material& m : scene.materials) {
    out.materials.push_back({v4(m.ambient), v4(m.diffuse), v4(m.specular, m.shininess)});
  }
  for (const PointLight& l : scene.lights) {
    out.lights.push_back(
        {v4(l.position, float(LIGHT_POINT)), v4(l.intensity), v4(l.attenuation)});
  }

  // shapes; each mesh triangle becomes a shape of its own
  for (const Shape& s : scene.shapes) {
    uint material = uint(s.material);
    switch (s.type) {
    case ShapeType::sphere:
      out.shapes.push_back({uvec4(SHAPE_SPHERE, material, 0, 0), v4(s.center, s.radius), {}, {}});
      break;
    case ShapeType::box:
      out.shapes.push_back({uvec4(SHAPE_BOX, material, 0, 0), v4(s.min), v4(s.max), {}});
      break;
    case ShapeType::quad:
      out.shapes.push_back(
          {uvec4(SHAPE_QUAD, material, 0, 0), v4(s.corner), v4(s.edge_u), v4(s.edge_v)});
      break;
    case ShapeType::mesh: {
      const Mesh& mesh = scene.meshes.at(size_t(s.mesh));
      for (const glm::uvec3& tri : mesh.triangles) {
        uint index = uint(out.triangles.size());
        out.triangles.push_back({v4(mesh.positions[tri.x]), v4(mesh.positions[tri.y]),
                                 v4(mesh.positions[tri.z])});
        out.shapes.push_back({uvec4(SHAPE_TRIANGLE, material, index, 0), {}, {}, {}});
      }
      break;
    }
    }
  }

  SceneGlobals& g = out.globals;
  g.camera = compile_camera(scene.camera, settings.width, settings.height);
  const Background& bg = scene.background;
  bool gradient = bg.type == BackgroundType::gradient;
  g.background_a = v4(gradient ? bg.top : bg.color);
  g.background_b = v4(gradient ? bg.bottom : bg.color);
  g.ambient_light = v4(scene.ambient_light);
  g.image = uvec4(settings.width, settings.height,
                  gradient ? BACKGROUND_GRADIENT : BACKGROUND_CONSTANT, settings.seed);
  g.counts = uvec4(out.shapes.size(), out.lights.size(), out.materials.size(),
                   out.triangles.size());
  g.settings = uvec4(settings.spp, settings.max_depth, 0, 0);
  g.params = vec4(settings.shadow_epsilon, 0, 0, 0);
  return out;
}

} // namespace vkray
