// texture_test.comp — evaluates textures (shaders/lib/textures.glsl) at a batch
// of queries, so that tests/gpu/texture_test.cpp can compare GLSL with the C++
// twin (host/core/textures.h). The texture table sits at binding 0, the
// queries at 1, the answers at 2; the texel words at the device address in
// push.texel_address.
#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require

#include "query_push.h"

layout(push_constant) uniform Push { QueryPush push; };

#define TEXTURE_TABLE_BINDING 0
#define TEXEL_ADDRESS (push.texel_address)
#include "lib/textures.glsl"

layout(local_size_x = 64) in;

/// What a query asks for (TextureQuery.query).
const uint QUERY_EVALUATE = 0u;    // evaluate_texture(texture, uv, point)
const uint QUERY_NOISE = 1u;       // perlin_noise(point) in x
const uint QUERY_TURBULENCE = 2u;  // turbulence(point, octaves) in x
const uint QUERY_FADE = 3u;        // noise_fade(uv.x) in x
const uint QUERY_FETCH = 4u;       // texel_fetch(textures[texture], texel)

struct TextureQuery {
  vec2 uv;
  uint texture;  // index in the texture table
  uint query;    // QUERY_*
  vec3 point;    // the object-space point
  int octaves;   // of turbulence
  ivec2 texel;   // of texel_fetch
  uint unused0;
  uint unused1;
};

layout(std430, set = 0, binding = 1) readonly buffer Queries { TextureQuery queries[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Answers { vec4 answers[]; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= push.query_count) return;
  TextureQuery q = queries[i];
  vec4 result = vec4(0.0);
  uint what = q.query;
  if (what == QUERY_EVALUATE) result = evaluate_texture(q.texture, q.uv, q.point);
  else if (what == QUERY_NOISE) result.x = perlin_noise(q.point);
  else if (what == QUERY_TURBULENCE) result.x = turbulence(q.point, q.octaves);
  else if (what == QUERY_FADE) result.x = noise_fade(q.uv.x);
  else if (what == QUERY_FETCH) result = texel_fetch(textures[q.texture], q.texel);
  answers[i] = result;
}
