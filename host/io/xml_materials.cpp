// xml_materials.cpp — CENG795 <Materials> and <BRDFs>: the Phong fields,
// mirror, dielectric (Beer's law absorption), conductor (complex index),
// Roughness and the BRDF variants, mapped onto vkray's Material.
#include <cmath>

#include "io/xml_internal.h"

namespace vkray::xml {

namespace {

glm::vec3 colour(const XmlFile& f, pugi::xml_node node, bool srgb) {
  glm::vec3 c = f.vec3(node);
  if (c.x < 0 || c.y < 0 || c.z < 0) f.fail(node, "must be >= 0, got " + f.text(node));
  return srgb ? degamma(c) : c;
}

float non_negative(const XmlFile& f, pugi::xml_node node) {
  float v = f.number(node);
  if (v < 0) f.fail(node, "must be >= 0, got " + f.text(node));
  return v;
}

/// The BRDF a material names: its exponent, and the path tracer's model.
void apply_brdf(Builder& b, pugi::xml_node material, const std::string& id, Material& m) {
  XmlFile& f = b.file;
  auto it = b.brdfs.find(id);
  if (it == b.brdfs.end()) f.fail(material, "attribute BRDF: unknown BRDF '" + id + "'");
  pugi::xml_node brdf = it->second;
  std::string kind = brdf.name();
  if (auto e = brdf.child("Exponent")) m.shininess = non_negative(f, e);
  bool normalized = f.boolean_attribute(brdf, "normalized", false);
  if (kind == "OriginalBlinnPhong") {
    m.bsdf = PathBsdf::blinn_phong; // the Whitted shading is exactly this
    f.warn(brdf, "the path tracer uses the energy-normalized Blinn-Phong lobe");
  } else if (kind == "ModifiedBlinnPhong") {
    m.bsdf = PathBsdf::blinn_phong;
    if (!normalized) f.warn(brdf, "rendered as the normalized modified Blinn-Phong (path tracer) and the original Blinn-Phong (ray tracer)");
    else f.warn(brdf, "the ray tracer shades it as the original Blinn-Phong");
  } else if (kind == "OriginalPhong" || kind == "ModifiedPhong") {
    m.bsdf = PathBsdf::phong;
    f.warn(brdf, "rendered as the normalized modified Phong (path tracer) and the original Blinn-Phong (ray tracer)");
  } else { // TorranceSparrow
    m.bsdf = PathBsdf::conductor;
    m.type = MaterialType::phong;
    if (auto n = brdf.child("RefractiveIndex")) m.eta = glm::vec3(non_negative(f, n));
    m.k = glm::vec3(0);
    m.roughness = std::sqrt(std::sqrt(2 / (m.shininess + 2))); // Blinn exponent ≈ 2/α² − 2 (Walter et al. 2007)
    f.warn(brdf, "rendered as a GGX microfacet reflection of the same width (path tracer; kdfresnel ignored) "
                 "and the original Blinn-Phong (ray tracer)");
  }
}

} // namespace

void read_brdfs(Builder& b, pugi::xml_node brdfs) {
  XmlFile& f = b.file;
  f.expect_children(brdfs, {"OriginalPhong", "ModifiedPhong", "OriginalBlinnPhong",
                            "ModifiedBlinnPhong", "TorranceSparrow"});
  for (pugi::xml_node n : brdfs.children()) {
    if (n.type() != pugi::node_element) continue;
    f.expect_children(n, {"Exponent", "RefractiveIndex"});
    std::string id = n.attribute("id").value();
    if (id.empty()) f.fail(n, "missing attribute id");
    if (!b.brdfs.emplace(id, n).second) f.fail(n, "BRDF id '" + id + "' is defined twice");
  }
}

void read_materials(Builder& b, pugi::xml_node materials) {
  XmlFile& f = b.file;
  f.expect_children(materials, {"Material"});
  for (pugi::xml_node n : materials.children("Material")) {
    f.expect_children(n, {"AmbientReflectance", "DiffuseReflectance", "SpecularReflectance",
                          "PhongExponent", "MirrorReflectance", "RefractionIndex",
                          "AbsorptionCoefficient", "AbsorptionIndex", "Roughness", "Transparency"});
    std::string id = n.attribute("id").value();
    if (id.empty()) f.fail(n, "missing attribute id");
    std::string type = n.attribute("type").value();
    if (!type.empty() && type != "mirror" && type != "dielectric" && type != "conductor")
      f.fail(n, "unknown material type '" + type + "' (expected mirror, dielectric or conductor)");
    bool srgb = f.boolean_attribute(n, "degamma", false);

    Material m;
    m.name = id;
    m.ambient = glm::vec3(0);
    m.diffuse = glm::vec3(0);
    m.specular = glm::vec3(0);
    m.shininess = 1;
    if (auto c = n.child("AmbientReflectance")) m.ambient = colour(f, c, srgb);
    if (auto c = n.child("DiffuseReflectance")) m.diffuse = colour(f, c, srgb);
    if (auto c = n.child("SpecularReflectance")) m.specular = colour(f, c, srgb);
    if (auto c = n.child("PhongExponent")) m.shininess = non_negative(f, c);
    glm::vec3 mirror(0);
    if (auto c = n.child("MirrorReflectance")) mirror = colour(f, c, srgb);
    pugi::xml_node ior = n.child("RefractionIndex");

    if (type == "dielectric") {
      m.type = MaterialType::dielectric;
      m.ior = non_negative(f, f.required(n, "RefractionIndex"));
      if (!(m.ior > 0)) f.fail(ior, "must be > 0");
      if (auto c = n.child("AbsorptionCoefficient")) m.absorption = colour(f, c, false);
    } else if (type == "conductor") {
      m.type = MaterialType::conductor;
      m.eta = glm::vec3(non_negative(f, f.required(n, "RefractionIndex")));
      m.k = glm::vec3(non_negative(f, f.required(n, "AbsorptionIndex")));
      if (mirror != glm::vec3(1) && n.child("MirrorReflectance"))
        f.warn(n.child("MirrorReflectance"),
               "a conductor reflects its Fresnel reflectance alone: MirrorReflectance is not multiplied in yet");
    } else {
      m.reflectivity = mirror; // type="mirror", or the 2019 untyped material
      pugi::xml_node t = n.child("Transparency");
      glm::vec3 transparency = t ? colour(f, t, false) : glm::vec3(0);
      if (glm::any(glm::greaterThan(transparency, glm::vec3(0)))) {
        // 2019 homework 1 glass, "dielectrics (transparency)": a Fresnel
        // dielectric of RefractionIndex, whose Transparency is what a unit
        // length of it transmits, T^d = exp(-(-ln T) d) (Beer's law)
        if (glm::any(glm::greaterThan(transparency, glm::vec3(1))))
          f.fail(t, "is what a unit length of the glass transmits: 0 to 1 in each channel");
        m.type = MaterialType::dielectric;
        if (ior) m.ior = non_negative(f, ior);
        if (!(m.ior > 0)) f.fail(ior, "must be > 0");
        m.absorption = -glm::log(glm::max(transparency, glm::vec3(1e-30f)));
        if (glm::any(glm::greaterThan(mirror, glm::vec3(0))))
          f.warn(n.child("MirrorReflectance"),
                 "glass reflects its Fresnel reflectance alone: MirrorReflectance is not added");
        m.reflectivity = glm::vec3(0);
      } else if (ior && !t) {
        f.warn(ior, "used by dielectric and conductor materials and with <Transparency> only: ignored");
      }
    }
    if (auto r = n.child("Roughness")) {
      float roughness = non_negative(f, r);
      m.roughness = roughness;
      // the course perturbs the mirror ray within a square of side r; the
      // Phong lobe of exponent 2/r² − 2 has about that width (Walter et al. 2007)
      if (roughness > 0) m.glossiness = std::fmax(1.0f, 2 / (roughness * roughness) - 2);
      if (m.type == MaterialType::dielectric)
        f.warn(r, "glossy refraction is not supported by the ray tracer yet: its refraction stays sharp");
    }
    if (pugi::xml_attribute brdf = n.attribute("BRDF")) apply_brdf(b, n, brdf.value(), m);

    b.scene.materials.push_back(m);
    if (!b.materials.emplace(id, int32_t(b.scene.materials.size() - 1)).second)
      f.fail(n, "material id '" + id + "' is defined twice");
  }
}

} // namespace vkray::xml
