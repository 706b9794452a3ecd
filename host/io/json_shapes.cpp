// json_shapes.cpp — see json_shapes.h; the keys are documented in
// docs/scene-format.md ("Shapes", "Meshes", "Nodes").
#include "io/json_shapes.h"

#include <cmath>
#include <limits>
#include <unordered_map>

#include "core/error.h"
#include "io/json_keyframes.h"
#include "io/json_transform.h"
#include "scene/animation.h"
#include "io/mesh_file.h"
#include "scene/smooth_normals.h"

namespace vkray {

namespace {

constexpr const char* default_material_name = "default";

/// Material names to indices; adds the built-in "default" material on first use.
class MaterialTable {
public:
  explicit MaterialTable(std::vector<Material>& materials) : materials_(materials) {
    for (std::size_t i = 0; i < materials.size(); ++i)
      indices_.emplace(materials[i].name, static_cast<int32_t>(i));
  }

  /// The index of the material named by `reference` (a shape's "material"),
  /// or of the default material when there is none.
  int32_t resolve(const std::optional<JsonReader>& reference) {
    std::string name = reference ? reference->as_string() : default_material_name;
    if (auto it = indices_.find(name); it != indices_.end()) return it->second;
    if (name == default_material_name) {
      Material material;
      material.name = name;
      return add(material);
    }
    std::string defined;
    for (const Material& material : materials_)
      defined += (defined.empty() ? "" : ", ") + material.name;
    reference->fail("unknown material \"" + name + "\" (" +
                    (defined.empty() ? "no materials are defined" : "defined: " + defined) + ")");
  }

  /// Adds a material (one read from a mesh file) unless its name is taken.
  int32_t add(const Material& material) {
    if (auto it = indices_.find(material.name); it != indices_.end()) return it->second;
    materials_.push_back(material);
    return indices_[material.name] = static_cast<int32_t>(materials_.size() - 1);
  }

private:
  std::vector<Material>& materials_;
  std::unordered_map<std::string, int32_t> indices_;
};

/// Where a node or shape is put: object to world at time 0 and at time 1
/// (equal unless a "transform_end" on the way says otherwise), and with
/// "keyframes" on the way the levels of its animated transform.
struct Placement {
  glm::mat4 start{1.0f};
  glm::mat4 end{1.0f};
  bool moving = false;
  std::vector<AnimationLevel> levels; ///< non-empty: keyframed (scene/animation.h)

  /// This placement followed by an object's own "transform" and
  /// "transform_end", or its "keyframes".
  Placement then(const JsonReader& object, Scene& scene) const {
    Placement p = *this;
    if (auto keyframes = object.optional("keyframes")) {
      for (std::string_view key : {"transform", "transform_end", "velocity"})
        if (object.has(key))
          throw_input_error(object.filename(), object.member_path(key),
                            "not allowed with keyframes (the keys give the transform over time)");
      if (moving)
        keyframes->fail("not allowed below a node with transform_end (keyframes give the motion)");
      if (p.levels.empty() && start != glm::mat4(1.0f)) p.levels.push_back({start, invalid_id});
      p.levels.push_back({glm::mat4(1.0f), read_transform_keyframes(*keyframes, scene)});
      p.start = p.end = animated_transform(scene, p.levels, 0.0f);
      return p;
    }
    glm::mat4 own(1.0f);
    if (auto t = object.optional("transform")) own = read_transform(*t);
    p.start = start * own;
    if (auto t = object.optional("transform_end")) {
      if (!levels.empty())
        t->fail("not allowed below a node with keyframes (the keys give the motion)");
      p.end = end * read_transform(*t);
      p.moving = true;
    } else {
      p.end = end * own;
    }
    if (!levels.empty() && own != glm::mat4(1.0f)) {
      if (p.levels.back().keys == invalid_id)
        p.levels.back().matrix = p.levels.back().matrix * own;
      else
        p.levels.push_back({own, invalid_id});
    }
    return p;
  }
};

/// A mesh as scene meshes: one per material group of a file, with the
/// group's material (invalid_id: none).
struct MeshRef {
  std::vector<int32_t> meshes;
  std::vector<int32_t> materials;
};

class GeometryReader {
public:
  GeometryReader(const std::filesystem::path& base_dir, Scene& scene)
      : base_dir_(base_dir), scene_(scene), materials_(scene.materials) {}

  void read_named_meshes(const JsonReader& meshes) {
    for (const auto& [name, mesh] : meshes.members()) {
      mesh.expect_object();
      if (mesh.has("file")) {
        mesh.expect_keys({"file", "smooth_normals"});
        named_[name] = load_file(mesh.required("file"), read_smooth_normals(mesh));
      } else {
        mesh.expect_keys({"vertices", "indices", "normals", "uvs", "colors", "smooth_normals"});
        named_[name] = add_mesh(read_inline_mesh(mesh, name));
      }
    }
  }

  void read_shapes(const JsonReader& shapes, const Placement& parent) {
    shapes.expect_array();
    for (std::size_t i = 0; i < shapes.size(); ++i) read_shape(shapes.element(i), parent);
  }

  void read_node(const JsonReader& node, const Placement& parent) {
    node.expect_object();
    node.expect_keys({"name", "transform", "transform_end", "keyframes", "shapes", "children"});
    if (auto name = node.optional("name")) name->as_string();
    Placement transform = parent.then(node, scene_);
    if (auto shapes = node.optional("shapes")) read_shapes(*shapes, transform);
    if (auto children = node.optional("children")) {
      children->expect_array();
      for (std::size_t i = 0; i < children->size(); ++i)
        read_node(children->element(i), transform);
    }
  }

private:
  MeshRef add_mesh(Mesh mesh) {
    MeshRef ref;
    ref.meshes.push_back(int32_t(scene_.meshes.size()));
    ref.materials.push_back(invalid_id);
    scene_.meshes.push_back(std::move(mesh));
    return ref;
  }

  /// The meshes of a file, smoothed when `crease` says so (smooth_normals.h),
  /// each (file, crease) loaded once.
  MeshRef load_file(const JsonReader& file, std::optional<float> crease) {
    std::filesystem::path path = base_dir_ / file.as_string();
    std::error_code error;
    std::filesystem::path key_path = std::filesystem::weakly_canonical(path, error);
    if (error) key_path = path;
    std::string key = key_path.string();
    if (crease) key.append("\n").append(std::to_string(*crease));
    if (auto it = files_.find(key); it != files_.end()) return it->second;
    if (!std::filesystem::exists(path))
      file.fail("mesh file " + path.string() + " does not exist");
    MeshFile loaded;
    try {
      loaded = load_mesh_file(path);
    } catch (const InputError& e) {
      file.fail(e.what()); // the mesh file's own message, after the scene's path
    }
    MeshRef ref;
    for (std::size_t i = 0; i < loaded.meshes.size(); ++i) {
      ref.meshes.push_back(int32_t(scene_.meshes.size()));
      if (crease) smooth_normals(loaded.meshes[i], *crease); // the file's normals replaced
      scene_.meshes.push_back(std::move(loaded.meshes[i]));
      int32_t m = loaded.mesh_material[i];
      if (m == invalid_id) {
        ref.materials.push_back(invalid_id);
        continue;
      }
      // "FILE:NAME", so that an MTL material never takes a scene material's place
      Material material = loaded.materials[size_t(m)];
      material.name = path.filename().string() + ":" + material.name;
      ref.materials.push_back(materials_.add(material));
    }
    return files_[key] = ref;
  }

  /// "smooth_normals": true (no crease), false, or {"crease_angle": DEGREES}:
  /// the crease angle to smooth with, if any.
  static std::optional<float> read_smooth_normals(const JsonReader& reader) {
    auto value = reader.optional("smooth_normals");
    if (!value) return std::nullopt;
    if (value->json().is_boolean())
      return value->json().get<bool>() ? std::optional<float>(smooth_normals_no_crease) : std::nullopt;
    if (!value->json().is_object())
      value->fail(R"(expected true, false or {"crease_angle": DEGREES}, got )" + describe_json(value->json()));
    value->expect_keys({"crease_angle"});
    JsonReader angle = value->required("crease_angle");
    const float degrees = angle.as_float();
    if (!(degrees >= 0 && degrees <= 180))
      angle.fail("expected degrees from 0 to 180, got " + format_number(degrees));
    return degrees;
  }

  Mesh read_inline_mesh(const JsonReader& reader, const std::string& name) {
    Mesh mesh;
    mesh.name = name;
    JsonReader vertices = reader.required("vertices");
    vertices.expect_array();
    if (vertices.size() == 0) vertices.fail("must contain at least one vertex");
    for (std::size_t i = 0; i < vertices.size(); ++i)
      mesh.positions.push_back(vertices.element(i).as_vec3());
    if (auto normals = reader.optional("normals")) {
      per_vertex(*normals, mesh.positions.size());
      for (std::size_t i = 0; i < normals->size(); ++i) {
        glm::vec3 n = normals->element(i).as_vec3();
        float length = glm::length(n);
        if (!(length > 0)) normals->element(i).fail("a normal must be nonzero");
        // a unit normal within float rounding is kept as written (a mesh that
        // `vkray convert` wrote inline reads back bit for bit)
        bool unit = std::abs(length - 1) <= 2 * std::numeric_limits<float>::epsilon();
        mesh.normals.push_back(unit ? n : glm::normalize(n));
      }
    }
    if (auto uvs = reader.optional("uvs")) {
      per_vertex(*uvs, mesh.positions.size());
      for (std::size_t i = 0; i < uvs->size(); ++i) {
        JsonReader uv = uvs->element(i);
        uv.expect_array_of(2, "numbers [u, v]");
        mesh.uvs.emplace_back(uv.element(0).as_float(), uv.element(1).as_float());
      }
    }
    if (auto colors = reader.optional("colors")) {
      per_vertex(*colors, mesh.positions.size());
      for (std::size_t i = 0; i < colors->size(); ++i)
        mesh.colors.push_back(read_vertex_color(colors->element(i)));
    }
    JsonReader indices = reader.required("indices");
    indices.expect_array();
    if (indices.size() == 0) indices.fail("must contain at least one triangle");
    for (std::size_t i = 0; i < indices.size(); ++i) {
      JsonReader triangle = indices.element(i);
      triangle.expect_array_of(3, "vertex indices");
      glm::uvec3 t;
      for (int k = 0; k < 3; ++k) {
        JsonReader index = triangle.element(k);
        t[k] = index.as_uint32();
        if (t[k] >= mesh.positions.size())
          index.fail("vertex index " + std::to_string(t[k]) + " out of range (the mesh has " +
                     std::to_string(mesh.positions.size()) + " vertices; indices are 0-based)");
      }
      mesh.triangles.push_back(t);
    }
    if (std::optional<float> crease = read_smooth_normals(reader)) {
      if (!mesh.normals.empty())
        reader.required("smooth_normals")
            .fail(R"(the mesh has "normals" too: give normals or smooth_normals, not both)");
      smooth_normals(mesh, *crease);
    }
    return mesh;
  }

  /// [r, g, b] or [r, g, b, a], linear, none negative, alpha at most 1 (default 1).
  static glm::vec4 read_vertex_color(const JsonReader& color) {
    const Json& j = color.json();
    if (!j.is_array() || (j.size() != 3 && j.size() != 4))
      color.fail("expected an array of 3 or 4 numbers [r, g, b] or [r, g, b, a], got " +
                 describe_json(j));
    glm::vec4 c(1);
    for (int k = 0; k < int(j.size()); ++k) {
      c[k] = color.element(std::size_t(k)).as_float();
      if (c[k] < 0) color.element(std::size_t(k)).fail("must be >= 0, got " + format_number(c[k]));
    }
    if (c.w > 1) color.element(3).fail("alpha must be <= 1, got " + format_number(c.w));
    return c;
  }

  static void per_vertex(const JsonReader& list, std::size_t vertices) {
    list.expect_array();
    if (list.size() != vertices)
      list.fail("must have one entry per vertex (" + std::to_string(vertices) + "), got " +
                std::to_string(list.size()));
  }

  void read_shape(const JsonReader& reader, const Placement& parent) {
    reader.expect_object();
    std::string type = reader.required("type").as_enum(
        {"sphere", "box", "quad", "disk", "cylinder", "cone", "torus", "mesh", "plane"});
    Shape shape;
    Placement placement = parent.then(reader, scene_);
    shape.transform = placement.start;
    if (placement.moving) shape.transform_end = placement.end;
    shape.animation = placement.levels;
    if (auto velocity = reader.optional("velocity"); velocity && !placement.levels.empty())
      velocity->fail("not allowed below a node with keyframes (the keys give the motion)");
    shape.velocity = reader.optional_vec3("velocity", glm::vec3(0));
    auto keys = [&](std::initializer_list<std::string_view> own) {
      std::vector<std::string_view> all{"type", "material", "transform", "transform_end", "velocity",
                                        "keyframes"};
      all.insert(all.end(), own.begin(), own.end());
      reader.expect_keys(all);
    };
    if (type == "sphere") {
      keys({"center", "radius"});
      shape.type = ShapeType::sphere;
      shape.center = reader.optional_vec3("center", glm::vec3(0));
      shape.radius = positive_float(reader.required("radius"));
    } else if (type == "box") {
      keys({"min", "max"});
      shape.type = ShapeType::box;
      shape.min = reader.required("min").as_vec3();
      JsonReader max = reader.required("max");
      shape.max = max.as_vec3();
      const char* axes = "xyz";
      for (int i = 0; i < 3; ++i)
        if (!(shape.min[i] < shape.max[i]))
          max.fail(std::string("must exceed min on every axis (") + axes[i] + ": min " +
                   format_number(shape.min[i]) + ", max " + format_number(shape.max[i]) + ")");
    } else if (type == "quad") {
      keys({"corner", "edge_u", "edge_v"});
      shape.type = ShapeType::quad;
      shape.corner = reader.required("corner").as_vec3();
      shape.edge_u = reader.required("edge_u").as_vec3();
      JsonReader edge_v = reader.required("edge_v");
      shape.edge_v = edge_v.as_vec3();
      float area = glm::length(glm::cross(shape.edge_u, shape.edge_v));
      float scale = glm::length(shape.edge_u) * glm::length(shape.edge_v);
      if (!(area > 1e-6f * scale) || !std::isfinite(area))
        edge_v.fail("must be nonzero and not parallel to edge_u (the quad has no area)");
    } else if (type == "disk") {
      keys({"radius", "inner_radius"});
      shape.type = ShapeType::disk;
      shape.radius = positive_float(reader.required("radius"));
      if (auto inner = reader.optional("inner_radius")) {
        shape.inner_radius = inner->as_float();
        if (!(shape.inner_radius >= 0 && shape.inner_radius < shape.radius))
          inner->fail("must be in [0, radius), got " + format_number(shape.inner_radius));
      }
    } else if (type == "cylinder") {
      keys({"radius", "height", "capped"});
      shape.type = ShapeType::cylinder;
      shape.radius = positive_float(reader.required("radius"));
      shape.height = positive_float(reader.required("height"));
      shape.capped = read_bool(reader, "capped", true);
    } else if (type == "cone") {
      keys({"radius", "height", "top_radius", "capped"});
      shape.type = ShapeType::cone;
      shape.radius = positive_float(reader.required("radius"));
      shape.height = positive_float(reader.required("height"));
      if (auto top = reader.optional("top_radius")) {
        shape.top_radius = top->as_float();
        if (!(shape.top_radius >= 0)) top->fail("must be >= 0, got " + format_number(shape.top_radius));
      }
      shape.capped = read_bool(reader, "capped", true);
    } else if (type == "torus") {
      keys({"major_radius", "minor_radius"});
      shape.type = ShapeType::torus;
      shape.major_radius = positive_float(reader.required("major_radius"));
      JsonReader minor = reader.required("minor_radius");
      shape.minor_radius = positive_float(minor);
      if (!(shape.minor_radius < shape.major_radius))
        minor.fail("must be less than major_radius (" + format_number(shape.major_radius) + ")");
    } else if (type == "plane") {
      keys({"point", "normal"});
      shape.type = ShapeType::plane;
      shape.point = reader.optional_vec3("point", glm::vec3(0));
      JsonReader normal = reader.required("normal");
      shape.normal = normal.as_vec3();
      float length = glm::length(shape.normal);
      if (!(length > 0) || !std::isfinite(length))
        normal.fail("must be nonzero (the plane would face no way)");
    } else {
      read_mesh_shape(reader, shape);
      return;
    }
    shape.material = materials_.resolve(reader.optional("material"));
    if (shape.type == ShapeType::plane) refuse_emissive_plane(reader, shape);
    scene_.shapes.push_back(shape);
  }

  /// A mesh shape: inline data, a file, or a named mesh; one Shape per group.
  void read_mesh_shape(const JsonReader& reader, Shape shape) {
    shape.type = ShapeType::mesh;
    MeshRef ref;
    if (auto name = reader.optional("mesh")) {
      reader.expect_keys(
          {"type", "material", "transform", "transform_end", "velocity", "keyframes", "mesh"});
      std::string key = name->as_string();
      auto it = named_.find(key);
      if (it == named_.end()) {
        std::string defined;
        for (const auto& entry : named_) defined += (defined.empty() ? "" : ", ") + entry.first;
        name->fail("unknown mesh \"" + key + "\" (" +
                   (defined.empty() ? "define it under \"meshes\"" : "defined: " + defined) + ")");
      }
      ref = it->second;
    } else if (auto file = reader.optional("file")) {
      reader.expect_keys({"type", "material", "transform", "transform_end", "velocity", "keyframes",
                          "file", "smooth_normals"});
      ref = load_file(*file, read_smooth_normals(reader));
    } else {
      reader.expect_keys({"type", "material", "transform", "transform_end", "velocity", "keyframes",
                          "vertices", "indices", "normals", "uvs", "colors", "smooth_normals"});
      ref = add_mesh(read_inline_mesh(reader, reader.path()));
    }
    auto material = reader.optional("material");
    int32_t chosen = material ? materials_.resolve(material) : invalid_id;
    for (std::size_t i = 0; i < ref.meshes.size(); ++i) {
      shape.mesh = ref.meshes[i];
      shape.material = chosen != invalid_id        ? chosen
                       : ref.materials[i] != invalid_id ? ref.materials[i]
                                                        : materials_.resolve(std::nullopt);
      scene_.shapes.push_back(shape);
    }
  }

  /// An infinite plane has no area for the path tracer to sample, nor a
  /// finite power: its material may not emit (exit 2 at its "material").
  void refuse_emissive_plane(const JsonReader& reader, const Shape& shape) const {
    const Material& m = scene_.materials.at(std::size_t(shape.material));
    if (m.emission == glm::vec3(0)) return;
    reader.required("material").fail("material \"" + m.name + "\" has an emission, and a plane cannot " +
                                      "emit (it is infinite: it has no area to sample); use a quad or a disk");
  }

  static bool read_bool(const JsonReader& reader, std::string_view key, bool fallback) {
    auto value = reader.optional(key);
    if (!value) return fallback;
    if (!value->json().is_boolean())
      value->fail("expected true or false, got " + describe_json(value->json()));
    return value->json().get<bool>();
  }

  std::filesystem::path base_dir_;
  Scene& scene_;
  MaterialTable materials_;
  std::unordered_map<std::string, MeshRef> named_;
  std::unordered_map<std::string, MeshRef> files_;
};

} // namespace

void read_geometry(const JsonReader& root, const std::filesystem::path& base_dir, Scene& scene) {
  GeometryReader geometry(base_dir, scene);
  if (auto meshes = root.optional("meshes")) geometry.read_named_meshes(*meshes);
  if (auto shapes = root.optional("shapes")) geometry.read_shapes(*shapes, Placement{});
  if (auto nodes = root.optional("nodes")) {
    nodes->expect_array();
    for (std::size_t i = 0; i < nodes->size(); ++i) geometry.read_node(nodes->element(i), Placement{});
  }
}

} // namespace vkray
