// gltf_materials.h — glTF 2.0 materials, textures, images and samplers as
// vkray materials and textures.
//
// A glTF material becomes a metallic–roughness material of the path tracer
// (PathBsdf::metallic_roughness; shaders/lib/bsdf.glsl):
//   baseColorFactor.rgb × the primitive's vertex colour factor → diffuse
//   baseColorTexture → diffuse_texture (sRGB), which multiplies diffuse
//   metallicFactor, roughnessFactor → metallic, roughness
//   metallicRoughnessTexture → specular_texture (linear): its green channel
//     multiplies the roughness, its blue channel the metallic
//   emissiveFactor × KHR_materials_emissive_strength → emission;
//   emissiveTexture → emission_texture (sRGB), which multiplies it
//   normalTexture → normal_texture (linear, tangent space)
//   occlusionTexture: not read (a path tracer computes the occlusion it shades)
// A primitive without a material gets glTF's default material (white, metallic
// 1, roughness 1). A sampler's wrapS gives the texture's wrap (repeat, clamp
// to edge, mirrored repeat; vkray has one wrap for both axes), its magFilter
// the filter (NEAREST → nearest, else bilinear; no mipmaps). What vkray does
// not render is reported as a note.
#pragma once

#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "io/gltf_model.h"
#include "scene/scene.h"

namespace vkray::gltf {

/// Adds the glTF materials and textures to a Scene as primitives use them.
class MaterialImporter {
public:
  MaterialImporter(const GltfFile& file, Scene& scene, std::vector<std::string>& notes)
      : file_(file), scene_(scene), notes_(notes) {}

  /// The scene material for glTF material `index` (-1: the default material)
  /// with its base colour multiplied by `colour_factor`; added on first use.
  /// `path` names the primitive for messages.
  int32_t material(int index, glm::vec3 colour_factor, const std::string& path);

private:
  /// The scene texture for glTF texture `index`, decoded as sRGB or linear;
  /// added on first use.
  int32_t texture(int index, bool srgb, const std::string& path);
  Material convert(int index);

  const GltfFile& file_;
  Scene& scene_;
  std::vector<std::string>& notes_;
  std::map<std::tuple<int, float, float, float>, int32_t> materials_;
  std::map<std::pair<int, bool>, int32_t> textures_;
};

} // namespace vkray::gltf
