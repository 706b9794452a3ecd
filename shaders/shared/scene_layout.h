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
VKRAY_CONST uint BINDING_MOTIONS = 8u;    ///< MotionData[]: instances that move during the shutter
VKRAY_CONST uint BINDING_SCENE_TEXTURES = 9u; ///< TextureData[] (texture_layout.h)
VKRAY_CONST uint BINDING_SCENE_TEXELS = 10u;  ///< vec4[]: every image texture's texels
VKRAY_CONST uint BINDING_ENV_DISTRIBUTION = 11u; ///< float[]: the environment map's CDFs (environment_layout.h)
VKRAY_CONST uint BINDING_EMITTERS = 12u;  ///< EmitterData[]: what the path tracer samples for NEE
VKRAY_CONST uint BINDING_INSTANCE_EMITTERS = 13u; ///< uint[] per instance: its first emitter or EMITTER_NONE
VKRAY_CONST uint BINDING_COUNTERS = 14u;  ///< uint[]: COUNTER_* totals the kernels add to
VKRAY_CONST uint BINDING_AOV_FILM = 15u;  ///< vec4[AOV_FILM_STRIDE per pixel]: AOV sums (SPEC_AOVS)
VKRAY_CONST uint BINDING_COUNT = 16u;
// The arrays that grow with the triangle count are reached by buffer device
// address (SceneGlobals.addresses), so a scene may pass the 128 MiB that one
// storage buffer binding holds on lavapipe:
//   BvhNode[] blas            every mesh's tree, each from MeshData.info.x
//   TriangleData[] triangles  every mesh's triangles, in BLAS leaf order
//   TriangleAttributes[]      parallel to triangles
//   TriangleColors[]          the vertex colours of the meshes that have them, each
//                             mesh's run in its BLAS leaf order from MeshData.colors.x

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

/// Light types (LightData.position.w). Point, sphere and spot lights have an
/// intensity; area lights (quad, disk) a radiance, emitted from both sides;
/// a directional light an irradiance.
VKRAY_CONST uint LIGHT_POINT = 0u;  ///< at position
VKRAY_CONST uint LIGHT_SPHERE = 1u; ///< a point light with a radius: soft shadows
VKRAY_CONST uint LIGHT_QUAD = 2u;   ///< position + (a - 1/2) edge_u + (b - 1/2) edge_v, a, b in [0, 1]
VKRAY_CONST uint LIGHT_DISK = 3u;   ///< position + x edge_u + y edge_v, x^2 + y^2 <= 1
VKRAY_CONST uint LIGHT_SPOT = 4u;   ///< a point light at position whose intensity falls off about an axis
VKRAY_CONST uint LIGHT_DIRECTIONAL = 5u; ///< light from infinitely far along one direction

/// What the path tracer's next-event estimation samples (EmitterData.info.x).
VKRAY_CONST uint EMITTER_LIGHT = 0u;    ///< lights[info.y], any light of the scene's `lights` (sample_light)
VKRAY_CONST uint EMITTER_SHAPE = 1u;    ///< instance info.y, an emissive quad, disk or sphere
VKRAY_CONST uint EMITTER_TRIANGLE = 2u; ///< triangle info.z of mesh instance info.y
VKRAY_CONST uint EMITTER_NONE = 0xffffffffu;
/// Kernel counters (BINDING_COUNTERS).
VKRAY_CONST uint COUNTER_NONFINITE = 0u; ///< samples that came out NaN or infinite (dropped)
VKRAY_CONST uint COUNTER_COUNT = 4u;
/// RNG dimensions of path vertex k: block DIM_CAMERA_COUNT + k * DIM_PATH_BLOCK.
VKRAY_CONST uint DIM_PATH_LIGHT = 0u;   ///< which light
VKRAY_CONST uint DIM_PATH_LIGHT_U = 1u; ///< where on it (2)
VKRAY_CONST uint DIM_PATH_LOBE = 3u;    ///< BSDF lobe
VKRAY_CONST uint DIM_PATH_BSDF_U = 4u;  ///< BSDF direction (2)
VKRAY_CONST uint DIM_PATH_ROULETTE = 6u;
/// The coverage key (blended alpha, lib/alpha_mask.glsl) of the ray traced at
/// vertex k; its NEE shadow ray's is the same dimension with sub-seed 1.
VKRAY_CONST uint DIM_PATH_ALPHA = 7u;
VKRAY_CONST uint DIM_PATH_BLOCK = 8u;
/// Specialization constants of path.comp.
VKRAY_CONST uint SPEC_NEE = 7u; ///< 1: next-event estimation (--nee / --no-nee)
VKRAY_CONST uint SPEC_MIS = 8u; ///< 1: MIS between BSDF and light sampling (--mis / --no-mis)
VKRAY_CONST uint SPEC_RR = 9u;  ///< 1: Russian roulette (--rr / --no-rr)
/// 1: the integrators also write each sample's albedo, normal and depth
/// (lib/aov.glsl) onto the AOV film (--aov); 0 compiles that code out.
VKRAY_CONST uint SPEC_AOVS = 10u;
/// 1 when some material has an alpha mask (MaterialData.alpha.x > 0): the
/// traversal then tests each triangle hit's alpha (lib/alpha_mask.glsl);
/// 0 compiles that out. Like SPEC_MOTION it changes no result.
VKRAY_CONST uint SPEC_ALPHA_MASK = 11u;
/// MaterialData.alpha.x of a blended material (glTF BLEND): coverage is
/// stochastic, each ray keeping the surface with probability alpha.
VKRAY_CONST float ALPHA_BLEND = -1.0f;

/// The AOV film (BINDING_AOV_FILM): AOV_FILM_STRIDE vec4 sums per pixel,
/// row-major, over the same samples as the radiance film's (its alpha).
VKRAY_CONST uint AOV_FILM_ALBEDO_DEPTH = 0u; ///< rgb = albedo, a = depth (camera-ray distance)
VKRAY_CONST uint AOV_FILM_NORMAL = 1u;       ///< xyz = world-space shading normal, w = 0
VKRAY_CONST uint AOV_FILM_STRIDE = 2u;

/// An instance without motion (InstanceData.info.w).
VKRAY_CONST uint MOTION_NONE = 0xffffffffu;
/// No texture in a material's slot (MaterialData.textures*), or no background image.
VKRAY_CONST uint TEXTURE_NONE = 0xffffffffu;

/// Anti-aliasing: where in the pixel the samples go (SceneGlobals.settings.z).
VKRAY_CONST uint AA_JITTER = 0u; ///< stratified jittered (Cook 1986)
VKRAY_CONST uint AA_GRID = 1u;   ///< the centres of the strata: a regular grid
VKRAY_CONST uint AA_NONE = 2u;   ///< the pixel centre, every sample
/// Reconstruction filters, importance sampled (SceneGlobals.settings.w).
VKRAY_CONST uint PIXEL_FILTER_BOX = 0u;
VKRAY_CONST uint PIXEL_FILTER_TENT = 1u;
VKRAY_CONST uint PIXEL_FILTER_GAUSSIAN = 2u;
/// Most lobe samples a glossy hit of a camera ray spawns (--glossy N).
VKRAY_CONST uint MAX_GLOSSY_SAMPLES = 16u;
/// Most shadow samples per light and shading point (--soft-shadows N).
VKRAY_CONST uint MAX_LIGHT_SAMPLES = 256u;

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
VKRAY_CONST uint BACKGROUND_SCREEN = 2u;   ///< image texture at the film position (background.x)
VKRAY_CONST uint BACKGROUND_LATLONG = 3u;  ///< image texture by direction, latitude-longitude

/// Modes of debug.comp, chosen by its SPEC_DEBUG_MODE specialization constant.
VKRAY_CONST uint DEBUG_NORMALS = 0u; ///< 0.5 n + 0.5 of the shading normal
VKRAY_CONST uint DEBUG_HEATMAP = 1u; ///< BVH nodes visited per pixel, as a colour ramp

/// Specialization constant ids.
VKRAY_CONST uint SPEC_DEBUG_MODE = 0u; ///< debug.comp: DEBUG_* mode
VKRAY_CONST uint SPEC_SHADOWS = 1u;    ///< whitted.comp: 1 traces shadow rays, 0 lights everything
VKRAY_CONST uint SPEC_USE_BVH = 2u;    ///< 1 traverses the BVHs, 0 tests every primitive (--accel none)
VKRAY_CONST uint SPEC_STACK_SIZE = 3u; ///< traversal stack entries, from the trees' depths
VKRAY_CONST uint SPEC_MESH_BOUNDS = 4u; ///< 1 draws each mesh as its bounding box (`bounds` view)
/// 0 when no instance moves, 1 when some do: the motion code is compiled out
/// of scenes without it (lavapipe's LLVM compile time grows with every
/// inlined copy). Changes no result, only which code is compiled.
VKRAY_CONST uint SPEC_MOTION = 5u;
/// 0 when the scene reads no texture (none, or --no-textures), else 1; as SPEC_MOTION.
VKRAY_CONST uint SPEC_TEXTURES = 6u;
/// 0 when no mesh has vertex colours, else 1; as SPEC_MOTION.
VKRAY_CONST uint SPEC_VERTEX_COLORS = 12u;
/// Which types of each family the scene holds, one bit per tag (1u << SHAPE_*,
/// 1u << BSDF_*, 1u << LIGHT_*, 1u << EMITTER_*; ALL_TYPES by default): the
/// code of a type the scene lacks is compiled out, and a family the scene
/// holds one type of reads its tag as a constant (lib/scene_bindings.glsl,
/// live_type). lavapipe compiles every inlined branch, so this is what keeps
/// the JIT and the kernel small. As SPEC_MOTION, they change no result.
VKRAY_CONST uint SPEC_SHAPE_TYPES = 13u;   ///< the analytic shapes that instances place
VKRAY_CONST uint SPEC_BSDF_TYPES = 14u;    ///< the materials' BSDF_* types (the path tracer)
VKRAY_CONST uint SPEC_LIGHT_TYPES = 15u;   ///< the types of the scene's lights
VKRAY_CONST uint SPEC_EMITTER_TYPES = 16u; ///< what next-event estimation samples (EMITTER_*)
VKRAY_CONST uint SPEC_MESHES = 17u;        ///< 1 when some instance places a mesh, else 0
/// 1 when the path tracer samples an image environment (SceneGlobals.path.z),
/// else 0: the environment's CDF inversions are compiled out. As SPEC_MOTION.
VKRAY_CONST uint SPEC_ENVIRONMENT = 18u;
/// Every type of a family (the default of the SPEC_*_TYPES constants).
VKRAY_CONST uint ALL_TYPES = 0xffffffffu;
/// A mesh without vertex colours (MeshData.colors.x).
VKRAY_CONST uint VERTEX_COLORS_NONE = 0xffffffffu;

/// Largest traversal stack; the host rejects trees that would need more.
VKRAY_CONST uint MAX_STACK_SIZE = 128u;
/// Marks a traversal stack entry that is a mesh instance still to enter.
VKRAY_CONST uint STACK_INSTANCE_BIT = 0x80000000u;

// ---- RNG dimensions (DESIGN.md: each use has a fixed dimension) -----------

// The camera block comes first; then each ray of a Whitted tree has a block
// of DIM_RAY_BLOCK dimensions keyed on its number, ray_key = branch * 2^16 +
// heap (heap < 2^MAX_RAY_DEPTH; branch = which glossy sample of the camera
// hit it descends from). Many samples of one use (shadow samples k of light
// l) share a dimension and differ in the hash's fourth word (sub_seed()).
VKRAY_CONST uint DIM_FILM_X = 0u; ///< pixel jitter in x
VKRAY_CONST uint DIM_FILM_Y = 1u; ///< pixel jitter in y
VKRAY_CONST uint DIM_LENS_U = 2u; ///< thin-lens point
VKRAY_CONST uint DIM_LENS_V = 3u;
VKRAY_CONST uint DIM_TIME = 4u;   ///< the ray's time in the shutter interval
VKRAY_CONST uint DIM_CAMERA_COUNT = 8u;
VKRAY_CONST uint DIM_GLOSSY_U = 0u; ///< glossy reflection direction (offset in a ray's block)
VKRAY_CONST uint DIM_GLOSSY_V = 1u;
VKRAY_CONST uint DIM_LIGHT_U = 2u;  ///< point on a light (sub-seeded by light and sample)
VKRAY_CONST uint DIM_LIGHT_V = 3u;
VKRAY_CONST uint DIM_RAY_BLOCK = 4u;

// ---- Structs ----------------------------------------------------------------

/// Camera projections (CameraData.lens.z, as a float).
VKRAY_CONST uint CAMERA_PERSPECTIVE = 0u;  ///< rays from one eye point through the film
VKRAY_CONST uint CAMERA_ORTHOGRAPHIC = 1u; ///< parallel rays along forward from the film

/// The camera, resolved on the host. The film point (sx, sy) in [-1, 1]^2
/// (x right, y up), shifted by the window's (right.w, up.w), gives the ray:
///  - CAMERA_PERSPECTIVE: a pinhole; the ray leaves `origin` in direction
///    normalize(forward + sx * right + sy * up), where right and up are
///    scaled by tan(fov / 2) of their axis;
///  - CAMERA_ORTHOGRAPHIC: the ray leaves origin + sx * right + sy * up, on
///    the plane through `origin` perpendicular to forward, in direction
///    forward; right and up are the film's half-width and half-height in
///    world units.
/// A thin lens (Potmesil and Chakravarty 1981; Cook et al. 1984) when
/// lens.x > 0: rays leave a disk of that radius in the (right, up) plane
/// around that ray's origin and meet again where the ray crosses the plane
/// at lens.y along forward (orthographic: a telecentric lens, whose chief
/// rays are parallel).
struct CameraData {
  vec4 origin;  ///< xyz
  vec4 forward; ///< xyz, unit
  /// xyz: length tan(horizontal fov / 2), or the half-width (orthographic);
  /// w = the window centre's shift right, in half-widths
  vec4 right;
  vec4 up; ///< xyz: tan(vertical fov / 2), or the half-height; w = its shift up, in half-heights
  /// x = aperture radius (0: pinhole), y = focus distance (0: autofocus),
  /// z = the projection (CAMERA_*)
  vec4 lens;
};

/// A material: Blinn–Phong and the reflection and refraction weights of the
/// Whitted integrator, and the path tracer's BSDF (its BSDF_* type in
/// ambient.w, GGX alpha in diffuse.w, metallic in eta.w, glossy sigma in k.w).
struct MaterialData {
  vec4 ambient;      ///< rgb ambient reflectance (times the scene's ambient light), w = BSDF_* type
  vec4 diffuse;      ///< rgb kd (the path tracer's albedo or base colour), w = GGX alpha
  vec4 specular;     ///< rgb ks, w = shininess (Blinn–Phong exponent)
  vec4 reflectivity; ///< rgb mirror colour, w = MATERIAL_* type tag
  vec4 transparency; ///< rgb transmission colour, w = index of refraction
  vec4 absorption;   ///< rgb Beer absorption per unit length inside, w = FRESNEL_*
  vec4 eta;          ///< conductor: rgb real part of the complex IOR, w = metallic
  vec4 k;            ///< conductor: rgb imaginary part (extinction), w = glossy sigma
  vec4 emission;     ///< rgb emitted radiance, w = glossy exponent of the reflection lobe (0: mirror)
  uvec4 textures;    ///< textures of diffuse, specular, emission, normal map (TEXTURE_NONE: none)
  uvec4 bump;        ///< x = bump map texture, y = floatBitsToUint(bump height scale)
  vec4 alpha;        ///< x = alpha cutoff (0: opaque, nothing is cut), y = alpha factor
                     ///< (times the diffuse texture's alpha; lib/alpha_mask.glsl)
};

/// A light of both integrators (the path tracer samples it as EMITTER_LIGHT).
/// What arrives at distance d from a point or sphere light is intensity /
/// (c0 + c1 d + c2 d^2) (d to the centre); from a spot light the same times
/// its falloff t^exponent, t = clamp((cos θ - cos_outer) / (cos_inner -
/// cos_outer), 0, 1), θ from the axis; from a point q of an area light it is
/// radiance x area x |cos at q| / (c0 + c1 d + c2 d^2), averaged over the
/// light's samples; from a directional light its irradiance, unattenuated.
struct LightData {
  vec4 position;    ///< xyz (the centre; unused by directional), w = type tag (LIGHT_*)
  vec4 intensity;   ///< rgb intensity (point, sphere, spot), radiance (quad, disk) or irradiance
                    ///< (directional), w = sphere radius
  vec4 attenuation; ///< c0, c1, c2 (unused by directional), w = area (quad, disk)
  vec4 edge_u;      ///< quad: edge vector; disk: radius x tangent;
                    ///< spot, directional: xyz = unit direction the light travels (spot: the axis),
                    ///< spot: w = cos_inner
  vec4 edge_v;      ///< quad: edge vector; disk: radius x bitangent (normal = edge_u x edge_v);
                    ///< spot: x = cos_outer, y = falloff exponent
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
  uvec4 info; ///< x = INSTANCE_SHAPE or INSTANCE_MESH, y = shape or mesh index, z = material,
              ///< w = index into motions[] or MOTION_NONE
};

/// An instance's motion (Shoemake, "Animating Rotation with Quaternion
/// Curves", SIGGRAPH 1985; pbrt's AnimatedTransform): its object-to-world
/// transforms at time 0 and time 1 decomposed as M = T R S, translation
/// lerped, rotation slerped, the symmetric stretch S lerped; times outside
/// [0, 1] clamp. S is stored as three rows (w unused).
struct MotionData {
  vec4 translation[2]; ///< xyz at time 0 and at time 1
  vec4 rotation[2];    ///< unit quaternion (x, y, z, w)
  vec4 stretch0[3];    ///< S at time 0, rows
  vec4 stretch1[3];    ///< S at time 1, rows
};

/// A mesh's place in the BLAS, triangle, attribute and colour arrays.
struct MeshData {
  uvec4 info;      ///< x = first BLAS node, y = first triangle, z = triangle count, w = 1 when it has vertex normals
  vec4 bounds_min; ///< object-space bounds (the `bounds` view draws these)
  vec4 bounds_max;
  uvec4 colors;    ///< x = its first triangle's TriangleColors entry (triangle i of the
                   ///< mesh, in leaf order, at x + i - info.y), or VERTEX_COLORS_NONE; yzw unused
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

/// A triangle's vertex colours, linear RGBA (alpha kept for alpha masks),
/// in the order of its TriangleData vertices.
struct TriangleColors {
  vec4 c0;
  vec4 c1;
  vec4 c2;
};

/// One thing next-event estimation may pick, with probability in proportion
/// to its power (an emissive triangle or shape: pi x emission x area; a
/// light of `lights`: its power, see host/render/scene_emitters.h).
struct EmitterData {
  uvec4 info; ///< x = EMITTER_*, y = instance (or light), z = triangle (EMITTER_TRIANGLE)
  vec4 pick;  ///< x = probability of picking it, y = CDF up to and including it, z = world area
};

/// Everything per scene that is not an array.
struct SceneGlobals {
  CameraData camera;
  vec4 background_a;  ///< constant colour, or the gradient's top colour
  vec4 background_b;  ///< the gradient's bottom colour
  vec4 ambient_light; ///< rgb
  uvec4 image;        ///< x = width, y = height, z = background type, w = seed
  uvec4 counts;       ///< x = instances, y = lights, z = materials, w = triangles
  uvec4 settings;     ///< x = samples per pixel of the render (1: pixel centres), y = max depth,
                      ///< z = AA_*, w = PIXEL_FILTER_*
  uvec4 sampling;     ///< x = shadow samples per light (0: every light a point), y = glossy
                      ///< samples of a camera hit (0: mirrors), z = 1 when textures are on,
                      ///< w = background texture (TEXTURE_NONE: none)
  vec4 params;        ///< x = shadow ray epsilon, y = heatmap full scale in nodes,
                      ///< z = filter radius in pixels, w = Gaussian filter sigma
  vec4 shutter;       ///< x = open, y = close (equal: no motion blur)
  uvec4 path;         ///< x = emitters, y = Russian roulette from this depth, z = 1 when an image environment is sampled
  vec4 path_params;   ///< x = radiance clamp (0: none)
  uvec4 blas_triangles_addresses; ///< device addresses (lo, hi) of the BLAS nodes and triangles
  uvec4 attributes_address;       ///< xy = device address of the triangle attributes,
                                  ///< zw = of the TriangleColors
};

/// Per dispatch: one tile and a range of samples.
struct PushConstants {
  uvec4 tile;    ///< x0, y0, width, height in pixels
  uvec4 samples; ///< x = first sample index, y = sample count
};

VKRAY_END_NAMESPACE

#endif
