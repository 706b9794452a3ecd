// scene_emitters.cpp — see scene_emitters.h.
#include "render/scene_emitters.h"

#include <algorithm>
#include <cmath>

namespace vkray {

namespace {

float luminance(glm::vec3 c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

glm::vec3 linear_part(const vec4 rows[3], glm::vec3 v) {
  return {glm::dot(glm::vec3(rows[0]), v), glm::dot(glm::vec3(rows[1]), v),
          glm::dot(glm::vec3(rows[2]), v)};
}

/// The world area of the sphere of radius r under the linear map whose
/// inverse has the rows w (an ellipsoid): the integral over the object sphere
/// of J = |L^-T n| / |det L^-1| (emitters.glsl, emitter_area_pdf), by the
/// midpoint rule in (z, phi), where the object area element is r^2 dz dphi.
/// It weighs the ellipsoid's pick only, so its few 1e-5 of error bias nothing.
float ellipsoid_area(const vec4 w[3], float r) {
  const glm::dvec3 w0(w[0]), w1(w[1]), w2(w[2]);
  const double det_inverse = std::fabs(glm::dot(w0, glm::cross(w1, w2)));
  constexpr int steps_z = 128, steps_phi = 256;
  double sum = 0;
  for (int i = 0; i < steps_z; ++i) {
    double z = -1 + 2 * (i + 0.5) / steps_z;
    double s = std::sqrt(std::max(0.0, 1 - z * z));
    for (int k = 0; k < steps_phi; ++k) {
      double phi = 2 * M_PI * (k + 0.5) / steps_phi;
      glm::dvec3 n(s * std::cos(phi), s * std::sin(phi), z);
      sum += glm::length(n.x * w0 + n.y * w1 + n.z * w2);
    }
  }
  double area_element = double(r) * r * (2.0 / steps_z) * (2 * M_PI / steps_phi);
  return float(sum * area_element / det_inverse);
}

} // namespace

float light_power(const Light& l, float scene_radius) {
  const float pi = float(M_PI);
  float y = luminance(l.intensity);
  switch (l.type) {
  case LightType::point:
  case LightType::sphere: return 4 * pi * y;
  case LightType::spot: {
    // 2 pi I times the integral of the falloff over cos θ: 1 - cos_inner in
    // the inner cone, (cos_inner - cos_outer) / (exponent + 1) in the band
    float band = (l.cos_inner - l.cos_outer) / (l.spot_exponent + 1);
    return 2 * pi * y * ((1 - l.cos_inner) + band);
  }
  // pbrt-v4 DistantLight::Phi: the irradiance over the scene's disk
  case LightType::directional: return pi * scene_radius * scene_radius * y;
  case LightType::quad: return 2 * pi * y * glm::length(glm::cross(l.edge_u, l.edge_v));
  case LightType::disk: return 2 * pi * y * pi * l.radius * l.radius;
  }
  return 0;
}

void compile_emitters(const Scene& scene, SceneBuffers& out, float scene_radius,
                      EmitterTable table) {
  std::vector<EmitterData> emitters;
  std::vector<float> power;
  const bool with_lights = table == EmitterTable::path;
  for (size_t i = 0; with_lights && i < scene.lights.size(); ++i) {
    emitters.push_back({EMITTER_LIGHT, uint32_t(i), 0, 0, 0, 0, 0, 0});
    power.push_back(light_power(scene.lights[i], scene_radius));
  }
  out.instance_emitters.assign(out.instances.size(), EMITTER_NONE);
  for (size_t i = 0; i < out.instances.size(); ++i) {
    const InstanceData& inst = out.instances[i];
    glm::vec3 emission = out.materials.at(inst.material).emission;
    float radiance = luminance(emission);
    if (!(radiance > 0) || inst.motion != MOTION_NONE) continue;
    auto add = [&](uint32_t kind, uint32_t triangle, float area, uint32_t by_area = 0) {
      if (!(area > 0)) return;
      if (out.instance_emitters[i] == EMITTER_NONE) out.instance_emitters[i] = uint32_t(emitters.size());
      emitters.push_back({kind, uint32_t(i), triangle, by_area, 0, 0, area, 0});
      power.push_back(float(M_PI) * radiance * area);
    };
    if (inst.type == INSTANCE_MESH) {
      const MeshData& mesh = out.meshes[inst.index];
      for (uint32_t k = mesh.first_triangle; k < mesh.first_triangle + mesh.triangle_count; ++k) {
        const TriangleData& t = out.triangles[k];
        glm::vec3 e1 = linear_part(inst.object_to_world, glm::vec3(t.v1 - t.v0));
        glm::vec3 e2 = linear_part(inst.object_to_world, glm::vec3(t.v2 - t.v0));
        // every triangle of the mesh gets an entry, so that hit_emitter's
        // offset from the first one holds; degenerate ones with probability 0
        float area = 0.5f * glm::length(glm::cross(e1, e2));
        if (out.instance_emitters[i] == EMITTER_NONE) out.instance_emitters[i] = uint32_t(emitters.size());
        emitters.push_back({EMITTER_TRIANGLE, uint32_t(i), k, 0, 0, 0, area, 0});
        power.push_back(float(M_PI) * radiance * area);
      }
      continue;
    }
    const ShapeData& s = out.shapes[inst.index];
    if (s.type == SHAPE_QUAD) {
      add(EMITTER_SHAPE, 0, glm::length(glm::cross(linear_part(inst.object_to_world, s.p1),
                                                    linear_part(inst.object_to_world, s.p2))));
    } else if (s.type == SHAPE_DISK) {
      glm::vec3 ex = linear_part(inst.object_to_world, {1, 0, 0});
      glm::vec3 ez = linear_part(inst.object_to_world, {0, 0, 1});
      float ring = float(M_PI) * (s.p0.x * s.p0.x - s.p0.y * s.p0.y);
      add(EMITTER_SHAPE, 0, ring * glm::length(glm::cross(ex, ez)));
    } else if (s.type == SHAPE_SPHERE) {
      float sx = glm::length(linear_part(inst.object_to_world, {1, 0, 0}));
      float sy = glm::length(linear_part(inst.object_to_world, {0, 1, 0}));
      float sz = glm::length(linear_part(inst.object_to_world, {0, 0, 1}));
      bool uniform = std::fabs(sx - sy) <= 1e-4f * sx && std::fabs(sx - sz) <= 1e-4f * sx;
      // a uniformly scaled sphere is sampled by the cone it subtends, an
      // ellipsoid uniformly by its object-space area (EmitterData.by_area)
      float r = s.p0.w * sx;
      if (uniform) add(EMITTER_SHAPE, 0, 4 * float(M_PI) * r * r);
      else add(EMITTER_SHAPE, 0, ellipsoid_area(inst.world_to_object, s.p0.w), 1);
    }
  }
  double total = 0;
  for (float p : power) total += p;
  double running = 0;
  for (size_t k = 0; k < emitters.size(); ++k) {
    running += power[k];
    emitters[k].probability = total > 0 ? float(power[k] / total) : 0.0f;
    emitters[k].cdf = total > 0 ? float(running / total) : 0.0f;
  }
  if (!emitters.empty()) emitters.back().cdf = 1.0f;
  // a table with no power samples nothing
  if (!(total > 0)) emitters.clear();
  if (emitters.empty()) out.instance_emitters.assign(out.instances.size(), EMITTER_NONE);
  out.emitters = std::move(emitters);
  out.globals.emitter_count = uint32_t(out.emitters.size());
}

} // namespace vkray
