// gltf_lights.h — glTF 2.0 cameras and KHR_lights_punctual lights, placed by
// their nodes' world transforms.
//
// Conventions (glTF 2.0 sections 3.10 and 5, KHR_lights_punctual):
//  - a camera looks down its node's -Z with +Y up; yfov is in radians;
//    aspectRatio, znear and zfar are not used (--width and --height set the
//    image's shape, and nothing is clipped). An orthographic camera's film is
//    xmag by ymag (half-extents, scaled by the node's scale along its X and
//    Y) on the plane through the node's origin; its rays start there, and
//    the film fills the image whatever its shape, as glTF's projection
//    matrix does.
//  - lights shine down their node's -Z from its origin. intensity is taken
//    1:1 into vkray's units: candela (point, spot) as vkray intensity (what
//    reaches distance d is colour × intensity / d²), lux (directional) as
//    irradiance. range is not used (the falloff is inverse square to any
//    distance). A spot light's cone: cos_inner = cos innerConeAngle,
//    cos_outer = cos outerConeAngle, and spot_exponent 2, glTF's smooth
//    falloff t² of t = (cos θ - cos_outer) / (cos_inner - cos_outer).
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "io/gltf_model.h"
#include "scene/scene.h"

namespace vkray::gltf {

/// glTF camera `index` seen from a node with world transform `world`
/// (perspective or orthographic; another type is `unusable`).
NamedCamera convert_camera(const GltfFile& file, int index, const glm::dmat4& world);

/// The KHR_lights_punctual light `index` placed by a node with world transform `world`.
Light convert_light(const GltfFile& file, int index, const glm::dmat4& world,
                    const std::string& path);

/// The light index a node's KHR_lights_punctual extension names, or -1.
int node_light(const GltfFile& file, const tinygltf::Node& node, const std::string& path);

} // namespace vkray::gltf
