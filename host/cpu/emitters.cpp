// emitters.cpp — see emitters.h; the same steps as shaders/lib/emitters.glsl.
#include "cpu/emitters.h"

#include <cmath>

#include "cpu/alpha_mask.h"
#include "core/constants.h"
#include "cpu/lights.h"
#include "cpu/sampling.h"
#include "cpu/shape_surface.h"
#include "cpu/triangle_attributes.h"
#include "core/transform.h"

namespace vkray::cpu {

uint32_t pick_emitter(const SceneBuffers& scene, float u) {
  uint32_t lo = 0, hi = scene.globals.emitter_count - 1;
  for (uint32_t step = 0; step < 32 && lo < hi; ++step) {
    uint32_t mid = (lo + hi) / 2;
    if (u < scene.emitters[mid].cdf) hi = mid;
    else lo = mid + 1;
  }
  return lo;
}

glm::vec3 emitted(glm::vec3 emission, glm::vec3 n, glm::vec3 w) {
  return glm::dot(n, w) > 0 ? emission : glm::vec3(0);
}

float area_to_solid_angle(float pdf_area, glm::vec3 p, glm::vec3 q, glm::vec3 nq) {
  glm::vec3 d = p - q;
  float d2 = glm::dot(d, d);
  float cos_q = std::fabs(glm::dot(nq, d)) / std::sqrt(d2);
  return cos_q > 0 ? pdf_area * d2 / cos_q : 0.0f;
}

namespace {

/// Sphere emitter i in world space: centre, radius (uniformly scaled only).
glm::vec4 emitter_sphere(const InstanceData& inst, const ShapeData& s) {
  glm::vec3 centre = transform_point(inst.object_to_world[0], inst.object_to_world[1],
                                     inst.object_to_world[2], glm::vec3(s.p0));
  float scale = glm::length(glm::vec3(inst.object_to_world[0].x, inst.object_to_world[1].x,
                                      inst.object_to_world[2].x));
  return {centre, s.p0.w * scale};
}

/// The world-area pdf of emitter e (of instance inst) at the point of unit
/// object-space normal local_n: 1 / area, or for an ellipsoid (e.by_area),
/// sampled uniformly on its object sphere of radius r, 1 / (4 pi r^2 J) with
/// J = |det L| |L^-T n| (L the instance's linear map).
float emitter_area_pdf(const SceneBuffers& scene, const EmitterData& e, const InstanceData& inst,
                       glm::vec3 local_n) {
  if (e.by_area == 0) return 1.0f / e.area;
  float r = scene.shapes[inst.index].p0.w;
  glm::vec3 w0 = inst.world_to_object[0], w1 = inst.world_to_object[1],
            w2 = inst.world_to_object[2];
  float det_inverse = std::fabs(glm::dot(w0, glm::cross(w1, w2)));
  float j = glm::length(transform_normal(inst.world_to_object[0], inst.world_to_object[1],
                                         inst.world_to_object[2], local_n)) /
            det_inverse;
  return 1.0f / (4.0f * pi * r * r * j);
}

} // namespace

TextureRead emitter_texture_read(const SceneBuffers& scene, const EmitterData& e,
                                 const InstanceData& inst, const MaterialData& m, glm::vec3 q,
                                 glm::vec2 b) {
  if (scene.globals.textures_on == 0 || m.emission_texture == TEXTURE_NONE)
    return no_texture_read();
  glm::vec2 uv;
  if (e.type == EMITTER_TRIANGLE) {
    uv = triangle_uv(scene.attributes[e.triangle], b);
  } else {
    const ShapeData& shape = scene.shapes[inst.index];
    glm::vec3 n;
    shape_surface(shape.type, shape.p0, shape.p1, shape.p2, q, n, uv);
  }
  return texture_read(m.emission_texture, uv, q);
}

glm::vec3 emitter_sample_radiance(const SceneBuffers& scene, const EmitterSample& s) {
  return s.radiance * read_texture_rgb(scene, s.texture) * s.coverage;
}

EmitterSample sample_emitter(const SceneBuffers& scene, uint32_t index, glm::vec3 p, glm::vec2 u) {
  const EmitterData& e = scene.emitters[index];
  EmitterSample s;
  if (e.type == EMITTER_LIGHT) {
    LightSample ls = sample_light(scene.lights[e.index], p, u, true);
    s.position = ls.position;
    s.radiance = ls.radiance;
    s.pdf = e.probability;
    s.delta = true;
    return s;
  }
  const InstanceData& inst = scene.instances[e.index];
  const MaterialData& m = scene.materials[inst.material];
  glm::vec3 local_p, local_n;
  glm::vec2 b(0);
  float coverage = 1;
  if (e.type == EMITTER_TRIANGLE) {
    const TriangleData& tri = scene.triangles[e.triangle];
    b = sample_uniform_triangle(u);
    // a hole of an alpha mask emits nothing (no sample; BSDF rays pass it
    // too); a blended surface emits alpha of the time (BSDF rays see it as often)
    float cutoff = material_alpha_cutoff(scene, inst.material);
    if (cutoff != 0) {
      float alpha = surface_alpha(scene, inst.material, inst.index, e.triangle, b);
      if (cutoff > 0 && alpha < cutoff) return s;
      if (cutoff < 0) coverage = alpha;
    }
    glm::vec3 v0 = tri.v0, v1 = tri.v1, v2 = tri.v2;
    local_p = (1.0f - b.x - b.y) * v0 + b.x * v1 + b.y * v2;
    local_n = glm::cross(v1 - v0, v2 - v0);
  } else {
    const ShapeData& shape = scene.shapes[inst.index];
    if (shape.type == SHAPE_SPHERE && e.by_area != 0) {
      // an ellipsoid: uniform on the object sphere, converted below
      local_n = sample_uniform_sphere(u);
      local_p = glm::vec3(shape.p0) + shape.p0.w * local_n;
    } else if (shape.type == SHAPE_SPHERE) {
      glm::vec4 sphere = emitter_sphere(inst, shape);
      glm::vec3 to_centre = glm::vec3(sphere) - p;
      float d2 = glm::dot(to_centre, to_centre);
      float r2 = sphere.w * sphere.w;
      if (d2 <= r2) return s;
      float d = std::sqrt(d2);
      float cos_max = std::sqrt(std::fmax(0.0f, 1.0f - r2 / d2));
      glm::vec3 dir = to_world(sample_uniform_cone(u, cos_max), to_centre / d);
      float along = glm::dot(dir, to_centre); // the ray's nearest approach to the centre
      float t = along - std::sqrt(std::fmax(along * along - (d2 - r2), 0.0f));
      s.position = p + t * dir;
      s.normal = glm::normalize(s.position - glm::vec3(sphere));
      s.radiance = emitted(glm::vec3(m.emission), s.normal, -dir);
      glm::vec3 q = transform_point(inst.world_to_object[0], inst.world_to_object[1],
                                    inst.world_to_object[2], s.position);
      s.texture = emitter_texture_read(scene, e, inst, m, q, glm::vec2(0));
      s.pdf = e.probability * uniform_cone_pdf(cos_max);
      return s;
    } else if (shape.type == SHAPE_QUAD) {
      local_p = glm::vec3(shape.p0) + u.x * glm::vec3(shape.p1) + u.y * glm::vec3(shape.p2);
      local_n = glm::cross(glm::vec3(shape.p1), glm::vec3(shape.p2));
    } else {
      float r_outer = shape.p0.x, r_inner = shape.p0.y;
      float r = std::sqrt(r_inner * r_inner + u.x * (r_outer * r_outer - r_inner * r_inner));
      float phi = two_pi * u.y;
      local_p = {r * std::cos(phi), 0.0f, r * std::sin(phi)};
      local_n = {0, 1, 0};
    }
  }
  s.position = transform_point(inst.object_to_world[0], inst.object_to_world[1],
                               inst.object_to_world[2], local_p);
  s.normal = glm::normalize(transform_normal(inst.world_to_object[0], inst.world_to_object[1],
                                             inst.world_to_object[2], local_n));
  s.radiance = emitted(glm::vec3(m.emission), s.normal, glm::normalize(p - s.position));
  s.texture = emitter_texture_read(scene, e, inst, m, local_p, b);
  s.coverage = coverage;
  s.pdf = e.probability * area_to_solid_angle(emitter_area_pdf(scene, e, inst, glm::normalize(local_n)),
                                              p, s.position, s.normal);
  return s;
}

float emitter_pdf(const SceneBuffers& scene, uint32_t index, glm::vec3 p, glm::vec3 q,
                  glm::vec3 nq) {
  const EmitterData& e = scene.emitters[index];
  if (e.type == EMITTER_SHAPE) {
    const InstanceData& inst = scene.instances[e.index];
    const ShapeData& shape = scene.shapes[inst.index];
    if (shape.type == SHAPE_SPHERE && e.by_area != 0) {
      glm::vec3 local_q = transform_point(inst.world_to_object[0], inst.world_to_object[1],
                                          inst.world_to_object[2], q);
      float pdf_area =
          emitter_area_pdf(scene, e, inst, glm::normalize(local_q - glm::vec3(shape.p0)));
      return e.probability * area_to_solid_angle(pdf_area, p, q, nq);
    }
    if (shape.type == SHAPE_SPHERE) {
      glm::vec4 sphere = emitter_sphere(inst, shape);
      glm::vec3 to_centre = glm::vec3(sphere) - p;
      float d2 = glm::dot(to_centre, to_centre);
      float r2 = sphere.w * sphere.w;
      if (d2 <= r2) return 0;
      return e.probability * uniform_cone_pdf(std::sqrt(std::fmax(0.0f, 1.0f - r2 / d2)));
    }
  }
  return e.probability * area_to_solid_angle(1.0f / e.area, p, q, nq);
}

bool emitter_occluded(const SceneBuffers& scene, const TraversalOptions& traversal, glm::vec3 p,
                      glm::vec3 n, glm::vec3 q, float time, uint32_t alpha_key) {
  return segment_occluded(scene, traversal, p, n, q, time, alpha_key, 1.0f - 1e-4f);
}

} // namespace vkray::cpu
