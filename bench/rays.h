// rays.h — the ray sets every back end traces: primary rays of a pinhole
// camera, shadow rays from their hits to the light, and diffuse-bounce rays
// from their hits, all made once on the host so that lavapipe, the CPU
// reference and Embree trace identical rays in the same order.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/scene_buffers.h"
#include "shaders/raycast_layout.h"

namespace vkray::bench {

/// One set of rays and how to trace it.
struct RaySet {
  std::string name;            ///< "primary", "shadow", "diffuse"
  bool any_hit = false;        ///< occluded() rather than intersect_scene()
  std::vector<BenchRay> rays;
};

/// The primary rays through the pixel centres of the scene's image
/// (SceneGlobals::image, camera), ordered by 8 x 8 pixel tiles so that a
/// workgroup of 64 traces one tile, as the integrator kernels do.
RaySet primary_rays(const SceneBuffers& scene);

/// The secondary rays from the hits of `primary` (closest-hit results of the
/// same scene).
struct SecondaryRays {
  RaySet shadow;  ///< any hit: to the scene's first light, from hits facing it
  RaySet diffuse; ///< closest hit: cosine-distributed about each hit's face normal
};

/// Shadow and diffuse-bounce rays from the hits of `primary`. Each starts at
/// its hit point moved off the surface by `epsilon` along the face normal
/// turned to the side the primary ray came from. Diffuse directions follow
/// Malley's method: a uniform point of the unit disk (Shirley and Chiu's
/// concentric map, "A Low Distortion Map Between Disk and Square", JGT 1997)
/// lifted to the hemisphere, which gives a cosine-weighted direction (Pharr,
/// Jakob and Humphreys, PBRT 3rd ed., §13.6.3), in the orthonormal basis of
/// Duff et al., "Building an Orthonormal Basis, Revisited", JCGT 6(1), 2017.
/// Random numbers are cpu::rng(ray index, 0, dimension, seed).
SecondaryRays secondary_rays(const SceneBuffers& scene, const RaySet& primary,
                             const std::vector<BenchResult>& hits, float epsilon,
                             uint32_t seed = 1);

/// The radius of the scene's bounding sphere (from the TLAS root).
float scene_radius(const SceneBuffers& scene);

/// Fraction of rays with a hit (w = 1).
double hit_fraction(const std::vector<BenchResult>& results);

/// Fraction of rays where `a` and `b` agree: both miss, or both hit with t
/// within a relative 1e-3 (closest hit; any-hit results compare the flag).
/// Primitive indices are not compared: vkray numbers triangles in BLAS leaf
/// order, Embree in input order.
double agreement(const std::vector<BenchResult>& a, const std::vector<BenchResult>& b,
                 bool any_hit);

} // namespace vkray::bench
