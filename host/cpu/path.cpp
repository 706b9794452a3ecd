// path.cpp — C++ twin of shaders/path.comp: unidirectional path tracing
// (Kajiya 1986) with next-event estimation, MIS by the power heuristic
// (Veach 1997) and Russian roulette (Arvo and Kirk 1990), step for step as
// the kernel does it.
#include <cmath>

#include "cpu/aov_albedo.h"
#include "cpu/background.h"
#include "cpu/emitters.h"
#include "cpu/environment.h"
#include "cpu/integrators.h"
#include "cpu/material_textures.h"
#include "cpu/path_material.h"
#include "cpu/rng.h"
#include "cpu/sampling.h"
#include "cpu/surface.h"
#include "shared/bsdf_layout.h"

namespace vkray::cpu {

/// Veach's power heuristic (beta = 2) for the strategy with pdf a against b.
float power_heuristic(float a, float b) {
  float a2 = a * a, b2 = b * b;
  return a2 + b2 > 0 ? a2 / (a2 + b2) : 0.0f;
}

namespace {

/// Dimension `offset` of path vertex `depth`'s block.
uint32_t path_dimension(uint32_t depth, uint32_t offset) {
  return DIM_CAMERA_COUNT + depth * DIM_PATH_BLOCK + offset;
}

bool positive(glm::vec3 c) { return c.x > 0 || c.y > 0 || c.z > 0; }

} // namespace

/// The emitter entry of the surface a ray hit, EMITTER_NONE if it is not one.
uint32_t hit_emitter(const SceneBuffers& scene, const Hit& hit) {
  uint32_t first = scene.instance_emitters[hit.instance];
  if (first == EMITTER_NONE) return first;
  const InstanceData& inst = scene.instances[hit.instance];
  if (inst.type == INSTANCE_MESH) return first + (hit.primitive - scene.meshes[inst.index].first_triangle);
  return first;
}

/// The probability that NEE samples the environment rather than an emitter.
float environment_probability(const SceneGlobals& globals) {
  if (globals.sample_environment == 0) return 0;
  return globals.emitter_count > 0 ? 0.5f : 1.0f;
}

glm::vec3 path(const Kernel& kernel, const Ray& camera_ray, glm::vec2 film_point,
               uint32_t pixel_index, uint32_t sample_index, AovSample& aov) {
  const SceneBuffers& scene = kernel.scene;
  const SceneGlobals& g = scene.globals;
  TraversalOptions traversal = kernel.traversal();
  const KernelOptions& o = kernel.options;
  uint32_t seed = g.seed;
  float p_env = environment_probability(g);
  uint32_t max_depth = g.max_depth;
  float epsilon = g.shadow_epsilon;
  glm::vec3 radiance(0), beta(1);
  bool specular = true;
  float previous_pdf = 0;
  glm::vec3 previous_point = camera_ray.origin;
  Ray ray = camera_ray;
  bool aov_albedo_pending = o.aovs; // only delta bounces so far
  // one traversal per turn of the loop: the pending shadow ray, else the
  // path's next ray (as path.comp, whose lanes trace both kinds together)
  bool shadow_pending = false;
  Ray shadow{};
  float shadow_t_max = 0;
  uint32_t shadow_key = 0;
  // what reaches the vertex if the shadow ray is clear (as path.comp):
  // (shadow_throughput * light) * shadow_weight, light = (radiance * texture) * coverage
  glm::vec3 shadow_throughput(0); // beta f cos
  float shadow_weight = 0;        // MIS weight / pdf
  glm::vec3 shadow_light(0);      // the light's radiance without its texture
  TextureRead shadow_texture = no_texture_read();
  float shadow_coverage = 1;
  bool path_ended = false;      // no further ray after the pending shadow ray
  uint32_t depth = 0;
  while (true) {
    bool tracing_shadow = shadow_pending;
    if (!tracing_shadow && (path_ended || depth >= max_depth)) break;
    uint32_t alpha_key =
        tracing_shadow
            ? shadow_key
            : rng_bits(pixel_index, sample_index, path_dimension(depth, DIM_PATH_ALPHA), seed);
    Hit hit;
    bool found = trace_scene(scene, traversal, tracing_shadow ? shadow : ray, 0.0f,
                             tracing_shadow ? shadow_t_max : 1e30f, tracing_shadow, alpha_key,
                             !tracing_shadow && depth == 0, hit);
    // the turn's texture reads, in one loop (as path.comp): the texture of the
    // light a clear shadow ray or a leaving ray reaches, or the material's at
    // a hit (the emission alone where the path ends there)
    bool at_surface = found && !tracing_shadow;
    SurfaceHit s{};
    MaterialData m{};
    if (at_surface) {
      s = surface_at(scene, traversal.mesh_bounds, ray, hit);
      m = scene.materials[s.material];
    }
    bool path_goes_on = depth + 1 < max_depth || o.aovs;
    bool textured = textures_on(scene);
    uint32_t reads = !textured     ? 0
                     : !found      ? 1
                     : !at_surface ? 0
                     : path_goes_on ? texture_reads
                                    : texture_reads_emission;
    TextureRead light_texture =
        tracing_shadow ? shadow_texture : background_read(scene, ray.direction, film_point);
    TextureValues texture_value;
    unread_textures(texture_value);
    if (textured) read_textures(scene, at_surface, m, s, light_texture, reads, texture_value);

    if (!found) {
      glm::vec3 light = tracing_shadow ? shadow_light : background_base(scene, ray.direction);
      float coverage = tracing_shadow ? shadow_coverage : 1.0f;
      glm::vec3 le = light * glm::vec3(texture_value[0]) * coverage;
      if (tracing_shadow) {
        radiance += shadow_throughput * le * shadow_weight;
        shadow_pending = false;
        continue;
      }
      float w = 1;
      if (!specular && o.nee && p_env > 0)
        w = o.mis ? power_heuristic(previous_pdf,
                                    p_env * environment_pdf(scene.environment, scene.env_cdf,
                                                            ray.direction))
                  : 0.0f;
      radiance += beta * le * w;
      if (aov_albedo_pending) aov.albedo = beta * aov_background_albedo(le);
      break;
    }
    if (tracing_shadow) {
      shadow_pending = false;
      continue;
    }
    auto model = m.bsdf_type;
    bool dielectric = model == BSDF_DIELECTRIC || model == BSDF_ROUGH_DIELECTRIC;

    // Beer's law (Bouguer-Lambert-Beer): a segment that ends on a dielectric's
    // inner side ran inside it, and is attenuated by exp(-sigma_a t), t from
    // the vertex it left (not the offset origin)
    if (dielectric && glm::dot(ray.direction, s.normal) > 0)
      beta *= glm::exp(-glm::vec3(m.absorption) * glm::distance(s.position, previous_point));

    // emission reached by this ray, weighted against having sampled it by NEE
    glm::vec3 emission = emission_texture_value(m, texture_value);
    glm::vec3 le = emitted(glm::vec3(m.emission) * emission, s.normal,
                           -ray.direction);
    if (positive(le)) {
      float w = 1;
      uint32_t e = hit_emitter(scene, hit);
      if (!specular && o.nee && e != EMITTER_NONE) {
        w = o.mis ? power_heuristic(previous_pdf,
                                    (1.0f - p_env) *
                                        emitter_pdf(scene, e, previous_point, s.position, s.normal))
                  : 0.0f;
      }
      radiance += beta * le * w;
    }
    if (!path_goes_on) break;

    // reflection models are two-sided; dielectrics keep the outward frame
    if (!dielectric) face_forward(s, ray.direction);
    if (textured) apply_texture_values(scene, m, s, texture_value);
    apply_vertex_color(m, s);
    Bsdf bsdf = make_bsdf(m);
    glm::vec3 n = s.shading_normal;
    glm::vec3 t, b;
    make_frame(n, t, b);
    glm::vec3 wo_world = -ray.direction;
    glm::vec3 wo(glm::dot(wo_world, t), glm::dot(wo_world, b), glm::dot(wo_world, n));

    // AOVs: normal and depth at the camera hit, albedo at the first non-delta BSDF
    if (o.aovs) {
      if (depth == 0) {
        aov.normal = glm::dot(s.normal, ray.direction) > 0 ? -n : n; // dielectrics keep the outward frame
        aov.depth = hit.t;
      }
      if (aov_albedo_pending && !bsdf_is_delta(bsdf)) {
        aov.albedo = beta * bsdf_albedo(bsdf);
        aov_albedo_pending = false;
      }
      if (depth + 1 >= max_depth) break;
    }

    // next-event estimation: the environment or one emitter; its shadow ray
    // is traced at the next turn of the loop
    if (o.nee && (g.emitter_count > 0 || p_env > 0) && !bsdf_is_delta(bsdf)) {
      float u_pick = rng(pixel_index, sample_index, path_dimension(depth, DIM_PATH_LIGHT), seed);
      glm::vec2 u(rng(pixel_index, sample_index, path_dimension(depth, DIM_PATH_LIGHT_U), seed),
                  rng(pixel_index, sample_index, path_dimension(depth, DIM_PATH_LIGHT_U + 1), seed));
      EmitterSample es;
      if (u_pick < p_env) {
        EnvironmentSample env = sample_environment(scene.environment, scene.env_cdf, u);
        es.position = s.position + 1e18f * env.direction; // far, yet |d|^2 fits a float
        es.radiance = env.pdf > 0 ? background_base(scene, env.direction) : glm::vec3(0);
        es.pdf = p_env * env.pdf;
        es.texture = background_read(scene, env.direction, film_point);
        es.coverage = 1;
      } else {
        es = sample_emitter(scene, pick_emitter(scene, (u_pick - p_env) / (1.0f - p_env)),
                            s.position, u);
        es.pdf *= 1.0f - p_env;
      }
      if (es.pdf > 0 && positive(es.radiance)) {
        glm::vec3 to_light = es.position - s.position;
        float distance = glm::length(to_light);
        glm::vec3 wi_world = to_light / distance;
        glm::vec3 wi(glm::dot(wi_world, t), glm::dot(wi_world, b), glm::dot(wi_world, n));
        glm::vec3 f = bsdf_eval(bsdf, wo, wi) * std::fabs(wi.z);
        float side = glm::dot(wi_world, s.normal) >= 0 ? 1.0f : -1.0f;
        if (positive(f)) {
          glm::vec3 origin = s.position + side * epsilon * s.normal;
          glm::vec3 to_point = es.position - origin;
          float length_to_point = glm::length(to_point);
          shadow = Ray{origin, to_point / length_to_point, ray.time};
          shadow_t_max = length_to_point * (1.0f - 1e-4f);
          shadow_key = rng_bits(pixel_index, sample_index, path_dimension(depth, DIM_PATH_ALPHA),
                                sub_seed(seed, 1));
          float w = es.delta || !o.mis ? 1.0f : power_heuristic(es.pdf, bsdf_pdf(bsdf, wo, wi));
          shadow_throughput = beta * f;
          shadow_weight = w / es.pdf;
          shadow_light = es.radiance;
          shadow_texture = es.texture;
          shadow_coverage = es.coverage;
          shadow_pending = true;
        }
      }
    }

    // continue along a BSDF sample
    float u_lobe = rng(pixel_index, sample_index, path_dimension(depth, DIM_PATH_LOBE), seed);
    glm::vec2 u(rng(pixel_index, sample_index, path_dimension(depth, DIM_PATH_BSDF_U), seed),
                rng(pixel_index, sample_index, path_dimension(depth, DIM_PATH_BSDF_U + 1), seed));
    BsdfSample bs = bsdf_sample(bsdf, wo, u_lobe, u);
    if (!positive(bs.weight) || (!bs.delta && !(bs.pdf > 0))) {
      path_ended = true;
      continue;
    }
    beta *= bs.weight;
    specular = bs.delta;
    previous_pdf = bs.pdf;
    previous_point = s.position;
    glm::vec3 wi_world = bs.wi.x * t + bs.wi.y * b + bs.wi.z * n;
    float side = glm::dot(wi_world, s.normal) >= 0 ? 1.0f : -1.0f;
    ray = Ray{s.position + side * epsilon * s.normal, wi_world, ray.time};

    // Russian roulette
    if (o.rr && depth + 1 >= g.rr_depth) {
      float q = std::fmax(0.05f, 1.0f - std::fmax(beta.x, std::fmax(beta.y, beta.z)));
      if (rng(pixel_index, sample_index, path_dimension(depth, DIM_PATH_ROULETTE), seed) < q) {
        path_ended = true;
        continue;
      }
      beta /= 1.0f - q;
    }
    ++depth;
  }

  if (g.radiance_clamp > 0) radiance = glm::min(radiance, glm::vec3(g.radiance_clamp));
  if (!std::isfinite(radiance.x) || !std::isfinite(radiance.y) || !std::isfinite(radiance.z)) {
    if (kernel.nonfinite) kernel.nonfinite->fetch_add(1);
    radiance = glm::vec3(0);
  }
  return radiance;
}

} // namespace vkray::cpu
