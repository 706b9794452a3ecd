// sampling_test.comp — runs every function of shaders/lib/sampling.glsl on a
// batch of inputs, so that tests/gpu/sampling_test.cpp can compare GLSL with
// the C++ twin (host/cpu/sampling.h). One invocation is one query; its
// answer has a fixed slot for each function (see Answer).
#version 460
#extension GL_GOOGLE_include_directive : require

#include "lib/sampling.glsl"

layout(local_size_x = 64) in;

struct Query {
  vec4 u;       // xy = u, zw = a film offset for the filter pdfs (also erf's x)
  vec4 params;  // x = filter radius, y = sigma, z = exponent, w = cos_theta_max
  vec4 normal;  // xyz = unit n, w = cos(theta) for the pdfs (also erf_inv's x)
  uvec4 index;  // x = sample index, y = sample count
};
struct Answer {
  vec4 v[13];
};

layout(std430, set = 0, binding = 0) readonly buffer Queries { Query queries[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Answers { Answer answers[]; };
layout(push_constant) uniform Push { uvec4 count; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= count.x) return;
  Query q = queries[i];
  vec2 u = q.u.xy;
  vec2 p = q.u.zw;
  float radius = q.params.x;
  float sigma = q.params.y;
  float exponent = q.params.z;
  float cos_theta_max = q.params.w;
  vec3 n = q.normal.xyz;
  float cos_theta = q.normal.w;
  vec3 t;
  vec3 b;
  make_frame(n, t, b);
  Answer a;
  a.v[0] = vec4(stratified_sample(q.index.x, q.index.y, u), grid_sample(q.index.x, q.index.y));
  a.v[1] = vec4(sample_box_filter(u, radius), sample_tent_filter(u, radius));
  a.v[2] = vec4(sample_gaussian_filter(u, sigma, radius), sample_uniform_disk_concentric(u));
  a.v[3] = vec4(sample_cosine_hemisphere(u), cosine_hemisphere_pdf(cos_theta));
  a.v[4] = vec4(sample_power_cosine(u, exponent), power_cosine_pdf(cos_theta, exponent));
  a.v[5] = vec4(sample_uniform_sphere(u), uniform_sphere_pdf());
  a.v[6] = vec4(sample_uniform_cone(u, cos_theta_max), uniform_cone_pdf(cos_theta_max));
  a.v[7] = vec4(sample_uniform_triangle(u), sample_thin_lens(u, radius));
  a.v[8] = vec4(t, box_filter_pdf(p, radius));
  a.v[9] = vec4(b, tent_filter_pdf(p, radius));
  a.v[10] = vec4(to_world(vec3(p, cos_theta), n), gaussian_filter_pdf(p, sigma, radius));
  uvec2 grid = stratified_grid(q.index.y);
  a.v[11] = vec4(erf_approx(p.x), erf_inv(cos_theta), float(grid.x), float(grid.y));
  a.v[12] = vec4(concentric_polar(u), sample_expm1(0.6 * p.y / radius), sample_log(u.x));
  answers[i] = a;
}
