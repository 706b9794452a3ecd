// scene_layout.h — every struct, binding and constant that crosses to the GPU.
//
// Included by C++ (host/) and GLSL (shaders/). std430 layout, members packed
// in vec4-sized groups (a vec3 always at a 16-byte offset, followed by one
// 4-byte scalar) so that C++ and GLSL agree; each struct's size, alignment
// and field offsets are static_asserted at the end of this file.
#ifndef VKRAY_SHARED_SCENE_LAYOUT_H
#define VKRAY_SHARED_SCENE_LAYOUT_H

#include "glsl_cpp.h"

VKRAY_BEGIN_NAMESPACE

// ---- Kernel shape --------------------------------------------------------

/// Workgroup edge in invocations; a workgroup is WORKGROUP_SIZE x
/// WORKGROUP_SIZE. 8x8 = 64 invocations = 8 lavapipe subgroups of 8.
VKRAY_CONST uint WORKGROUP_SIZE = 8u;
/// The most workgroups a render dispatch launches on a CPU device (lavapipe).
/// Its subgroups are persistent (lib/sample_pixel.glsl): each takes runs of
/// pixels from an atomic counter until none is left, so a few per thread
/// share out any number of pixels; lavapipe splits a dispatch's workgroups
/// statically, half to each of two threads, so more would only add calls.
VKRAY_CONST uint CPU_DEVICE_WORKGROUPS = 64u;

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
// (the texel words have no binding: SceneGlobals.texels_address)
VKRAY_CONST uint BINDING_ENV_DISTRIBUTION = 10u; ///< float[]: the environment map's CDFs (environment_layout.h)
VKRAY_CONST uint BINDING_EMITTERS = 11u;  ///< EmitterData[]: what the path tracer samples for NEE
VKRAY_CONST uint BINDING_INSTANCE_EMITTERS = 12u; ///< uint[] per instance: its first emitter or EMITTER_NONE
VKRAY_CONST uint BINDING_COUNTERS = 13u;  ///< uint[]: COUNTER_* totals the kernels add to
VKRAY_CONST uint BINDING_AOV_FILM = 14u;  ///< vec4[AOV_FILM_STRIDE per pixel]: AOV sums (SPEC_AOVS)
VKRAY_CONST uint BINDING_COUNT = 15u;
// The renderer's kernels (those that #define VKRAY_NODE_TEXELS) also read the
// BVH nodes, the triangles and the small arrays through uniform texel buffers
// (R32G32B32A32_UINT views of the same buffers) after the storage buffers:
// lavapipe fetches a texel with one 16-byte load a lane, where a storage or
// device-address load gathers each 4-byte component, lane by lane on CPUs
// without fast gathers (lib/scene_texels.glsl; bench/README.md, issue 13).
// SPEC_NODE_TEXELS.
VKRAY_CONST uint BINDING_BLAS_TEXELS = BINDING_COUNT;          ///< Bvh4Node[] blas, 7 texels a node
VKRAY_CONST uint BINDING_TLAS_TEXELS = BINDING_COUNT + 1u;     ///< BvhNode[] tlas, 4 texels a node
VKRAY_CONST uint BINDING_TRIANGLE_TEXELS = BINDING_COUNT + 2u; ///< TriangleData[] triangles, 3 texels each
VKRAY_CONST uint BINDING_INSTANCE_TEXELS = BINDING_COUNT + 3u; ///< InstanceData[] instances, 7 texels each
VKRAY_CONST uint BINDING_SHAPE_TEXELS = BINDING_COUNT + 4u;    ///< ShapeData[] shapes, 4 texels each
VKRAY_CONST uint BINDING_MESH_TEXELS = BINDING_COUNT + 5u;     ///< MeshData[] meshes, 4 texels each
VKRAY_CONST uint BINDING_MATERIAL_TEXELS = BINDING_COUNT + 6u; ///< MaterialData[] materials, 12 texels each
VKRAY_CONST uint BINDING_LIGHT_TEXELS = BINDING_COUNT + 7u;    ///< LightData[] lights, 6 texels each
VKRAY_CONST uint BINDING_EMITTER_TEXELS = BINDING_COUNT + 8u;  ///< EmitterData[] emitters, 2 texels each
VKRAY_CONST uint BINDING_INSTANCE_EMITTER_TEXELS = BINDING_COUNT + 9u; ///< uint[] instance_emitters, 4 a texel
VKRAY_CONST uint TEXEL_BINDING_COUNT = 10u;
// The arrays that grow with the triangle count are reached by buffer device
// address (SceneGlobals.*_address), so a scene may pass the 128 MiB that one
// storage buffer binding holds on lavapipe:
//   Bvh4Node[] blas           every mesh's 4-wide tree, each from MeshData.first_node
//   TriangleData[] triangles  every mesh's triangles, in BLAS leaf order
//   TriangleAttributes[]      parallel to triangles
//   TriangleColors[]          the vertex colours of the meshes that have them, each
//                             mesh's run in its BLAS leaf order from MeshData.first_color

// ---- Type tags -------------------------------------------------------------

// Analytic shapes, each in its own object space (an instance places it).
VKRAY_CONST uint SHAPE_SPHERE = 0u;   ///< p0 = (centre, radius)
VKRAY_CONST uint SHAPE_BOX = 1u;      ///< p0 = min, p1 = max (axis aligned in object space)
VKRAY_CONST uint SHAPE_QUAD = 2u;     ///< p0 = corner, p1 = edge u, p2 = edge v
VKRAY_CONST uint SHAPE_DISK = 3u;     ///< plane y = 0, normal +y, centre 0: p0 = (radius, inner radius)
VKRAY_CONST uint SHAPE_CYLINDER = 4u; ///< axis +y, y in [0, height]: p0 = (radius, height, capped)
VKRAY_CONST uint SHAPE_CONE = 5u;     ///< axis +y: p0 = (base radius at y = 0, height, top radius, capped)
VKRAY_CONST uint SHAPE_TORUS = 6u;    ///< around the y axis in the xz plane: p0 = (major radius, minor radius)
/// The infinite plane through p0 = point with p1 = unit normal; p2 = a unit
/// tangent in it (the u axis of its uv; v along normal x tangent). Unbounded:
/// its instances are kept out of the TLAS (SceneGlobals.unbounded_count).
VKRAY_CONST uint SHAPE_PLANE = 7u;

/// What an instance places.
VKRAY_CONST uint INSTANCE_SHAPE = 0u; ///< InstanceData.index indexes shapes[]
VKRAY_CONST uint INSTANCE_MESH = 1u;  ///< InstanceData.index indexes meshes[]

/// Light types (LightData.type). Point, sphere and spot lights have an
/// intensity; area lights (quad, disk) a radiance, emitted from both sides;
/// a directional light an irradiance.
VKRAY_CONST uint LIGHT_POINT = 0u;  ///< at position
VKRAY_CONST uint LIGHT_SPHERE = 1u; ///< a point light with a radius: soft shadows
VKRAY_CONST uint LIGHT_QUAD = 2u;   ///< position + (a - 1/2) edge_u + (b - 1/2) edge_v, a, b in [0, 1]
VKRAY_CONST uint LIGHT_DISK = 3u;   ///< position + x edge_u + y edge_v, x^2 + y^2 <= 1
VKRAY_CONST uint LIGHT_SPOT = 4u;   ///< a point light at position whose intensity falls off about an axis
VKRAY_CONST uint LIGHT_DIRECTIONAL = 5u; ///< light from infinitely far along one direction

/// What the path tracer's next-event estimation samples (EmitterData.type).
VKRAY_CONST uint EMITTER_LIGHT = 0u;    ///< lights[index], any light of the scene's `lights` (sample_light)
VKRAY_CONST uint EMITTER_SHAPE = 1u;    ///< instance index, an emissive quad, disk or sphere
VKRAY_CONST uint EMITTER_TRIANGLE = 2u; ///< triangle `triangle` of mesh instance index
VKRAY_CONST uint EMITTER_NONE = 0xffffffffu;
/// Kernel counters (BINDING_COUNTERS).
VKRAY_CONST uint COUNTER_NONFINITE = 0u; ///< samples that came out NaN or infinite (dropped)
/// With SPEC_LANE_COUNTERS (lib/lane_counters.glsl), pairs of subgroup steps
/// and active lanes summed over them, where:
VKRAY_CONST uint COUNTER_LANES_QUERY = 4u;    ///< a ray query starts (lanes: rays traced)
VKRAY_CONST uint COUNTER_LANES_NODE = 6u;     ///< a BVH node is visited (lanes: nodes, TLAS and BLAS)
VKRAY_CONST uint COUNTER_LANES_TRIANGLE = 8u; ///< a triangle is tested (lanes: triangles)
VKRAY_CONST uint COUNTER_LANES_SHAPE = 10u;   ///< an instance's shape (or mesh box) is tested
VKRAY_CONST uint COUNTER_LANES_BLAS = 12u;    ///< a mesh instance's BLAS is entered
VKRAY_CONST uint COUNTER_LANES_PATH = 14u;    ///< path.comp's loop turns (lanes: path vertices)
VKRAY_CONST uint COUNTER_COUNT = 16u;
/// After the totals, one run counter per dispatch of a submit: the next run
/// of pixels its subgroups take (lib/sample_pixel.glsl); the host zeroes
/// them at the start of each submit.
VKRAY_CONST uint COUNTER_WORK_FIRST = COUNTER_COUNT;
VKRAY_CONST uint COUNTER_WORK_SLOTS = 64u;
/// Words of the counters buffer (BINDING_COUNTERS).
VKRAY_CONST uint COUNTER_WORDS = COUNTER_WORK_FIRST + COUNTER_WORK_SLOTS;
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
/// 1 when some material has an alpha mask (MaterialData.alpha_cutoff > 0): the
/// traversal then tests each triangle hit's alpha (lib/alpha_mask.glsl);
/// 0 compiles that out. Like SPEC_MOTION it changes no result.
VKRAY_CONST uint SPEC_ALPHA_MASK = 11u;
/// MaterialData.alpha_cutoff of a blended material (glTF BLEND): coverage is
/// stochastic, each ray keeping the surface with probability alpha.
VKRAY_CONST float ALPHA_BLEND = -1.0f;

/// The AOV film (BINDING_AOV_FILM): AOV_FILM_STRIDE vec4 sums per pixel,
/// row-major, over the same samples as the radiance film's (its alpha).
VKRAY_CONST uint AOV_FILM_ALBEDO_DEPTH = 0u; ///< rgb = albedo, a = depth (camera-ray distance)
VKRAY_CONST uint AOV_FILM_NORMAL = 1u;       ///< xyz = world-space shading normal, w = 0
VKRAY_CONST uint AOV_FILM_STRIDE = 2u;

/// An instance without motion (InstanceData.motion).
VKRAY_CONST uint MOTION_NONE = 0xffffffffu;
/// No texture in a material's slot (MaterialData.*_texture), or no background image.
VKRAY_CONST uint TEXTURE_NONE = 0xffffffffu;

/// Anti-aliasing: where in the pixel the samples go (SceneGlobals.aa).
VKRAY_CONST uint AA_JITTER = 0u; ///< stratified jittered (Cook 1986)
VKRAY_CONST uint AA_GRID = 1u;   ///< the centres of the strata: a regular grid
VKRAY_CONST uint AA_NONE = 2u;   ///< the pixel centre, every sample
/// Reconstruction filters, importance sampled (SceneGlobals.pixel_filter).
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
VKRAY_CONST uint BACKGROUND_SCREEN = 2u;   ///< image texture at the film position (SceneGlobals.background_texture)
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
/// 1 when the path tracer samples an image environment (SceneGlobals.sample_environment),
/// else 0: the environment's CDF inversions are compiled out. As SPEC_MOTION.
VKRAY_CONST uint SPEC_ENVIRONMENT = 18u;
/// 1 when some material is single-sided (MaterialData.single_sided): the
/// traversal of camera rays then skips the back faces of its triangles;
/// 0 compiles that out. Like SPEC_MOTION it changes no result.
VKRAY_CONST uint SPEC_SINGLE_SIDED = 19u;
/// 1 when the kernels read the BVH nodes and triangles through the texel
/// buffers (BINDING_*_TEXELS), 0 by device address: 0 where an array has more
/// texels than the device's maxTexelBufferElements. Changes no result.
VKRAY_CONST uint SPEC_NODE_TEXELS = 20u;
/// 1: the kernels count active lanes (lib/lane_counters.glsl, the benchmark's
/// `lanes` part); 0 (every render) compiles the counting out.
VKRAY_CONST uint SPEC_LANE_COUNTERS = 21u;
/// Every type of a family (the default of the SPEC_*_TYPES constants).
VKRAY_CONST uint ALL_TYPES = 0xffffffffu;
/// A mesh without vertex colours (MeshData.first_color).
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

/// Camera projections (CameraData.projection).
VKRAY_CONST uint CAMERA_PERSPECTIVE = 0u;  ///< rays from one eye point through the film
VKRAY_CONST uint CAMERA_ORTHOGRAPHIC = 1u; ///< parallel rays along forward from the film

/// The camera, resolved on the host. The film point (sx, sy) in [-1, 1]^2
/// (x right, y up), shifted by the window's (shift_right, shift_up), gives the ray:
///  - CAMERA_PERSPECTIVE: a pinhole; the ray leaves `origin` in direction
///    normalize(forward + sx * right + sy * up), where right and up are
///    scaled by tan(fov / 2) of their axis;
///  - CAMERA_ORTHOGRAPHIC: the ray leaves origin + sx * right + sy * up, on
///    the plane through `origin` perpendicular to forward, in direction
///    forward; right and up are the film's half-width and half-height in
///    world units.
/// A thin lens (Potmesil and Chakravarty 1981; Cook et al. 1984) when
/// aperture_radius > 0: rays leave a disk of that radius in the (right, up)
/// plane around that ray's origin and meet again where the ray crosses the
/// plane at focus_distance along forward (orthographic: a telecentric lens,
/// whose chief rays are parallel).
struct CameraData {
  vec3 origin;
  uint unused0;
  vec3 forward; ///< unit
  uint unused1;
  vec3 right;   ///< length tan(horizontal fov / 2), or the half-width (orthographic)
  float shift_right; ///< the window centre's shift right, in half-widths
  vec3 up;      ///< tan(vertical fov / 2), or the half-height
  float shift_up;    ///< the window centre's shift up, in half-heights
  float aperture_radius; ///< 0: pinhole
  float focus_distance;  ///< 0: autofocus (resolved on the host before upload)
  uint projection;       ///< CAMERA_*
  uint unused2;
};
#ifdef __cplusplus
static_assert(sizeof(CameraData) == 80 && alignof(CameraData) == 4);
static_assert(offsetof(CameraData, origin) == 0);
static_assert(offsetof(CameraData, unused0) == 12);
static_assert(offsetof(CameraData, forward) == 16);
static_assert(offsetof(CameraData, unused1) == 28);
static_assert(offsetof(CameraData, right) == 32);
static_assert(offsetof(CameraData, shift_right) == 44);
static_assert(offsetof(CameraData, up) == 48);
static_assert(offsetof(CameraData, shift_up) == 60);
static_assert(offsetof(CameraData, aperture_radius) == 64);
static_assert(offsetof(CameraData, focus_distance) == 68);
static_assert(offsetof(CameraData, projection) == 72);
static_assert(offsetof(CameraData, unused2) == 76);
#endif

/// A material: Blinn–Phong and the reflection and refraction weights of the
/// Whitted integrator, and the path tracer's BSDF (bsdf_type, ggx_alpha,
/// metallic, glossy_sigma).
struct MaterialData {
  vec3 ambient;        ///< ambient reflectance (times the scene's ambient light)
  uint bsdf_type;      ///< BSDF_* (bsdf_layout.h)
  vec3 diffuse;        ///< kd (the path tracer's albedo or base colour)
  float ggx_alpha;     ///< GGX roughness alpha
  vec3 specular;       ///< ks
  float shininess;     ///< Blinn–Phong exponent
  vec3 reflectivity;   ///< mirror colour
  uint material_type;  ///< MATERIAL_*
  vec3 transparency;   ///< transmission colour
  float ior;           ///< index of refraction
  vec3 absorption;     ///< Beer absorption per unit length inside
  uint fresnel;        ///< FRESNEL_*
  vec3 eta;            ///< conductor: real part of the complex IOR
  float metallic;
  vec3 k;              ///< conductor: imaginary part (extinction)
  float glossy_sigma;
  vec3 emission;       ///< emitted radiance
  float glossy_exponent; ///< of the Whitted reflection lobe (0: mirror)
  uint diffuse_texture;  ///< TEXTURE_NONE: none (likewise every *_texture)
  uint specular_texture;
  uint emission_texture;
  uint normal_texture;   ///< normal map
  uint bump_texture;
  float bump_scale;      ///< bump height scale
  uint single_sided;     ///< 1: camera rays pass through its triangles' back faces (glTF doubleSided false)
  uint unused1;
  float alpha_cutoff;    ///< 0: opaque, nothing is cut; ALPHA_BLEND: stochastic
  float alpha_factor;    ///< times the diffuse texture's alpha (lib/alpha_mask.glsl)
  uint unused2;
  uint unused3;
};
#ifdef __cplusplus
static_assert(sizeof(MaterialData) == 192 && alignof(MaterialData) == 4);
static_assert(offsetof(MaterialData, ambient) == 0);
static_assert(offsetof(MaterialData, bsdf_type) == 12);
static_assert(offsetof(MaterialData, diffuse) == 16);
static_assert(offsetof(MaterialData, ggx_alpha) == 28);
static_assert(offsetof(MaterialData, specular) == 32);
static_assert(offsetof(MaterialData, shininess) == 44);
static_assert(offsetof(MaterialData, reflectivity) == 48);
static_assert(offsetof(MaterialData, material_type) == 60);
static_assert(offsetof(MaterialData, transparency) == 64);
static_assert(offsetof(MaterialData, ior) == 76);
static_assert(offsetof(MaterialData, absorption) == 80);
static_assert(offsetof(MaterialData, fresnel) == 92);
static_assert(offsetof(MaterialData, eta) == 96);
static_assert(offsetof(MaterialData, metallic) == 108);
static_assert(offsetof(MaterialData, k) == 112);
static_assert(offsetof(MaterialData, glossy_sigma) == 124);
static_assert(offsetof(MaterialData, emission) == 128);
static_assert(offsetof(MaterialData, glossy_exponent) == 140);
static_assert(offsetof(MaterialData, diffuse_texture) == 144);
static_assert(offsetof(MaterialData, specular_texture) == 148);
static_assert(offsetof(MaterialData, emission_texture) == 152);
static_assert(offsetof(MaterialData, normal_texture) == 156);
static_assert(offsetof(MaterialData, bump_texture) == 160);
static_assert(offsetof(MaterialData, bump_scale) == 164);
static_assert(offsetof(MaterialData, single_sided) == 168);
static_assert(offsetof(MaterialData, unused1) == 172);
static_assert(offsetof(MaterialData, alpha_cutoff) == 176);
static_assert(offsetof(MaterialData, alpha_factor) == 180);
static_assert(offsetof(MaterialData, unused2) == 184);
static_assert(offsetof(MaterialData, unused3) == 188);
#endif

/// A light of both integrators (the path tracer samples it as EMITTER_LIGHT).
/// What arrives at distance d from a point or sphere light is intensity /
/// (c0 + c1 d + c2 d^2) (d to the centre); from a spot light the same times
/// its falloff t^falloff_exponent, t = clamp((cos θ - cos_outer) / (cos_inner -
/// cos_outer), 0, 1), θ from the axis; from a point q of an area light it is
/// radiance x area x |cos at q| / (c0 + c1 d + c2 d^2), averaged over the
/// light's samples; from a directional light its irradiance, unattenuated.
struct LightData {
  vec3 position;    ///< the centre; unused by directional
  uint type;        ///< LIGHT_*
  vec3 intensity;   ///< intensity (point, sphere, spot), radiance (quad, disk) or irradiance (directional)
  float radius;     ///< sphere
  vec3 attenuation; ///< c0, c1, c2 (unused by directional)
  float area;       ///< quad, disk
  vec3 edge_u;      ///< quad: edge vector; disk: radius x tangent;
                    ///< spot, directional: unit direction the light travels (spot: the axis)
  float cos_inner;  ///< spot
  vec3 edge_v;      ///< quad: edge vector; disk: radius x bitangent (normal = edge_u x edge_v)
  float cos_outer;  ///< spot
  float falloff_exponent; ///< spot
  uint unused0;
  uint unused1;
  uint unused2;
};
#ifdef __cplusplus
static_assert(sizeof(LightData) == 96 && alignof(LightData) == 4);
static_assert(offsetof(LightData, position) == 0);
static_assert(offsetof(LightData, type) == 12);
static_assert(offsetof(LightData, intensity) == 16);
static_assert(offsetof(LightData, radius) == 28);
static_assert(offsetof(LightData, attenuation) == 32);
static_assert(offsetof(LightData, area) == 44);
static_assert(offsetof(LightData, edge_u) == 48);
static_assert(offsetof(LightData, cos_inner) == 60);
static_assert(offsetof(LightData, edge_v) == 64);
static_assert(offsetof(LightData, cos_outer) == 76);
static_assert(offsetof(LightData, falloff_exponent) == 80);
static_assert(offsetof(LightData, unused0) == 84);
static_assert(offsetof(LightData, unused1) == 88);
static_assert(offsetof(LightData, unused2) == 92);
#endif

/// One analytic shape's parameters in its object space (SHAPE_* says which p* count).
struct ShapeData {
  uint type; ///< SHAPE_*
  uint unused0;
  uint unused1;
  uint unused2;
  vec4 p0;
  vec4 p1;
  vec4 p2;
};
#ifdef __cplusplus
static_assert(sizeof(ShapeData) == 64 && alignof(ShapeData) == 4);
static_assert(offsetof(ShapeData, type) == 0);
static_assert(offsetof(ShapeData, unused0) == 4);
static_assert(offsetof(ShapeData, unused1) == 8);
static_assert(offsetof(ShapeData, unused2) == 12);
static_assert(offsetof(ShapeData, p0) == 16);
static_assert(offsetof(ShapeData, p1) == 32);
static_assert(offsetof(ShapeData, p2) == 48);
#endif

/// A shape or a mesh placed in the world. Matrices are 3x4, stored as rows:
/// world = (dot(row0, p), dot(row1, p), dot(row2, p)) for p = (x, y, z, 1).
struct InstanceData {
  vec4 object_to_world[3];
  vec4 world_to_object[3];
  uint type;     ///< INSTANCE_SHAPE or INSTANCE_MESH
  uint index;    ///< into shapes[] or meshes[]
  uint material; ///< into materials[]
  uint motion;   ///< into motions[], or MOTION_NONE
};
#ifdef __cplusplus
static_assert(sizeof(InstanceData) == 112 && alignof(InstanceData) == 4);
static_assert(offsetof(InstanceData, object_to_world) == 0);
static_assert(offsetof(InstanceData, world_to_object) == 48);
static_assert(offsetof(InstanceData, type) == 96);
static_assert(offsetof(InstanceData, index) == 100);
static_assert(offsetof(InstanceData, material) == 104);
static_assert(offsetof(InstanceData, motion) == 108);
#endif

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
#ifdef __cplusplus
static_assert(sizeof(MotionData) == 160 && alignof(MotionData) == 4);
static_assert(offsetof(MotionData, translation) == 0);
static_assert(offsetof(MotionData, rotation) == 32);
static_assert(offsetof(MotionData, stretch0) == 64);
static_assert(offsetof(MotionData, stretch1) == 112);
#endif

/// A mesh's place in the BLAS, triangle, attribute and colour arrays.
struct MeshData {
  uint first_node;     ///< its BLAS root in blas[] (a Bvh4Node, never a leaf)
  uint first_triangle; ///< in triangles[] and the attributes
  uint triangle_count;
  uint has_normals;    ///< 1 when it has vertex normals
  vec4 bounds_min;     ///< xyz: object-space bounds (the `bounds` view draws these)
  vec4 bounds_max;
  /// its first triangle's TriangleColors entry (triangle i of the mesh, in
  /// leaf order, at first_color + i - first_triangle), or VERTEX_COLORS_NONE
  uint first_color;
  uint unused0;
  uint unused1;
  uint unused2;
};
#ifdef __cplusplus
static_assert(sizeof(MeshData) == 64 && alignof(MeshData) == 4);
static_assert(offsetof(MeshData, first_node) == 0);
static_assert(offsetof(MeshData, first_triangle) == 4);
static_assert(offsetof(MeshData, triangle_count) == 8);
static_assert(offsetof(MeshData, has_normals) == 12);
static_assert(offsetof(MeshData, bounds_min) == 16);
static_assert(offsetof(MeshData, bounds_max) == 32);
static_assert(offsetof(MeshData, first_color) == 48);
static_assert(offsetof(MeshData, unused0) == 52);
static_assert(offsetof(MeshData, unused1) == 56);
static_assert(offsetof(MeshData, unused2) == 60);
#endif

/// A BVH node holding both children's bounds (Aila and Laine, "Understanding
/// the Efficiency of Ray Traversal on GPUs", HPG 2009; tinybvh's BVH_GPU).
/// For each child: count 0 means an inner node at `index` (within the same
/// tree); count > 0 means a leaf of primitives [index, index + count)
/// (instances for the TLAS, triangles for a BLAS).
struct BvhNode {
  vec3 left_min;
  uint left_index;
  vec3 left_max;
  uint left_count;
  vec3 right_min;
  uint right_index;
  vec3 right_max;
  uint right_count;
};
#ifdef __cplusplus
static_assert(sizeof(BvhNode) == 64 && alignof(BvhNode) == 4, "a BVH node is one 64-byte cache line");
static_assert(offsetof(BvhNode, left_min) == 0);
static_assert(offsetof(BvhNode, left_index) == 12);
static_assert(offsetof(BvhNode, left_max) == 16);
static_assert(offsetof(BvhNode, left_count) == 28);
static_assert(offsetof(BvhNode, right_min) == 32);
static_assert(offsetof(BvhNode, right_index) == 44);
static_assert(offsetof(BvhNode, right_max) == 48);
static_assert(offsetof(BvhNode, right_count) == 60);
#endif

/// Bvh4Node's size and the encoding of its child refs.
VKRAY_CONST uint BVH4_NODE_TEXELS = 7u;
VKRAY_CONST uint BVH4_LEAF_BIT = 0x80000000u;
VKRAY_CONST uint BVH4_COUNT_SHIFT = 25u;
VKRAY_CONST uint BVH4_COUNT_MASK = 63u;      ///< a leaf holds at most 63 triangles
VKRAY_CONST uint BVH4_FIRST_MASK = 0x01ffffffu; ///< the scene's triangles: fewer than 2^25
VKRAY_CONST uint BVH4_EMPTY = BVH4_LEAF_BIT;

/// A 4-wide BLAS node (Wald, Benthin and Boulos, "Getting Rid of Packets",
/// IRT 2008; Embree's BVH4 from BVH2), collapsed from the binary SAH tree by
/// bvh::Bvh4LayoutWriter: four child boxes, one texel per slab side and
/// axis (SoA), so that a ray tests all four with vector operations
/// (slab_test4, lib/bvh.glsl), then a texel of child refs. child[i] is an
/// inner node's index in blas[] (no BVH4_LEAF_BIT), or with BVH4_LEAF_BIT a
/// leaf of (ref >> BVH4_COUNT_SHIFT) & BVH4_COUNT_MASK triangles from
/// ref & BVH4_FIRST_MASK. An empty slot is BVH4_EMPTY (a leaf of no triangle)
/// with a box that is a point at FLT_MAX. 7 texels (SPEC_NODE_TEXELS). The
/// TLAS stays binary (BvhNode).
struct Bvh4Node {
  vec4 min_x;
  vec4 max_x;
  vec4 min_y;
  vec4 max_y;
  vec4 min_z;
  vec4 max_z;
  uint child[4];
};
#ifdef __cplusplus
static_assert(sizeof(Bvh4Node) == 16 * BVH4_NODE_TEXELS && alignof(Bvh4Node) == 4);
static_assert(offsetof(Bvh4Node, min_x) == 0);
static_assert(offsetof(Bvh4Node, max_x) == 16);
static_assert(offsetof(Bvh4Node, min_y) == 32);
static_assert(offsetof(Bvh4Node, max_y) == 48);
static_assert(offsetof(Bvh4Node, min_z) == 64);
static_assert(offsetof(Bvh4Node, max_z) == 80);
static_assert(offsetof(Bvh4Node, child) == 96);
static_assert((BVH4_COUNT_MASK << BVH4_COUNT_SHIFT | BVH4_FIRST_MASK) == ~BVH4_LEAF_BIT);
#endif

/// A triangle's vertices in object space; w unused.
struct TriangleData {
  vec4 v0;
  vec4 v1;
  vec4 v2;
};
#ifdef __cplusplus
static_assert(sizeof(TriangleData) == 48 && alignof(TriangleData) == 4);
static_assert(offsetof(TriangleData, v0) == 0);
static_assert(offsetof(TriangleData, v1) == 16);
static_assert(offsetof(TriangleData, v2) == 32);
#endif

/// A triangle's vertex normals and uvs (u_i, v_i at vertex i). Normals are
/// zero when the mesh has none.
struct TriangleAttributes {
  vec3 n0;
  float u0;
  vec3 n1;
  float v0;
  vec3 n2;
  float u1;
  float v1;
  float u2;
  float v2;
  uint unused0;
};
#ifdef __cplusplus
static_assert(sizeof(TriangleAttributes) == 64 && alignof(TriangleAttributes) == 4);
static_assert(offsetof(TriangleAttributes, n0) == 0);
static_assert(offsetof(TriangleAttributes, u0) == 12);
static_assert(offsetof(TriangleAttributes, n1) == 16);
static_assert(offsetof(TriangleAttributes, v0) == 28);
static_assert(offsetof(TriangleAttributes, n2) == 32);
static_assert(offsetof(TriangleAttributes, u1) == 44);
static_assert(offsetof(TriangleAttributes, v1) == 48);
static_assert(offsetof(TriangleAttributes, u2) == 52);
static_assert(offsetof(TriangleAttributes, v2) == 56);
static_assert(offsetof(TriangleAttributes, unused0) == 60);
#endif

/// A triangle's vertex colours, linear RGBA (alpha kept for alpha masks),
/// in the order of its TriangleData vertices.
struct TriangleColors {
  vec4 c0;
  vec4 c1;
  vec4 c2;
};
#ifdef __cplusplus
static_assert(sizeof(TriangleColors) == 48 && alignof(TriangleColors) == 4);
static_assert(offsetof(TriangleColors, c0) == 0);
static_assert(offsetof(TriangleColors, c1) == 16);
static_assert(offsetof(TriangleColors, c2) == 32);
#endif

/// One thing next-event estimation may pick, with probability in proportion
/// to its power (an emissive triangle or shape: pi x emission x area; a
/// light of `lights`: its power, see host/render/scene_emitters.h).
struct EmitterData {
  uint type;      ///< EMITTER_*
  uint index;     ///< the instance (EMITTER_SHAPE, EMITTER_TRIANGLE) or the light (EMITTER_LIGHT)
  uint triangle;  ///< EMITTER_TRIANGLE: the triangle of the mesh
  uint by_area;   ///< 1: a sphere scaled non-uniformly (an ellipsoid), sampled by area, not by its cone
  float probability; ///< of picking it
  float cdf;         ///< up to and including it
  float area;        ///< in world space
  uint unused1;
};
#ifdef __cplusplus
static_assert(sizeof(EmitterData) == 32 && alignof(EmitterData) == 4);
static_assert(offsetof(EmitterData, type) == 0);
static_assert(offsetof(EmitterData, index) == 4);
static_assert(offsetof(EmitterData, triangle) == 8);
static_assert(offsetof(EmitterData, by_area) == 12);
static_assert(offsetof(EmitterData, probability) == 16);
static_assert(offsetof(EmitterData, cdf) == 20);
static_assert(offsetof(EmitterData, area) == 24);
static_assert(offsetof(EmitterData, unused1) == 28);
#endif

/// Everything per scene that is not an array.
struct SceneGlobals {
  CameraData camera;
  vec4 background_a;  ///< rgb: constant colour, or the gradient's top colour
  vec4 background_b;  ///< rgb: the gradient's bottom colour
  vec4 ambient_light; ///< rgb
  uint width;
  uint height;
  uint background_type; ///< BACKGROUND_*
  uint seed;
  /// the instances in the TLAS, instances[0, instance_count), in its leaf order
  uint instance_count;
  uint light_count;
  uint material_count;
  uint triangle_count;
  uint spp;           ///< samples per pixel of the render (1: pixel centres)
  uint max_depth;
  uint aa;            ///< AA_*
  uint pixel_filter;  ///< PIXEL_FILTER_*
  uint light_samples;  ///< shadow samples per light (0: every light a point)
  uint glossy_samples; ///< glossy samples of a camera hit (0: mirrors)
  uint textures_on;    ///< 1 when textures are on
  uint background_texture; ///< TEXTURE_NONE: none
  float shadow_epsilon;
  float heatmap_scale; ///< heatmap full scale in nodes
  float filter_radius; ///< in pixels
  float filter_sigma;  ///< Gaussian filter
  float shutter_open;
  float shutter_close; ///< equal to shutter_open: no motion blur
  /// unbounded instances (planes), after the TLAS's: instances[instance_count,
  /// instance_count + unbounded_count), tested by every query beside the BVH
  uint unbounded_count;
  uint unused1;
  uint emitter_count;
  uint rr_depth;           ///< Russian roulette from this depth
  uint sample_environment; ///< 1 when an image environment is sampled
  /// Whitted: 1 shades hits from inside a transmissive material too (ambient
  /// and lights, as the CENG795 ray tracer shades every hit); 0 leaves them
  /// unshaded (RenderSettings::shade_exits)
  uint shade_exits;
  float radiance_clamp;    ///< 0: none
  uint unused3;
  uvec2 counters_address;   ///< of the counters (BINDING_COUNTERS; lib/lane_counters.glsl)
  uvec2 blas_address;       ///< device address (lo, hi) of the BLAS nodes
  uvec2 triangles_address;  ///< of the TriangleData
  uvec2 attributes_address; ///< of the TriangleAttributes
  uvec2 colors_address;     ///< of the TriangleColors
  // the small arrays too, by device address: lavapipe loads a storage
  // buffer's element lane by lane, each behind a bounds check and a branch,
  // and a device address with one gather (bench/README.md, issue 13)
  uvec2 tlas_address;              ///< of the TLAS nodes (BvhNode)
  uvec2 instances_address;         ///< of the InstanceData
  uvec2 shapes_address;            ///< of the ShapeData
  uvec2 meshes_address;            ///< of the MeshData
  uvec2 materials_address;         ///< of the MaterialData
  uvec2 lights_address;            ///< of the LightData
  uvec2 motions_address;           ///< of the MotionData
  uvec2 emitters_address;          ///< of the EmitterData
  uvec2 instance_emitters_address; ///< of each instance's first emitter (uint)
  uvec2 texels_address;           ///< of the texel words (texture_layout.h)
  uvec2 textures_address;         ///< of the TextureData table (texture_layout.h)
};
#ifdef __cplusplus
static_assert(sizeof(SceneGlobals) == 376 && alignof(SceneGlobals) == 4);
static_assert(offsetof(SceneGlobals, camera) == 0);
static_assert(offsetof(SceneGlobals, background_a) == 80);
static_assert(offsetof(SceneGlobals, background_b) == 96);
static_assert(offsetof(SceneGlobals, ambient_light) == 112);
static_assert(offsetof(SceneGlobals, width) == 128);
static_assert(offsetof(SceneGlobals, height) == 132);
static_assert(offsetof(SceneGlobals, background_type) == 136);
static_assert(offsetof(SceneGlobals, seed) == 140);
static_assert(offsetof(SceneGlobals, instance_count) == 144);
static_assert(offsetof(SceneGlobals, light_count) == 148);
static_assert(offsetof(SceneGlobals, material_count) == 152);
static_assert(offsetof(SceneGlobals, triangle_count) == 156);
static_assert(offsetof(SceneGlobals, spp) == 160);
static_assert(offsetof(SceneGlobals, max_depth) == 164);
static_assert(offsetof(SceneGlobals, aa) == 168);
static_assert(offsetof(SceneGlobals, pixel_filter) == 172);
static_assert(offsetof(SceneGlobals, light_samples) == 176);
static_assert(offsetof(SceneGlobals, glossy_samples) == 180);
static_assert(offsetof(SceneGlobals, textures_on) == 184);
static_assert(offsetof(SceneGlobals, background_texture) == 188);
static_assert(offsetof(SceneGlobals, shadow_epsilon) == 192);
static_assert(offsetof(SceneGlobals, heatmap_scale) == 196);
static_assert(offsetof(SceneGlobals, filter_radius) == 200);
static_assert(offsetof(SceneGlobals, filter_sigma) == 204);
static_assert(offsetof(SceneGlobals, shutter_open) == 208);
static_assert(offsetof(SceneGlobals, shutter_close) == 212);
static_assert(offsetof(SceneGlobals, unbounded_count) == 216);
static_assert(offsetof(SceneGlobals, unused1) == 220);
static_assert(offsetof(SceneGlobals, emitter_count) == 224);
static_assert(offsetof(SceneGlobals, rr_depth) == 228);
static_assert(offsetof(SceneGlobals, sample_environment) == 232);
static_assert(offsetof(SceneGlobals, shade_exits) == 236);
static_assert(offsetof(SceneGlobals, radiance_clamp) == 240);
static_assert(offsetof(SceneGlobals, unused3) == 244);
static_assert(offsetof(SceneGlobals, counters_address) == 248);
static_assert(offsetof(SceneGlobals, blas_address) == 256);
static_assert(offsetof(SceneGlobals, triangles_address) == 264);
static_assert(offsetof(SceneGlobals, attributes_address) == 272);
static_assert(offsetof(SceneGlobals, colors_address) == 280);
static_assert(offsetof(SceneGlobals, tlas_address) == 288);
static_assert(offsetof(SceneGlobals, instances_address) == 296);
static_assert(offsetof(SceneGlobals, shapes_address) == 304);
static_assert(offsetof(SceneGlobals, meshes_address) == 312);
static_assert(offsetof(SceneGlobals, materials_address) == 320);
static_assert(offsetof(SceneGlobals, lights_address) == 328);
static_assert(offsetof(SceneGlobals, motions_address) == 336);
static_assert(offsetof(SceneGlobals, emitters_address) == 344);
static_assert(offsetof(SceneGlobals, instance_emitters_address) == 352);
static_assert(offsetof(SceneGlobals, texels_address) == 360);
static_assert(offsetof(SceneGlobals, textures_address) == 368);
#endif

/// Per dispatch: a range of a band's pixels and a range of samples. The
/// band's pixels are numbered row-major from its origin, pixel i at
/// (region_origin.x + i % region_width, region_origin.y + i / region_width).
struct PushConstants {
  uvec2 region_origin; ///< x0, y0 of the band, in pixels
  uint region_width;   ///< the band's width in pixels
  uint work_counter;   ///< counters[] slot the subgroups take runs from (COUNTER_WORK_FIRST + k)
  uint first_sample;
  uint sample_count;
  uint pixel_begin;    ///< the dispatch's pixels: [pixel_begin, pixel_begin + pixel_count)
  uint pixel_count;
};
#ifdef __cplusplus
static_assert(sizeof(PushConstants) == 32 && alignof(PushConstants) == 4);
static_assert(offsetof(PushConstants, region_origin) == 0);
static_assert(offsetof(PushConstants, region_width) == 8);
static_assert(offsetof(PushConstants, work_counter) == 12);
static_assert(offsetof(PushConstants, first_sample) == 16);
static_assert(offsetof(PushConstants, sample_count) == 20);
static_assert(offsetof(PushConstants, pixel_begin) == 24);
static_assert(offsetof(PushConstants, pixel_count) == 28);
#endif

VKRAY_END_NAMESPACE

#endif
