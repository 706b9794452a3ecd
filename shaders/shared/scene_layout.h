// scene_layout.h — every struct, binding and constant that crosses to the GPU.
//
// Included by C++ (host/) and GLSL (shaders/). std430 layout, members packed
// in vec4-sized groups so that C++ and GLSL agree without padding fields;
// host/render/scene_buffers.cpp static_asserts each size.
#ifndef VKRAY_SHARED_SCENE_LAYOUT_H
#define VKRAY_SHARED_SCENE_LAYOUT_H

#include "glsl_cpp.h"

VKRAY_BEGIN_NAMESPACE

// ---- Kernel shape --------------------------------------------------------

/// Workgroup edge in pixels; a workgroup is WORKGROUP_SIZE x WORKGROUP_SIZE.
/// 8x8 = 64 invocations = 8 lavapipe subgroups of 8.
VKRAY_CONST uint WORKGROUP_SIZE = 8u;
/// Tile edge in pixels; each dispatch covers one tile and a range of samples.
VKRAY_CONST uint TILE_SIZE = 64u;

// ---- Descriptor bindings (set 0) -----------------------------------------

VKRAY_CONST uint BINDING_GLOBALS = 0u;    ///< SceneGlobals, one struct
VKRAY_CONST uint BINDING_MATERIALS = 1u;  ///< MaterialData[]
VKRAY_CONST uint BINDING_LIGHTS = 2u;     ///< LightData[]
VKRAY_CONST uint BINDING_INSTANCES = 3u;  ///< InstanceData[], in TLAS leaf order
VKRAY_CONST uint BINDING_SHAPES = 4u;     ///< ShapeData[]: analytic shapes in object space
VKRAY_CONST uint BINDING_MESHES = 5u;     ///< MeshData[]
VKRAY_CONST uint BINDING_TLAS = 6u;       ///< BvhNode[] over instances
VKRAY_CONST uint BINDING_FILM = 7u;       ///< vec4[] radiance sums, row-major
VKRAY_CONST uint BINDING_COUNT = 8u;
// The arrays that grow with the triangle count are reached by buffer device
// address (SceneGlobals.addresses), so a scene may pass the 128 MiB that one
// storage buffer binding holds on lavapipe:
//   BvhNode[] blas            every mesh's tree, each from MeshData.info.x
//   TriangleData[] triangles  every mesh's triangles, in BLAS leaf order
//   TriangleAttributes[]      parallel to triangles

// ---- Type tags -------------------------------------------------------------

// Analytic shapes, each in its own object space (an instance places it).
VKRAY_CONST uint SHAPE_SPHERE = 0u;   ///< p0 = (centre, radius)
VKRAY_CONST uint SHAPE_BOX = 1u;      ///< p0 = min, p1 = max (axis aligned in object space)
VKRAY_CONST uint SHAPE_QUAD = 2u;     ///< p0 = corner, p1 = edge u, p2 = edge v
VKRAY_CONST uint SHAPE_DISK = 3u;     ///< plane y = 0, normal +y, centre 0: p0 = (radius, inner radius)
VKRAY_CONST uint SHAPE_CYLINDER = 4u; ///< axis +y, y in [0, height]: p0 = (radius, height, capped)
VKRAY_CONST uint SHAPE_CONE = 5u;     ///< axis +y: p0 = (base radius at y = 0, height, top radius, capped)
VKRAY_CONST uint SHAPE_TORUS = 6u;    ///< around the y axis in the xz plane: p0 = (major radius, minor radius)

/// What an instance places.
VKRAY_CONST uint INSTANCE_SHAPE = 0u; ///< InstanceData.info.y indexes shapes[]
VKRAY_CONST uint INSTANCE_MESH = 1u;  ///< InstanceData.info.y indexes meshes[]

VKRAY_CONST uint LIGHT_POINT = 0u;

/// How a material splits light between local shading, reflection and refraction.
VKRAY_CONST uint MATERIAL_PHONG = 0u;      ///< local + reflectivity x reflected + transparency x refracted
VKRAY_CONST uint MATERIAL_DIELECTRIC = 1u; ///< local + Fresnel-weighted reflection and refraction
VKRAY_CONST uint MATERIAL_CONDUCTOR = 2u;  ///< local + conductor Fresnel x reflected
VKRAY_CONST uint FRESNEL_EXACT = 0u;       ///< the exact dielectric equations
VKRAY_CONST uint FRESNEL_SCHLICK = 1u;     ///< Schlick's approximation

/// Deepest Whitted ray tree a kernel traces (--max-depth is checked against it).
VKRAY_CONST uint MAX_RAY_DEPTH = 16u;

VKRAY_CONST uint BACKGROUND_CONSTANT = 0u; ///< background_a
VKRAY_CONST uint BACKGROUND_GRADIENT = 1u; ///< lerp(bottom=b, top=a, 0.5 dir.y + 0.5)

/// Modes of debug.comp, chosen by its SPEC_DEBUG_MODE specialization constant.
VKRAY_CONST uint DEBUG_NORMALS = 0u; ///< 0.5 n + 0.5 of the shading normal
VKRAY_CONST uint DEBUG_HEATMAP = 1u; ///< BVH nodes visited per pixel, as a colour ramp

/// Specialization constant ids.
VKRAY_CONST uint SPEC_DEBUG_MODE = 0u; ///< debug.comp: DEBUG_* mode
VKRAY_CONST uint SPEC_SHADOWS = 1u;    ///< whitted.comp: 1 traces shadow rays, 0 lights everything
VKRAY_CONST uint SPEC_USE_BVH = 2u;    ///< 1 traverses the BVHs, 0 tests every primitive (--accel none)
VKRAY_CONST uint SPEC_STACK_SIZE = 3u; ///< traversal stack entries, from the trees' depths
VKRAY_CONST uint SPEC_MESH_BOUNDS = 4u; ///< 1 draws each mesh as its bounding box (`bounds` view)

/// Largest traversal stack; the host rejects trees that would need more.
VKRAY_CONST uint MAX_STACK_SIZE = 128u;
/// Marks a traversal stack entry that is a mesh instance still to enter.
VKRAY_CONST uint STACK_INSTANCE_BIT = 0x80000000u;

// ---- RNG dimensions (DESIGN.md: each use has a fixed dimension) -----------

VKRAY_CONST uint DIM_FILM_X = 0u; ///< pixel jitter in x
VKRAY_CONST uint DIM_FILM_Y = 1u; ///< pixel jitter in y
VKRAY_CONST uint DIM_CAMERA_COUNT = 4u; ///< camera block: film xy, lens uv (later), time (later)

// ---- Structs ----------------------------------------------------------------

/// Pinhole camera, resolved on the host: ray direction for film point
/// (sx, sy) in [-1, 1]^2 is normalize(forward + sx * right + sy * up), where
/// right and up are already scaled by tan(fov / 2) of their axis.
struct CameraData {
  vec4 origin;  ///< xyz
  vec4 forward; ///< xyz, unit
  vec4 right;   ///< xyz, length tan(horizontal fov / 2)
  vec4 up;      ///< xyz, length tan(vertical fov / 2)
};

/// Blinn–Phong material of the Whitted integrator.
struct MaterialData {
  vec4 ambient;      ///< rgb ambient reflectance (times the scene's ambient light)
  vec4 diffuse;      ///< rgb kd
  vec4 specular;     ///< rgb ks, w = shininess (Blinn–Phong exponent)
  vec4 reflectivity; ///< rgb mirror colour, w = MATERIAL_* type tag
  vec4 transparency; ///< rgb transmission colour, w = index of refraction
  vec4 absorption;   ///< rgb Beer absorption per unit length inside, w = FRESNEL_*
  vec4 eta;          ///< conductor: rgb real part of the complex IOR
  vec4 k;            ///< conductor: rgb imaginary part (extinction)
};

/// A light; point lights only for now.
struct LightData {
  vec4 position;    ///< xyz, w = type tag (LIGHT_*)
  vec4 intensity;   ///< rgb
  vec4 attenuation; ///< c0, c1, c2: radiance falls off as 1 / (c0 + c1 d + c2 d^2)
};

/// One analytic shape's parameters in its object space (SHAPE_* says which p* count).
struct ShapeData {
  uvec4 info; ///< x = type tag (SHAPE_*)
  vec4 p0;
  vec4 p1;
  vec4 p2;
};

/// A shape or a mesh placed in the world. Matrices are 3x4, stored as rows:
/// world = (dot(row0, p), dot(row1, p), dot(row2, p)) for p = (x, y, z, 1).
struct InstanceData {
  vec4 object_to_world[3];
  vec4 world_to_object[3];
  uvec4 info; ///< x = INSTANCE_SHAPE or INSTANCE_MESH, y = shape or mesh index, z = material
};

/// A mesh's place in the BLAS, triangle and attribute arrays.
struct MeshData {
  uvec4 info;      ///< x = first BLAS node, y = first triangle, z = triangle count, w = 1 when it has vertex normals
  vec4 bounds_min; ///< object-space bounds (the `bounds` view draws these)
  vec4 bounds_max;
};

/// A BVH node holding both children's bounds (Aila and Laine, "Understanding
/// the Efficiency of Ray Traversal on GPUs", HPG 2009; tinybvh's BVH_GPU).
/// For each child, the w of its max is floatBitsToUint(count) and the w of
/// its min is floatBitsToUint(index): count 0 means an inner node at `index`
/// (within the same tree); count > 0 means a leaf of primitives
/// [index, index + count) (instances for the TLAS, triangles for a BLAS).
struct BvhNode {
  vec4 left_min;
  vec4 left_max;
  vec4 right_min;
  vec4 right_max;
};

/// A triangle's vertices in object space; w unused.
struct TriangleData {
  vec4 v0;
  vec4 v1;
  vec4 v2;
};

/// A triangle's vertex normals and uvs: n0 = (n0.xyz, u0), n1 = (n1.xyz, v0),
/// n2 = (n2.xyz, u1), uv = (v1, u2, v2, 0). Normals are zero when the mesh has none.
struct TriangleAttributes {
  vec4 n0;
  vec4 n1;
  vec4 n2;
  vec4 uv;
};

/// Everything per scene that is not an array.
struct SceneGlobals {
  CameraData camera;
  vec4 background_a;  ///< constant colour, or the gradient's top colour
  vec4 background_b;  ///< the gradient's bottom colour
  vec4 ambient_light; ///< rgb
  uvec4 image;        ///< x = width, y = height, z = background type, w = seed
  uvec4 counts;       ///< x = instances, y = lights, z = materials, w = triangles
  uvec4 settings;     ///< x = samples per pixel of the render (1: pixel centres)
  vec4 params;        ///< x = shadow ray epsilon, y = heatmap full scale in nodes
  uvec4 blas_triangles_addresses; ///< device addresses (lo, hi) of the BLAS nodes and triangles
  uvec4 attributes_address;       ///< xy = device address of the triangle attributes
};

/// Per dispatch: one tile and a range of samples.
struct PushConstants {
  uvec4 tile;    ///< x0, y0, width, height in pixels
  uvec4 samples; ///< x = first sample index, y = sample count
};

VKRAY_END_NAMESPACE

#endif
