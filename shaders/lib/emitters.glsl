// emitters.glsl — what the path tracer's next-event estimation samples:
// the scene's lights (point, spot, directional, sphere, quad and disk, by
// lights.glsl's sample_light: delta lights to MIS, since no BSDF ray can hit
// them), and emissive quads, disks, spheres and mesh triangles, each
// picked with probability in proportion to its power (the host's CDF in
// EmitterData.pick). Area emitters are sampled uniformly by area (quads,
// disks, triangles: Heitz 2019's square-to-triangle map) and spheres by the
// cone they subtend (pbrt-v4 SphereShape::Sample, Shirley et al. 1996); a
// sphere scaled non-uniformly (an ellipsoid) uniformly on its object-space
// sphere, whose area pdf in the world is 1 / (4 pi r^2 J), J the area scale
// of the instance's linear map at that point (EmitterData.by_area);
// pdfs are per steradian at the shading point. Emission is one-sided, on
// the side the geometric normal points to. C++ twin: host/cpu/emitters.cpp.
#ifndef VKRAY_LIB_EMITTERS_GLSL
#define VKRAY_LIB_EMITTERS_GLSL

#include "lib/alpha_mask.glsl"
#include "lib/lights.glsl"
#include "lib/sampling.glsl"
#include "lib/scene_bindings.glsl"
#include "lib/scene_types.glsl"
#include "lib/shape_surface.glsl"
#include "lib/texture_read.glsl"
#include "lib/transform.glsl"

/// A point on an emitter seen from p.
struct EmitterSample {
  vec3 position;
  vec3 normal;    ///< the emitter's geometric normal there (zero for a light of `lights`)
  vec3 radiance;  ///< what arrives at p before the BRDF (emitted radiance, or sample_light's),
                  ///< without the texture and coverage (emitter_sample_radiance)
  float pdf;      ///< per steradian at p, the pick included (a light: the pick); 0: no sample
  bool delta;     ///< a light of `lights`: no MIS
  TextureRead texture; ///< the emission texture at the point (emitter_sample_radiance)
  float coverage;      ///< a blended alpha mask's alpha there, else 1
};

/// The emitter whose CDF interval holds u (binary search, fixed steps).
uint pick_emitter(float u) {
  uint lo = 0u, hi = globals.emitter_count - 1u;
  for (uint step = 0u; step < 32u && lo < hi; ++step) {
    uint mid = (lo + hi) / 2u;
    if (u < load_emitter(mid).cdf) hi = mid;
    else lo = mid + 1u;
  }
  return lo;
}

/// The radiance an emissive material sends from a point with geometric
/// normal n towards direction w (unit, away from it): one-sided.
vec3 emitted(vec3 emission, vec3 n, vec3 w) {
  return dot(n, w) > 0.0 ? emission : vec3(0.0);
}

/// Converts an area pdf at q (normal nq) to solid angle at p; 0 when grazing.
float area_to_solid_angle(float pdf_area, vec3 p, vec3 q, vec3 nq) {
  vec3 d = p - q;
  float d2 = dot(d, d);
  float cos_q = abs(dot(nq, d)) / sqrt(d2);
  return cos_q > 0.0 ? pdf_area * d2 / cos_q : 0.0;
}

/// Sphere emitter i in world space: centre, radius (uniformly scaled only).
vec4 emitter_sphere(InstanceData inst, ShapeData s) {
  vec3 centre = transform_point(inst.object_to_world[0], inst.object_to_world[1],
                                inst.object_to_world[2], s.p0.xyz);
  float scale = length(vec3(inst.object_to_world[0].x, inst.object_to_world[1].x,
                            inst.object_to_world[2].x));
  return vec4(centre, s.p0.w * scale);
}

/// The world-area pdf with which emitter e (of instance inst) is sampled at
/// the point of unit object-space normal local_n: 1 / area, uniform by area;
/// for an ellipsoid (e.by_area), sampled uniformly on its object sphere of
/// radius r, 1 / (4 pi r^2 J) with J = |det L| |L^-T n| the world area of a
/// unit object area there (L the instance's linear map, L^-1 its world-to-object
/// rows).
float emitter_area_pdf(EmitterData e, InstanceData inst, vec3 local_n) {
  if (e.by_area == 0u) return 1.0 / e.area;
  float r = load_shape(inst.index).p0.w;
  vec3 w0 = inst.world_to_object[0].xyz, w1 = inst.world_to_object[1].xyz,
       w2 = inst.world_to_object[2].xyz;
  float det_inverse = abs(dot(w0, cross(w1, w2)));
  float j = length(transform_normal(inst.world_to_object[0], inst.world_to_object[1],
                                    inst.world_to_object[2], local_n)) / det_inverse;
  return 1.0 / (4.0 * PI * r * r * j);
}

/// The read of the emission texture where emitter e (of instance inst,
/// material m) was sampled, at object-space point q (a triangle:
/// barycentrics b); no read without one.
TextureRead emitter_texture_read(EmitterData e, InstanceData inst, MaterialData m, vec3 q, vec2 b) {
  if (textures_enabled == 0u || globals.textures_on == 0u || m.emission_texture == TEXTURE_NONE)
    return no_texture_read();
  vec2 uv;
  if (live_type(emitter_types, e.type) == EMITTER_TRIANGLE) {
    uv = triangle_uv(load_attributes(e.triangle), b);
  } else {
    ShapeData shape = load_shape(inst.index);
    vec3 n;
    shape_surface(shape.type, shape.p0, shape.p1, shape.p2, q, n, uv);
  }
  return texture_read(m.emission_texture, uv, q);
}

/// What arrives from sample s: its radiance times its texture, times its
/// coverage.
vec3 emitter_sample_radiance(EmitterSample s) {
  return s.radiance * read_texture_rgb(s.texture) * s.coverage;
}

/// Samples emitter `index` from p with u in [0, 1)^2.
EmitterSample sample_emitter(uint index, vec3 p, vec2 u) {
  EmitterData e = load_emitter(index);
  EmitterSample s;
  s.delta = false;
  s.pdf = 0.0;
  s.normal = vec3(0.0);
  s.radiance = vec3(0.0);
  s.texture = no_texture_read();
  s.coverage = 1.0;
  uint kind = live_type(emitter_types, e.type);
  if (kind == EMITTER_LIGHT) {
    // what arrives from a point of the light, as the Whitted integrator sees it
    LightSample ls = sample_light(load_light(e.index), p, u, true);
    s.position = ls.position;
    s.radiance = ls.radiance;
    s.pdf = e.probability;
    s.delta = true;
    return s;
  }
  InstanceData inst = load_instance(e.index);
  MaterialData m = load_material(inst.material);
  vec3 local_p, local_n;
  vec2 b = vec2(0.0);
  float coverage = 1.0;
  if (kind == EMITTER_TRIANGLE) {
    TriangleData tri = load_triangle(e.triangle);
    b = sample_uniform_triangle(u);
    // a hole of an alpha mask emits nothing (no sample; BSDF rays pass it
    // too); a blended surface emits alpha of the time (BSDF rays see it as often)
    float cutoff = material_alpha_cutoff(inst.material);
    if (cutoff != 0.0) {
      float alpha = surface_alpha(inst.material, inst.index, e.triangle, b);
      if (cutoff > 0.0 && alpha < cutoff) return s;
      if (cutoff < 0.0) coverage = alpha;
    }
    local_p = (1.0 - b.x - b.y) * tri.v0.xyz + b.x * tri.v1.xyz + b.y * tri.v2.xyz;
    local_n = cross(tri.v1.xyz - tri.v0.xyz, tri.v2.xyz - tri.v0.xyz);
  } else {
    ShapeData shape = load_shape(inst.index);
    uint type = live_type(shape_types, shape.type);
    if (type == SHAPE_SPHERE && e.by_area != 0u) {
      // an ellipsoid: uniform on the object sphere, converted below
      local_n = sample_uniform_sphere(u);
      local_p = shape.p0.xyz + shape.p0.w * local_n;
    } else if (type == SHAPE_SPHERE) {
      vec4 sphere = emitter_sphere(inst, shape);
      vec3 to_centre = sphere.xyz - p;
      float d2 = dot(to_centre, to_centre);
      float r2 = sphere.w * sphere.w;
      if (d2 <= r2) return s; // inside: BSDF sampling alone
      float d = sqrt(d2);
      float cos_max = sqrt(max(0.0, 1.0 - r2 / d2));
      vec3 dir = to_world(sample_uniform_cone(u, cos_max), to_centre / d);
      float b = dot(dir, to_centre);
      float t = b - sqrt(max(b * b - (d2 - r2), 0.0));
      s.position = p + t * dir;
      s.normal = normalize(s.position - sphere.xyz);
      s.radiance = emitted(m.emission.rgb, s.normal, -dir);
      vec3 q = transform_point(inst.world_to_object[0], inst.world_to_object[1],
                               inst.world_to_object[2], s.position);
      s.texture = emitter_texture_read(e, inst, m, q, vec2(0.0));
      s.pdf = e.probability * uniform_cone_pdf(cos_max);
      return s;
    } else if (type == SHAPE_QUAD) {
      local_p = shape.p0.xyz + u.x * shape.p1.xyz + u.y * shape.p2.xyz;
      local_n = cross(shape.p1.xyz, shape.p2.xyz);
    } else { // SHAPE_DISK: uniform in the annulus, plane y = 0
      float r_outer = shape.p0.x, r_inner = shape.p0.y;
      float r = sqrt(r_inner * r_inner + u.x * (r_outer * r_outer - r_inner * r_inner));
      float phi = TWO_PI * u.y;
      local_p = vec3(r * cos(phi), 0.0, r * sin(phi));
      local_n = vec3(0.0, 1.0, 0.0);
    }
  }
  s.position = transform_point(inst.object_to_world[0], inst.object_to_world[1],
                               inst.object_to_world[2], local_p);
  s.normal = normalize(transform_normal(inst.world_to_object[0], inst.world_to_object[1],
                                        inst.world_to_object[2], local_n));
  s.radiance = emitted(m.emission.rgb, s.normal, normalize(p - s.position));
  s.texture = emitter_texture_read(e, inst, m, local_p, b);
  s.coverage = coverage;
  s.pdf = e.probability * area_to_solid_angle(emitter_area_pdf(e, inst, normalize(local_n)), p,
                                              s.position, s.normal);
  return s;
}

/// The pdf per steradian at p with which sample_emitter would have picked
/// the point q (normal nq) of emitter `index`: for MIS when a BSDF ray hits it.
float emitter_pdf(uint index, vec3 p, vec3 q, vec3 nq) {
  EmitterData e = load_emitter(index);
  if (live_type(emitter_types, e.type) == EMITTER_SHAPE) {
    InstanceData inst = load_instance(e.index);
    ShapeData shape = load_shape(inst.index);
    if (live_type(shape_types, shape.type) == SHAPE_SPHERE && e.by_area != 0u) {
      vec3 local_q = transform_point(inst.world_to_object[0], inst.world_to_object[1],
                                     inst.world_to_object[2], q);
      float pdf_area = emitter_area_pdf(e, inst, normalize(local_q - shape.p0.xyz));
      return e.probability * area_to_solid_angle(pdf_area, p, q, nq);
    }
    if (live_type(shape_types, shape.type) == SHAPE_SPHERE) {
      vec4 sphere = emitter_sphere(inst, shape);
      vec3 to_centre = sphere.xyz - p;
      float d2 = dot(to_centre, to_centre);
      float r2 = sphere.w * sphere.w;
      if (d2 <= r2) return 0.0;
      return e.probability * uniform_cone_pdf(sqrt(max(0.0, 1.0 - r2 / d2)));
    }
  }
  return e.probability * area_to_solid_angle(1.0 / e.area, p, q, nq);
}

/// Is the segment from p (offset along n by the shadow epsilon) to point q
/// of an emitter blocked at `time`? As light_occluded (occluders nearer than
/// the epsilon ignored), stopping short of the emitter's own surface by a
/// relative margin, as the path tracer's shadow rays. `alpha_key`: the shadow
/// ray's coverage key.
bool emitter_occluded(vec3 p, vec3 n, vec3 q, float time, uint alpha_key) {
  return segment_occluded(p, n, q, time, alpha_key, 1.0 - 1e-4);
}

#endif
