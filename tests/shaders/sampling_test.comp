// sampling_test.comp — runs every function of shaders/lib/sampling.glsl on a
// batch of inputs, so that tests/gpu/sampling_test.cpp can compare GLSL with
// the C++ twin (host/cpu/sampling.h). One invocation is one query; its
// answer has a fixed slot for each function (see Answer).
#version 460
#extension GL_GOOGLE_include_directive : require

#include "query_push.h"
#include "lib/sampling.glsl"

layout(local_size_x = 64) in;

struct Query {
  vec2 u;
  vec2 film_offset;    // for the filter pdfs (its x also erf's x)
  float radius;        // of the filters and the lens
  float sigma;
  float exponent;
  float cos_theta_max;
  vec3 normal;         // unit
  float cos_theta;     // for the pdfs (also erf_inv's x)
  uint sample_index;
  uint sample_count;
  uint unused0;
  uint unused1;
};
struct Answer {
  vec2 stratified_sample;
  vec2 grid_sample;
  vec2 sample_box_filter;
  vec2 sample_tent_filter;
  vec2 sample_gaussian_filter;
  vec2 sample_uniform_disk_concentric;
  vec3 sample_cosine_hemisphere;
  float cosine_hemisphere_pdf;
  vec3 sample_power_cosine;
  float power_cosine_pdf;
  vec3 sample_uniform_sphere;
  float uniform_sphere_pdf;
  vec3 sample_uniform_cone;
  float uniform_cone_pdf;
  vec2 sample_uniform_triangle;
  vec2 sample_thin_lens;
  vec3 frame_t;        // make_frame's t and b
  float box_filter_pdf;
  vec3 frame_b;
  float tent_filter_pdf;
  vec3 to_world;
  float gaussian_filter_pdf;
  float erf_approx;
  float erf_inv;
  vec2 stratified_grid;
  vec2 concentric_polar;
  float sample_expm1;
  float sample_log;
};

layout(std430, set = 0, binding = 0) readonly buffer Queries { Query queries[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Answers { Answer answers[]; };
layout(push_constant) uniform Push { QueryPush push; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= push.query_count) return;
  Query q = queries[i];
  vec2 u = q.u;
  vec2 p = q.film_offset;
  float radius = q.radius;
  float sigma = q.sigma;
  vec3 n = q.normal;
  float cos_theta = q.cos_theta;
  vec3 t;
  vec3 b;
  make_frame(n, t, b);
  Answer a;
  a.stratified_sample = stratified_sample(q.sample_index, q.sample_count, u);
  a.grid_sample = grid_sample(q.sample_index, q.sample_count);
  a.sample_box_filter = sample_box_filter(u, radius);
  a.sample_tent_filter = sample_tent_filter(u, radius);
  a.sample_gaussian_filter = sample_gaussian_filter(u, sigma, radius);
  a.sample_uniform_disk_concentric = sample_uniform_disk_concentric(u);
  a.sample_cosine_hemisphere = sample_cosine_hemisphere(u);
  a.cosine_hemisphere_pdf = cosine_hemisphere_pdf(cos_theta);
  a.sample_power_cosine = sample_power_cosine(u, q.exponent);
  a.power_cosine_pdf = power_cosine_pdf(cos_theta, q.exponent);
  a.sample_uniform_sphere = sample_uniform_sphere(u);
  a.uniform_sphere_pdf = uniform_sphere_pdf();
  a.sample_uniform_cone = sample_uniform_cone(u, q.cos_theta_max);
  a.uniform_cone_pdf = uniform_cone_pdf(q.cos_theta_max);
  a.sample_uniform_triangle = sample_uniform_triangle(u);
  a.sample_thin_lens = sample_thin_lens(u, radius);
  a.frame_t = t;
  a.box_filter_pdf = box_filter_pdf(p, radius);
  a.frame_b = b;
  a.tent_filter_pdf = tent_filter_pdf(p, radius);
  a.to_world = to_world(vec3(p, cos_theta), n);
  a.gaussian_filter_pdf = gaussian_filter_pdf(p, sigma, radius);
  a.erf_approx = erf_approx(p.x);
  a.erf_inv = erf_inv(cos_theta);
  uvec2 grid = stratified_grid(q.sample_count);
  a.stratified_grid = vec2(grid);
  a.concentric_polar = concentric_polar(u);
  a.sample_expm1 = sample_expm1(0.6 * p.y / radius);
  a.sample_log = sample_log(u.x);
  answers[i] = a;
}
