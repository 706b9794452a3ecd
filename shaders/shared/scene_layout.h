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

VKRAY_CONST uint BINDING_GLOBALS = 0u;   ///< SceneGlobals, one struct
VKRAY_CONST uint BINDING_MATERIALS = 1u; ///< MaterialData[]
VKRAY_CONST uint BINDING_LIGHTS = 2u;    ///< LightData[]
VKRAY_CONST uint BINDING_SHAPES = 3u;    ///< ShapeData[]
VKRAY_CONST uint BINDING_TRIANGLES = 4u; ///< TriangleData[]
VKRAY_CONST uint BINDING_FILM = 5u;      ///< vec4[] radiance sums, row-major
VKRAY_CONST uint BINDING_COUNT = 6u;

// ---- Type tags -------------------------------------------------------------

VKRAY_CONST uint SHAPE_SPHERE = 0u;   ///< p0 = (centre, radius)
VKRAY_CONST uint SHAPE_BOX = 1u;      ///< p0 = min, p1 = max (axis aligned)
VKRAY_CONST uint SHAPE_QUAD = 2u;     ///< p0 = corner, p1 = edge u, p2 = edge v
VKRAY_CONST uint SHAPE_TRIANGLE = 3u; ///< one TriangleData, index in info.z

VKRAY_CONST uint LIGHT_POINT = 0u;

VKRAY_CONST uint BACKGROUND_CONSTANT = 0u; ///< background_a
VKRAY_CONST uint BACKGROUND_GRADIENT = 1u; ///< lerp(bottom=b, top=a, 0.5 dir.y + 0.5)

/// Modes of debug.comp, chosen by its SPEC_DEBUG_MODE specialization constant.
VKRAY_CONST uint DEBUG_NORMALS = 0u; ///< 0.5 n + 0.5 of the shading normal

/// Specialization constant ids.
VKRAY_CONST uint SPEC_DEBUG_MODE = 0u; ///< debug.comp: DEBUG_* mode
VKRAY_CONST uint SPEC_SHADOWS = 1u;    ///< whitted.comp: 1 traces shadow rays, 0 lights everything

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
  vec4 ambient;  ///< rgb ambient reflectance (times the scene's ambient light)
  vec4 diffuse;  ///< rgb kd
  vec4 specular; ///< rgb ks, w = shininess (Blinn–Phong exponent)
};

/// A light; point lights only for now.
struct LightData {
  vec4 position;    ///< xyz, w = type tag (LIGHT_*)
  vec4 intensity;   ///< rgb
  vec4 attenuation; ///< c0, c1, c2: radiance falls off as 1 / (c0 + c1 d + c2 d^2)
};

/// One intersectable primitive. Meshes are split into SHAPE_TRIANGLE shapes.
struct ShapeData {
  uvec4 info; ///< x = type tag (SHAPE_*), y = material index, z = triangle index
  vec4 p0;
  vec4 p1;
  vec4 p2;
};

/// A triangle's vertices; w of each unused.
struct TriangleData {
  vec4 v0;
  vec4 v1;
  vec4 v2;
};

/// Everything per scene that is not an array.
struct SceneGlobals {
  CameraData camera;
  vec4 background_a;  ///< constant colour, or the gradient's top colour
  vec4 background_b;  ///< the gradient's bottom colour
  vec4 ambient_light; ///< rgb
  uvec4 image;        ///< x = width, y = height, z = background type, w = seed
  uvec4 counts;       ///< x = shapes, y = lights, z = materials, w = triangles
  uvec4 settings;     ///< x = samples per pixel of the render (1: pixel centres)
  vec4 params;        ///< x = shadow ray epsilon
};

/// Per dispatch: one tile and a range of samples.
struct PushConstants {
  uvec4 tile;    ///< x0, y0, width, height in pixels
  uvec4 samples; ///< x = first sample index, y = sample count
};

VKRAY_END_NAMESPACE

#endif
