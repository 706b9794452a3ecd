// emitters.h — C++ twin of shaders/lib/emitters.glsl: the lights of
// `lights` and the emissive shapes and triangles that next-event estimation samples.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "cpu/scene_intersect.h"
#include "cpu/texture_read.h"
#include "render/scene_buffers.h"

namespace vkray::cpu {

/// A point on an emitter seen from p.
struct EmitterSample {
  glm::vec3 position{0};
  glm::vec3 normal{0};   ///< zero for a light of `lights`
  glm::vec3 radiance{0}; ///< arriving at p before the BRDF, without the texture and coverage
  float pdf = 0;         ///< per steradian at p, the pick included; 0: no sample
  bool delta = false;    ///< a light of `lights` (no MIS)
  TextureRead texture;   ///< the emission texture at the point (emitter_sample_radiance)
  float coverage = 1;    ///< a blended alpha mask's alpha there, else 1
};

/// The read of the emission texture where emitter e (of instance inst,
/// material m) was sampled, at object-space point q (a triangle:
/// barycentrics b); no read without one.
TextureRead emitter_texture_read(const SceneBuffers& scene, const EmitterData& e,
                                 const InstanceData& inst, const MaterialData& m, glm::vec3 q,
                                 glm::vec2 b);
/// What arrives from sample s: its radiance times its texture, times its coverage.
glm::vec3 emitter_sample_radiance(const SceneBuffers& scene, const EmitterSample& s);
/// The emitter whose CDF interval holds u.
uint32_t pick_emitter(const SceneBuffers& scene, float u);
/// One-sided emission: `emission` when w leaves on n's side, else 0.
glm::vec3 emitted(glm::vec3 emission, glm::vec3 n, glm::vec3 w);
/// An area pdf at q (normal nq) per steradian at p; 0 when grazing.
float area_to_solid_angle(float pdf_area, glm::vec3 p, glm::vec3 q, glm::vec3 nq);
/// Samples emitter `index` from p with u in [0, 1)^2.
EmitterSample sample_emitter(const SceneBuffers& scene, uint32_t index, glm::vec3 p, glm::vec2 u);
/// The pdf per steradian at p of sample_emitter picking point q (normal nq) of emitter `index`.
float emitter_pdf(const SceneBuffers& scene, uint32_t index, glm::vec3 p, glm::vec3 q,
                  glm::vec3 nq);

/// Is the segment from p (offset along n by the shadow epsilon) to point q
/// of an emitter blocked at `time`? As light_occluded, stopping short of the
/// emitter's own surface by a relative margin.
bool emitter_occluded(const SceneBuffers& scene, const TraversalOptions& traversal, glm::vec3 p,
                      glm::vec3 n, glm::vec3 q, float time, uint32_t alpha_key);

} // namespace vkray::cpu
