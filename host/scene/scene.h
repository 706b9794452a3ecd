// scene.h — the scene model every importer fills and every back end reads.
//
// Flat structs in vectors, linked by int32 indices (-1 = none), after
// yocto-gl's scene. Nothing here knows which file format a scene came from.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "scene/tone_map_settings.h"

namespace vkray {

inline constexpr int32_t invalid_id = -1;

// ---- Animation -----------------------------------------------------------------

/// How a key goes on to the next one: linearly (lerp, or slerp for a
/// rotation), or holding its value until the next key (glTF's STEP).
enum class KeyInterpolation { linear, step };

/// One animated property: keys at increasing times (seconds), each with a
/// value and the interpolation of the segment that starts at it. Before
/// the first key the first value holds, after the last the last.
struct KeyChannel {
  std::vector<float> times;
  std::vector<glm::vec4> values; ///< translation, scale: x, y, z; rotation: unit quaternion x, y, z, w
  std::vector<KeyInterpolation> interpolation;
  bool empty() const { return times.empty(); }
};

/// A keyframed transform T(t) R(t) S(t), interpolated as motion blur
/// interpolates (host/core/motion.h): translation and scale lerped, the
/// rotation slerped, each consecutive pair of quaternions on the shorter
/// arc. An empty channel is its rest value (0, the identity, 1).
struct TransformKeys {
  KeyChannel translation, rotation, scale;
};

/// One level of an animated placement: a fixed matrix, or keyed TRS.
/// A placement is a list of levels, outermost first, multiplied in order
/// (world = levels[0] levels[1] ...); scene/animation.h evaluates it.
struct AnimationLevel {
  glm::mat4 matrix{1.0f};    ///< the level's transform when `keys` is invalid_id
  int32_t keys = invalid_id; ///< index into Scene::transform_keys
};

// ---- Camera ----------------------------------------------------------------

/// How the film is sized, and the projection: `fov`, `focal_length` and
/// `window` are perspective (a pinhole or a thin lens), `orthographic` is not.
enum class CameraModel { fov, focal_length, window, orthographic };
/// Which film axis sensor_width_mm spans, as Blender's "sensor fit".
enum class SensorFit { automatic, horizontal, vertical };

/// A camera looking along `forward`: a pinhole (perspective), or parallel
/// rays from a film rectangle (orthographic).
struct Camera {
  glm::vec3 position{0, 0, 0};
  glm::vec3 forward{0, 0, -1}; ///< unit
  glm::vec3 up{0, 1, 0};       ///< need not be orthogonal to forward
  CameraModel model = CameraModel::fov;
  float fov_y_degrees = 45;   ///< CameraModel::fov: vertical field of view
  float focal_length_mm = 50; ///< CameraModel::focal_length
  float sensor_width_mm = 36; ///< CameraModel::focal_length
  SensorFit sensor_fit = SensorFit::automatic;
  /// The image's left, right, bottom and top edges, in the camera's right
  /// and up directions (right = forward x up):
  ///  - CameraModel::window: on the plane at distance 1 along `forward`
  ///    (glFrustum's parameters over the near distance; CENG795's NearPlane /
  ///    NearDistance). An off-centre window is an asymmetric frustum.
  ///  - CameraModel::orthographic: in world units on the plane through
  ///    `position` perpendicular to `forward`, the film the parallel rays
  ///    leave along `forward` (glTF: -xmag, xmag, -ymag, ymag). What lies
  ///    behind the plane is not seen; nothing in front of it is clipped.
  /// left > right (or bottom > top) mirrors the image. The pixels take the
  /// window's aspect whatever the image's.
  glm::vec4 window{-1, 1, -1, 1};
  /// Thin lens: 0 is a pinhole; else depth of field, sharp at focus_distance.
  /// Orthographic: a telecentric lens, the disk around each film point.
  float aperture_radius = 0;
  /// Distance along `forward` of the plane in focus (orthographic: from the
  /// film plane); nullopt focuses on the surface under the image centre
  /// (autofocus).
  std::optional<float> focus_distance;
  /// Keyframed placement (empty: none): at time t the camera stands at
  /// world(t)'s origin looking down its -z with its +y up
  /// (scene/animation.h pose_scene); the fields above then hold time 0's.
  std::vector<AnimationLevel> animation;
};


// ---- Appearance --------------------------------------------------------------

/// Blinn–Phong material (Whitted integrator).
enum class MaterialType { phong, dielectric, conductor };
enum class FresnelMode { exact, schlick };
/// Coverage, as glTF 2.0's alphaMode (section 3.9.4): opaque ignores alpha;
/// mask makes a surface where alpha >= alpha_cutoff and a hole elsewhere;
/// blend keeps the surface for a ray with probability alpha (stochastic
/// transparency), so that on average it covers alpha of what lies behind.
enum class AlphaMode { opaque, mask, blend };

/// The path tracer's BSDF models (shaders/shared/bsdf_layout.h BSDF_*);
/// automatic: Lambert for phong, the (rough) dielectric, the GGX conductor.
enum class PathBsdf {
  automatic, lambert, glossy, phong, blinn_phong, conductor, dielectric, rough_dielectric,
  metallic_roughness
};

/// Whitted material: Blinn–Phong local shading plus mirror reflection and
/// refraction, weighted by colours (phong) or by Fresnel (dielectric, conductor).
struct Material {
  std::string name;
  MaterialType type = MaterialType::phong;
  glm::vec3 ambient{0, 0, 0};  ///< multiplies the scene's ambient light
  glm::vec3 diffuse{0.8f, 0.8f, 0.8f};
  glm::vec3 specular{0, 0, 0};
  float shininess = 32;
  glm::vec3 reflectivity{0, 0, 0}; ///< mirror colour
  glm::vec3 transparency{0, 0, 0}; ///< transmission colour (phong); dielectrics transmit 1 - F
  float ior = 1.5f;                ///< index of refraction inside
  glm::vec3 absorption{0, 0, 0};   ///< Beer's law, per unit length inside
  FresnelMode fresnel = FresnelMode::exact;
  glm::vec3 eta{0.2f, 0.92f, 1.1f}; ///< conductor complex IOR, real part (default: gold-ish)
  glm::vec3 k{3.9f, 2.45f, 2.14f};  ///< conductor complex IOR, imaginary part
  /// Phong exponent of the glossy reflection lobe around the mirror
  /// direction; 0 is a perfect mirror.
  float glossiness = 0;
  glm::vec3 emission{0, 0, 0}; ///< emitted radiance, added where the surface is seen
  // texture slots: indices into Scene::textures, invalid_id for none
  int32_t diffuse_texture = invalid_id;  ///< replaces `diffuse` (metallic_roughness: multiplies it)
  /// replaces `specular`; metallic_roughness: glTF's metallic-roughness
  /// texture (green multiplies `roughness`, blue `metallic`)
  int32_t specular_texture = invalid_id;
  int32_t emission_texture = invalid_id; ///< multiplies `emission`
  int32_t normal_texture = invalid_id;   ///< tangent-space normal map
  int32_t bump_texture = invalid_id;     ///< height map (its red channel)
  float bump_scale = 1;                  ///< height of the bump map's 1
  // coverage: alpha = `alpha` x the diffuse texture's alpha at the hit (triangle meshes)
  AlphaMode alpha_mode = AlphaMode::opaque;
  float alpha = 1;           ///< coverage factor (glTF: baseColorFactor's alpha)
  float alpha_cutoff = 0.5f; ///< mask: the least alpha that is surface (glTF's default 0.5)
  /// false: camera rays do not see the back faces of its triangles (glTF
  /// doubleSided false; the front is the counter-clockwise side in object
  /// space). Secondary and shadow rays see both sides.
  bool double_sided = true;
  // path tracer
  PathBsdf bsdf = PathBsdf::automatic; ///< the BSDF model; automatic follows `type`
  float roughness = 0;                 ///< microfacet roughness r (GGX alpha = r^2)
  float metallic = 0;                  ///< metallic_roughness
  float sigma = 0;                     ///< glossy: the probability of a mirror bounce
};

enum class LightType { point, sphere, quad, disk, spot, directional };

/// A light of both integrators. Point, sphere and spot lights have an
/// intensity; quad and disk area lights a radiance (emitted on both sides);
/// a directional light an irradiance (on a surface facing it).
struct Light {
  LightType type = LightType::point;
  glm::vec3 position{0, 0, 0};  ///< the centre (not used by directional)
  glm::vec3 intensity{1, 1, 1}; ///< point, sphere, spot: intensity; quad, disk: radiance; directional: irradiance
  glm::vec3 attenuation{0, 0, 1}; ///< c0, c1, c2; default inverse square
  float radius = 0;             ///< sphere, disk
  glm::vec3 edge_u{1, 0, 0};    ///< quad: the full edges through the centre
  glm::vec3 edge_v{0, 0, 1};
  glm::vec3 normal{0, -1, 0};   ///< disk
  // spot and directional
  glm::vec3 direction{0, -1, 0}; ///< unit; the way the light travels (spot: the cone's axis)
  /// Spot falloff: t = clamp((cos θ - cos_outer) / (cos_inner - cos_outer), 0, 1),
  /// scaled by t^spot_exponent (glTF: 2, CENG795: 4); full intensity inside the inner cone.
  float cos_inner = 0.9238795f;  ///< cos 22.5 degrees
  float cos_outer = 0.7071068f;  ///< cos 45 degrees
  float spot_exponent = 2;
};

// ---- Textures ------------------------------------------------------------------

enum class TextureType { image, checker, noise };
enum class TextureWrap { repeat, clamp, mirror };
enum class TextureFilter { nearest, bilinear };
enum class TextureSpace { uv, object };
enum class NoiseMode { perlin, turbulence, vein };

/// A texture a material slot or the background reads.
struct Texture {
  std::string name;
  TextureType type = TextureType::image;
  // image
  std::string file;                   ///< path as resolved by the importer
  /// An image embedded in the scene file (glTF data URI or buffer view): its
  /// encoded bytes (PNG, JPEG); `file` then only names it in messages.
  std::vector<unsigned char> embedded;
  /// Where the scene file names the image, for messages: "scene.json:
  /// textures.wood.file", "scene.xml:12: Scene/Textures/Images/Image[id=1]";
  /// an error decoding it at compile time starts with it. Empty: none known.
  std::string origin;
  TextureWrap wrap = TextureWrap::repeat; ///< of u (glTF wrapS), and of v unless wrap_v says
  std::optional<TextureWrap> wrap_v;      ///< of v (glTF wrapT) where it differs from u's
  TextureFilter filter = TextureFilter::bilinear;
  bool srgb = true;                   ///< colour data (false for normal and bump maps)
  // checker and noise
  float scale = 1;
  glm::vec3 color_a{0, 0, 0}, color_b{1, 1, 1};
  TextureSpace space = TextureSpace::uv;
  NoiseMode noise = NoiseMode::perlin;
  uint32_t octaves = 7;
  float vein_strength = 10;
};

enum class BackgroundType { constant, gradient, image };
enum class BackgroundMapping { screen, latlong };
struct Background {
  BackgroundType type = BackgroundType::constant;
  glm::vec3 color{0, 0, 0};  ///< constant colour
  glm::vec3 top{0, 0, 0};    ///< gradient: colour looking straight up (+y)
  glm::vec3 bottom{0, 0, 0}; ///< gradient: colour looking straight down
  int32_t texture = invalid_id; ///< image: index into Scene::textures
  BackgroundMapping mapping = BackgroundMapping::screen;
};

// ---- Geometry ----------------------------------------------------------------

enum class ShapeType { sphere, box, quad, disk, cylinder, cone, torus, mesh, plane };

/// One shape placed in the world: an instance of an analytic shape, or of a
/// mesh (many shapes may share one mesh). Parameters are in object space;
/// `transform` takes object space to world space. Which fields count depends
/// on `type` (canonical forms as in shaders/shared/scene_layout.h SHAPE_*).
struct Shape {
  ShapeType type = ShapeType::sphere;
  int32_t material = invalid_id;    ///< index into Scene::materials
  glm::mat4 transform{1.0f};        ///< object to world
  // sphere
  glm::vec3 center{0, 0, 0};
  float radius = 1;                 ///< sphere, disk, cylinder; cone: base radius
  // box
  glm::vec3 min{0, 0, 0}, max{0, 0, 0};
  // quad: corner + s * edge_u + t * edge_v, s, t in [0, 1]; normal along edge_u x edge_v
  glm::vec3 corner{0, 0, 0}, edge_u{1, 0, 0}, edge_v{0, 1, 0};
  // disk (plane y = 0, normal +y)
  float inner_radius = 0;
  // cylinder and cone (axis +y from y = 0 to y = height)
  float height = 1;
  float top_radius = 0;             ///< cone: radius at y = height (0: a full cone)
  bool capped = true;
  // torus (around the y axis)
  float major_radius = 1, minor_radius = 0.25f;
  // plane: the infinite plane through `point` with normal `normal` (nonzero;
  // its length does not count); it bounds nothing and emits nothing
  glm::vec3 point{0, 0, 0}, normal{0, 1, 0};
  // mesh
  int32_t mesh = invalid_id;        ///< index into Scene::meshes
  // motion over time [0, 1]: the object-to-world transform at time 1 (at
  // time 0 it is `transform`), and a velocity in world units per unit time
  std::optional<glm::mat4> transform_end;
  glm::vec3 velocity{0, 0, 0};
  /// Keyframed placement (empty: none), object to world, instead of
  /// `transform` (which then holds time 0's); no transform_end nor
  /// velocity with it. Resolved per frame by scene/animation.h pose_scene.
  std::vector<AnimationLevel> animation;
};

/// An indexed triangle mesh in its object space.
struct Mesh {
  std::string name;                  ///< for messages: the file or the scene's name for it
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;    ///< per vertex, or empty (face normals are used)
  std::vector<glm::vec2> uvs;        ///< per vertex, or empty
  /// Per vertex linear RGBA, or empty. The colour interpolated at a hit
  /// multiplies the material's diffuse (base) colour, after its texture (glTF
  /// COLOR_0 semantics); alpha is kept for alpha masks and not used yet.
  std::vector<glm::vec4> colors;
  std::vector<glm::uvec3> triangles; ///< indices into positions, checked on load
  /// The crease angle smooth_normals() computed `normals` with (180: none), if
  /// it did; `vkray convert` writes the "smooth_normals" key, not the normals.
  std::optional<float> smooth_crease_degrees;
};

// ---- Render settings -----------------------------------------------------------

enum class Integrator { whitted, normals, heatmap, bounds, path };
enum class AaMode { jitter, grid, none };
enum class PixelFilter { box, tent, gaussian };
/// An auxiliary image for denoisers (shaders/lib/aov.glsl), written beside
/// the render as STEM.NAME.exr.
enum class Aov { albedo, normal, depth };

struct RenderSettings {
  uint32_t width = 512;
  uint32_t height = 512;
  uint32_t spp = 1;        ///< samples per pixel; 1 samples pixel centres
  uint32_t max_depth = 5;  ///< ray depth (used by recursive integrators)
  Integrator integrator = Integrator::whitted;
  uint32_t seed = 0;
  float shadow_epsilon = 1e-4f; ///< shadow rays start this far along the normal
  /// Whitted: shade (ambient and lights) the hits of rays leaving a
  /// transmissive material from inside, as the CENG795 ray tracer shades
  /// every hit; by default such points, inside the medium, get no direct shading.
  bool shade_exits = false;
  // distribution ray tracing (Cook, Porter and Carpenter 1984)
  AaMode aa = AaMode::jitter;
  PixelFilter filter = PixelFilter::box;
  std::optional<float> filter_radius; ///< pixels; default box 0.5, tent 1, gaussian 1.5
  float gaussian_sigma = 0.5f;        ///< pixels
  uint32_t light_samples = 1;  ///< shadow samples per light and shading point; 0: point lights
  uint32_t glossy_samples = 1; ///< lobe samples at a camera ray's glossy hit; 0: mirrors
  bool depth_of_field = true;  ///< false renders a pinhole whatever the aperture
  float shutter_open = 0, shutter_close = 1;
  bool motion_blur = true;     ///< false renders every ray at shutter_open
  /// Frames per second of an animation (vkray render --frames, --fps):
  /// frame f is at time f / fps, and shutter time 0 to 1 spans one frame.
  float fps = 24;
  bool textures = true;        ///< false leaves the texture slots and background images unread
  // path tracer
  uint32_t rr_depth = 3;       ///< Russian roulette from this path depth on
  float clamp = 0;             ///< radiance clamp per sample; 0: none
  std::vector<Aov> aovs;       ///< AOVs to write, in the order given, each once; empty: none
  /// How 8-bit outputs are tone mapped (EXR stays linear); the command
  /// line's --tonemap, --exposure, --key, --burn and --gamma override it.
  ToneMapSettings tone_map;
  bool nee = true;             ///< next-event estimation (CENG795 NextEventEstimation); --no-nee overrides
  bool mis = true;             ///< MIS of NEE and BSDF samples; --no-mis overrides
  bool rr = true;              ///< Russian roulette (CENG795 RussianRoulette); --no-rr overrides
};

/// A camera a scene file defines, for `--camera NAME|INDEX` (glTF cameras,
/// CENG795 cameras).
struct NamedCamera {
  std::string name;     ///< the file's name for it; may be empty
  Camera camera;
  std::string unusable; ///< why it cannot be rendered ("is placed by no node ..."); empty: it can
  /// Render settings of this camera's own (a CENG795 camera gives its size,
  /// samples, tone mapping and renderer); unset: the scene's settings.
  std::optional<RenderSettings> settings;
  /// The image this camera asks for (a CENG795 ImageName), relative to the
  /// working directory; empty: none. `vkray render -o` wins.
  std::string output;
  /// The tone-mapped 8-bit image written beside an EXR `output` (a CENG795
  /// HDR homework: the EXR and its Photographic PNG); empty: none.
  std::string tone_mapped_output;
};

// ---- Scene -------------------------------------------------------------------

struct Scene {
  Camera camera; ///< the camera rendered
  /// Every camera the file defines, by index (glTF, CENG795); empty for
  /// formats with one camera. select_camera() copies one into `camera` (and
  /// its settings and output, where it has its own).
  std::vector<NamedCamera> cameras;
  /// `vkray render` renders every camera of `cameras` unless --camera picks
  /// one (CENG795: the course renders each camera to its ImageName); false:
  /// the first a node places (glTF; `--camera all` renders them all).
  bool render_all_cameras = false;
  Background background;
  glm::vec3 ambient_light{1, 1, 1};
  std::vector<Material> materials;
  std::vector<Light> lights;
  std::vector<Texture> textures;
  std::vector<Shape> shapes;
  std::vector<Mesh> meshes;
  /// The keyframed transforms Shape::animation and Camera::animation name.
  std::vector<TransformKeys> transform_keys;
  RenderSettings settings;
  /// The image the scene file asks for (CS488's gr.render file name),
  /// relative to the working directory; empty: none. `vkray render -o` wins.
  std::string output;
  /// The tone-mapped 8-bit image written beside an EXR `output`, as
  /// NamedCamera::tone_mapped_output; empty: none.
  std::string tone_mapped_output;
};

/// Makes scene.cameras[i] the rendered camera, `choice` being its index i or
/// its name; a scene of one camera (no `cameras`) takes index 0. Throws
/// InputError "--camera CHOICE: ..." naming the cameras there are when none
/// matches or the match is unusable.
void select_camera(Scene& scene, const std::string& choice);
/// The camera select_camera() would make the rendered one, the scene left as
/// it is; throws as it does.
const Camera& chosen_camera(const Scene& scene, const std::string& choice);
/// The entry of scene.cameras that `choice` names, or nullptr for a scene of
/// one camera (choice "0"); throws as select_camera() does.
const NamedCamera* chosen_named_camera(const Scene& scene, const std::string& choice);
/// The indices `vkray render` renders for `--camera CHOICE` (unset: the
/// scene's default): "all", or no choice where scene.render_all_cameras,
/// gives every usable camera (an unusable one is named in `skipped`, as
/// "camera I 'NAME' WHY"); any other choice the one it names (empty for the
/// scene's one camera). Throws InputError "--camera all: ..." when no camera
/// is usable, and as select_camera() for a choice that names none.
std::vector<size_t> cameras_to_render(const Scene& scene, const std::optional<std::string>& choice,
                                      std::vector<std::string>& skipped);

/// The Whitted glossy lobe's Phong exponent for a microfacet roughness r:
/// 2 / r^2 - 2 (Walter et al. 2007's Beckmann correspondence), at least 1e-3;
/// r = 0 is a mirror (0).
float glossiness_of_roughness(float r);

/// Names used in files and on the command line.
const char* integrator_name(Integrator integrator);
/// The integrator called `name` ("whitted", "normals"), or nullopt if none is.
std::optional<Integrator> integrator_from_name(std::string_view name);
/// "albedo", "normal" or "depth".
const char* aov_name(Aov aov);
/// The AOV called `name`, or nullopt if none is.
std::optional<Aov> aov_from_name(std::string_view name);
/// Every AOV name, comma separated: "albedo, normal, depth".
std::string aov_names();

} // namespace vkray
