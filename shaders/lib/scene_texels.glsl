// scene_texels.glsl — how a kernel reads an element of the scene's arrays:
// load_instance(i), load_shape(i), load_mesh(i), load_material(i),
// load_light(i), load_emitter(i), load_instance_emitter(i) and the BVH's
// load_blas_node(i), load_tlas_node(i), load_triangle(i). Included by
// lib/scene_bindings.glsl, after the declarations it reads.
//
// The renderer's kernels (those that #define VKRAY_NODE_TEXELS) read each
// array through a uniform texel buffer, an R32G32B32A32_UINT view of the same
// buffer (BINDING_*_TEXELS, scene_layout.h), field by field as scene_layout.h
// lays the struct out: lavapipe fetches a 16-byte texel with one load a lane
// (a small function of its own, called), where a device-address load is a
// masked gather per 4-byte component, and LLVM 15 turns a masked gather into
// eight tested, branched scalar loads on every x86 CPU it does not count as
// having fast gathers (AVX2 AMD parts among them; it emits vpgatherdd only
// with AVX-512 or on Intel since Skylake). On a Zen 3 machine the Cornell box
// renders 1.4-1.5x faster so (bench/README.md, "The small arrays through
// texel buffers"), bit for bit the same. With SPEC_NODE_TEXELS 0 (an array
// with more texels than maxTexelBufferElements) and in the kernels without
// VKRAY_NODE_TEXELS (tests, the benchmark's prototypes) every array is read
// by device address. The C++ twin reads the arrays as they are.
#ifndef VKRAY_LIB_SCENE_TEXELS_GLSL
#define VKRAY_LIB_SCENE_TEXELS_GLSL

Bvh4Node load_blas_node_by_address(uint i) { return Bvh4Nodes(globals.blas_address).nodes[i]; }
TriangleData load_triangle_by_address(uint i) {
  return Triangles(globals.triangles_address).triangles[i];
}

#ifdef VKRAY_NODE_TEXELS
// (the kernel enables GL_EXT_samplerless_texture_functions: texelFetch on a
// texture buffer without a sampler)
layout(constant_id = SPEC_NODE_TEXELS) const uint node_texels = 1u;
layout(set = 0, binding = BINDING_BLAS_TEXELS) uniform utextureBuffer blas_texels;
layout(set = 0, binding = BINDING_TLAS_TEXELS) uniform utextureBuffer tlas_texels;
layout(set = 0, binding = BINDING_TRIANGLE_TEXELS) uniform utextureBuffer triangle_texels;
layout(set = 0, binding = BINDING_INSTANCE_TEXELS) uniform utextureBuffer instance_texels;
layout(set = 0, binding = BINDING_SHAPE_TEXELS) uniform utextureBuffer shape_texels;
layout(set = 0, binding = BINDING_MESH_TEXELS) uniform utextureBuffer mesh_texels;
layout(set = 0, binding = BINDING_MATERIAL_TEXELS) uniform utextureBuffer material_texels;
layout(set = 0, binding = BINDING_LIGHT_TEXELS) uniform utextureBuffer light_texels;
layout(set = 0, binding = BINDING_EMITTER_TEXELS) uniform utextureBuffer emitter_texels;
layout(set = 0, binding = BINDING_INSTANCE_EMITTER_TEXELS) uniform utextureBuffer instance_emitter_texels;

/// Texel k of `b` as floats.
#define TEXEL_FLOATS(b, k) uintBitsToFloat(texelFetch(b, k))
/// Declares t[n], texels k .. k + n - 1 of `b` as words, and f[n], the same
/// bits as floats.
#define FETCH_TEXELS(b, k, n, t, f)                                                              \
  uvec4 t[n];                                                                                    \
  vec4 f[n];                                                                                     \
  for (int j = 0; j < n; ++j) {                                                                  \
    t[j] = texelFetch(b, k + j);                                                                 \
    f[j] = uintBitsToFloat(t[j]);                                                                \
  }

/// A BvhNode from its four texels, field by field as scene_layout.h lays it out.
BvhNode node_from_texels(uvec4 a, uvec4 b, uvec4 c, uvec4 d) {
  return BvhNode(uintBitsToFloat(a.xyz), a.w, uintBitsToFloat(b.xyz), b.w, uintBitsToFloat(c.xyz),
                 c.w, uintBitsToFloat(d.xyz), d.w);
}
/// A Bvh4Node from its seven texels.
Bvh4Node load_blas_node(uint i) {
  if (node_texels == 0u) return load_blas_node_by_address(i);
  int k = int(BVH4_NODE_TEXELS * i);
  uvec4 refs = texelFetch(blas_texels, k + 6);
  return Bvh4Node(TEXEL_FLOATS(blas_texels, k), TEXEL_FLOATS(blas_texels, k + 1),
                  TEXEL_FLOATS(blas_texels, k + 2), TEXEL_FLOATS(blas_texels, k + 3),
                  TEXEL_FLOATS(blas_texels, k + 4), TEXEL_FLOATS(blas_texels, k + 5),
                  uint[4](refs.x, refs.y, refs.z, refs.w));
}
BvhNode load_tlas_node(uint i) {
  if (node_texels == 0u) return tlas[i];
  int k = int(4u * i);
  return node_from_texels(texelFetch(tlas_texels, k), texelFetch(tlas_texels, k + 1),
                          texelFetch(tlas_texels, k + 2), texelFetch(tlas_texels, k + 3));
}
TriangleData load_triangle(uint i) {
  if (node_texels == 0u) return load_triangle_by_address(i);
  int k = int(3u * i);
  return TriangleData(TEXEL_FLOATS(triangle_texels, k), TEXEL_FLOATS(triangle_texels, k + 1),
                      TEXEL_FLOATS(triangle_texels, k + 2));
}
/// Seven texels: the two transforms' rows, then type, index, material, motion.
InstanceData load_instance(uint i) {
  if (node_texels == 0u) return instances[i];
  int k = int(7u * i);
  uvec4 w = texelFetch(instance_texels, k + 6);
  return InstanceData(vec4[3](TEXEL_FLOATS(instance_texels, k), TEXEL_FLOATS(instance_texels, k + 1),
                              TEXEL_FLOATS(instance_texels, k + 2)),
                      vec4[3](TEXEL_FLOATS(instance_texels, k + 3), TEXEL_FLOATS(instance_texels, k + 4),
                              TEXEL_FLOATS(instance_texels, k + 5)),
                      w.x, w.y, w.z, w.w);
}
/// Four texels: type (and three unused words), p0, p1, p2.
ShapeData load_shape(uint i) {
  if (node_texels == 0u) return shapes[i];
  int k = int(4u * i);
  uvec4 w = texelFetch(shape_texels, k);
  return ShapeData(w.x, w.y, w.z, w.w, TEXEL_FLOATS(shape_texels, k + 1),
                   TEXEL_FLOATS(shape_texels, k + 2), TEXEL_FLOATS(shape_texels, k + 3));
}
/// Four texels: first_node .. has_normals, bounds_min, bounds_max, first_color (and three unused).
MeshData load_mesh(uint i) {
  if (node_texels == 0u) return meshes[i];
  int k = int(4u * i);
  uvec4 a = texelFetch(mesh_texels, k), d = texelFetch(mesh_texels, k + 3);
  return MeshData(a.x, a.y, a.z, a.w, TEXEL_FLOATS(mesh_texels, k + 1),
                  TEXEL_FLOATS(mesh_texels, k + 2), d.x, d.y, d.z, d.w);
}
/// Twelve texels, a vec3 and a word in each of the first nine.
MaterialData load_material(uint i) {
  if (node_texels == 0u) return materials[i];
  int k = int(12u * i);
  FETCH_TEXELS(material_texels, k, 12, t, f);
  return MaterialData(f[0].xyz, t[0].w, f[1].xyz, f[1].w, f[2].xyz, f[2].w, f[3].xyz, t[3].w,
                      f[4].xyz, f[4].w, f[5].xyz, t[5].w, f[6].xyz, f[6].w, f[7].xyz, f[7].w,
                      f[8].xyz, f[8].w, t[9].x, t[9].y, t[9].z, t[9].w, t[10].x, f[10].y, t[10].z,
                      t[10].w, f[11].x, f[11].y, t[11].z, t[11].w);
}
/// Six texels, a vec3 and a word in each of the first five.
LightData load_light(uint i) {
  if (node_texels == 0u) return lights[i];
  int k = int(6u * i);
  FETCH_TEXELS(light_texels, k, 6, t, f);
  return LightData(f[0].xyz, t[0].w, f[1].xyz, f[1].w, f[2].xyz, f[2].w, f[3].xyz, f[3].w,
                   f[4].xyz, f[4].w, f[5].x, t[5].y, t[5].z, t[5].w);
}
/// Two texels: type, index, triangle, by_area; probability, cdf, area (and one unused).
EmitterData load_emitter(uint i) {
  if (node_texels == 0u) return emitters[i];
  int k = int(2u * i);
  uvec4 a = texelFetch(emitter_texels, k), b = texelFetch(emitter_texels, k + 1);
  vec4 f = uintBitsToFloat(b);
  return EmitterData(a.x, a.y, a.z, a.w, f.x, f.y, f.z, b.w);
}
/// Four entries a texel.
uint load_instance_emitter(uint i) {
  if (node_texels == 0u) return instance_emitters[i];
  uvec4 w = texelFetch(instance_emitter_texels, int(i >> 2u));
  return w[i & 3u];
}
#undef TEXEL_FLOATS
#undef FETCH_TEXELS
#else
Bvh4Node load_blas_node(uint i) { return load_blas_node_by_address(i); }
BvhNode load_tlas_node(uint i) { return tlas[i]; }
TriangleData load_triangle(uint i) { return load_triangle_by_address(i); }
InstanceData load_instance(uint i) { return instances[i]; }
ShapeData load_shape(uint i) { return shapes[i]; }
MeshData load_mesh(uint i) { return meshes[i]; }
MaterialData load_material(uint i) { return materials[i]; }
LightData load_light(uint i) { return lights[i]; }
EmitterData load_emitter(uint i) { return emitters[i]; }
uint load_instance_emitter(uint i) { return instance_emitters[i]; }
#endif

/// load_material(i) into m: the path kernel's form, since glslang 12.0
/// crashes (SIGSEGV) compiling `m = load_material(i)` there, in the operands of
/// a `precise` product.
void read_material(uint i, out MaterialData m) { m = load_material(i); }

#endif
