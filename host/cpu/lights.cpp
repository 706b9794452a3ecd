// lights.cpp — see lights.h; the same steps as shaders/lib/lights.glsl.
#include "cpu/lights.h"

#include <cmath>

#include "cpu/sampling.h"

namespace vkray::cpu {

float light_attenuation(const LightData& light, float distance) {
  glm::vec3 c = light.attenuation;
  return 1.0f / (c.x + c.y * distance + c.z * distance * distance);
}

glm::vec3 blinn_phong(const MaterialData& m, glm::vec3 n, glm::vec3 l, glm::vec3 v) {
  glm::vec3 h = glm::normalize(l + v);
  float n_dot_h = std::fmax(glm::dot(n, h), 0.0f);
  float specular = n_dot_h > 0 ? std::pow(n_dot_h, m.shininess) : 0.0f;
  return glm::vec3(m.diffuse) * glm::dot(n, l) + glm::vec3(m.specular) * specular;
}

float spot_falloff(const LightData& light, glm::vec3 w) {
  float cos_theta = glm::dot(w, glm::vec3(light.edge_u));
  float cos_inner = light.cos_inner, cos_outer = light.cos_outer;
  if (cos_theta >= cos_inner) return 1.0f;
  if (cos_theta <= cos_outer) return 0.0f;
  return std::pow((cos_theta - cos_outer) / (cos_inner - cos_outer), light.falloff_exponent);
}

uint32_t light_sample_count(const LightData& light, uint32_t samples) {
  auto type = light.type;
  bool extent = type == LIGHT_QUAD || type == LIGHT_DISK ||
                (type == LIGHT_SPHERE && light.radius > 0);
  return extent && samples > 0 ? samples : 1;
}

LightSample sample_light(const LightData& light, glm::vec3 p, glm::vec2 u, bool soft) {
  auto type = light.type;
  glm::vec3 centre = light.position;
  LightSample s;
  if (type == LIGHT_DIRECTIONAL) {
    s.position = p - 1e18f * glm::vec3(light.edge_u);
    s.radiance = glm::vec3(light.intensity);
    return s;
  }
  s.position = centre;
  if (type == LIGHT_QUAD || type == LIGHT_DISK) {
    glm::vec3 eu = light.edge_u, ev = light.edge_v;
    if (soft) {
      if (type == LIGHT_QUAD) {
        s.position += (u.x - 0.5f) * eu + (u.y - 0.5f) * ev;
      } else {
        glm::vec2 d = sample_uniform_disk_concentric(u);
        s.position += d.x * eu + d.y * ev;
      }
    }
    glm::vec3 n = glm::normalize(glm::cross(eu, ev));
    glm::vec3 to_p = p - s.position;
    float distance = glm::length(to_p);
    float cos_light = std::fabs(glm::dot(n, to_p)) / distance;
    s.radiance = glm::vec3(light.intensity) *
                 (light.area * cos_light * light_attenuation(light, distance));
    return s;
  }
  glm::vec3 to_centre = centre - p;
  float d2 = glm::dot(to_centre, to_centre);
  float r = light.radius;
  if (type == LIGHT_SPHERE && soft && d2 > r * r) {
    float d = std::sqrt(d2);
    float cos_max = std::sqrt(std::fmax(0.0f, 1.0f - r * r / d2));
    glm::vec3 dir = to_world(sample_uniform_cone(u, cos_max), to_centre / d);
    float b = glm::dot(dir, to_centre);
    float t = b - std::sqrt(std::fmax(b * b - (d2 - r * r), 0.0f));
    s.position = p + t * dir;
  }
  float d = std::sqrt(d2);
  s.radiance = glm::vec3(light.intensity) * light_attenuation(light, d);
  if (type == LIGHT_SPOT) s.radiance *= spot_falloff(light, -to_centre / d);
  return s;
}

bool segment_occluded(const SceneBuffers& scene, const TraversalOptions& traversal, glm::vec3 p,
                      glm::vec3 n, glm::vec3 q, float time, uint32_t alpha_key, float reach) {
  Ray shadow;
  shadow.origin = p + scene.globals.shadow_epsilon * n;
  glm::vec3 to_q = q - shadow.origin;
  float distance = glm::length(to_q);
  shadow.direction = to_q / distance;
  shadow.time = time;
  // occluders closer than the epsilon are ignored as well: a point on a
  // concave edge (two walls meeting) may round to just outside the other wall
  return occluded(scene, traversal, shadow, scene.globals.shadow_epsilon, distance * reach,
                  alpha_key);
}

bool light_occluded(const SceneBuffers& scene, const TraversalOptions& traversal, glm::vec3 p,
                    glm::vec3 n, glm::vec3 light_position, float time, uint32_t alpha_key) {
  return segment_occluded(scene, traversal, p, n, light_position, time, alpha_key, 1.0f);
}

} // namespace vkray::cpu
