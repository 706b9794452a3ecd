// texture_table.h — TextureTable: every texture of a scene as the GPU reads it,
// one TextureData each (shaders/shared/texture_layout.h) and the texels of all
// image textures in one vec4 buffer.
//
//   TextureTable table;
//   uint32_t wood = table.add_image("wood.png", WRAP_REPEAT, FILTER_BILINEAR, /*srgb=*/true);
//   uint32_t floor = table.add_checker({.scale = 8, .color_a = white, .color_b = black});
//   uint32_t marble = table.add_noise({.mode = NOISE_VEIN, .scale = 4});
//   upload(table.textures()); upload(table.texels());
//
// Image files are read through OpenImageIO (PNG, JPEG, PPM P3 and P6, EXR,
// HDR and whatever else it reads). Texels are linear RGBA float: 8- and 16-bit
// files are sRGB-decoded when `srgb` is set (unless the file declares itself
// linear), divided by 255 or 65535 otherwise; float files (EXR, HDR) are taken
// as linear as they are. Alpha is kept straight (colour not multiplied by it,
// as PNG and glTF store it) in 8- and 16-bit files. Rows are flipped so that texel row 0 is the
// bottom of the picture: uv (0, 0) is the bottom-left corner. A file added twice is decoded once
// (keyed by its canonical path and the decode flag); adding it again with the same wrap and filter
// returns the same index.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "core/image.h"
#include "shared/texture_layout.h"

namespace vkray {

/// Most bytes of texels in one table: what one storage buffer binding holds
/// on lavapipe (DESIGN.md "Kernels").
inline constexpr size_t max_texel_bytes = size_t(128) << 20;

/// A checkerboard (TEXTURE_CHECKER): squares of side 1 / scale alternating
/// between color_a (where floor(s u) + floor(s v), or the same over x, y, z in
/// object space, is even) and color_b.
struct CheckerDesc {
  float scale = 1;                           ///< squares per unit, > 0
  glm::vec4 color_a = glm::vec4(1);          ///< linear RGBA of the even squares
  glm::vec4 color_b = glm::vec4(0, 0, 0, 1); ///< linear RGBA of the odd squares
  uint32_t space = TEXTURE_SPACE_UV;         ///< TEXTURE_SPACE_UV or TEXTURE_SPACE_OBJECT
};

/// A noise texture (TEXTURE_NOISE): mix(color_a, color_b, value) with the
/// value of `mode` (NOISE_*) at scale * point; see texture_layout.h.
struct NoiseDesc {
  uint32_t mode = NOISE_PERLIN;              ///< NOISE_PERLIN, NOISE_TURBULENCE or NOISE_VEIN
  float scale = 1;                           ///< point multiplier (the noise's frequency), > 0
  uint32_t octaves = 7;                      ///< turbulence octaves, 1..MAX_NOISE_OCTAVES
  float vein_strength = 10;                  ///< NOISE_VEIN: how much turbulence bends the veins
  glm::vec4 color_a = glm::vec4(0, 0, 0, 1); ///< linear RGBA at value 0
  glm::vec4 color_b = glm::vec4(1);          ///< linear RGBA at value 1
  uint32_t space = TEXTURE_SPACE_OBJECT;     ///< TEXTURE_SPACE_UV or TEXTURE_SPACE_OBJECT
};

/// The textures of a scene in the GPU layout. Indices returned by add_* are
/// positions in textures(); they stay valid as more are added.
class TextureTable {
public:
  /// Adds the image file at `path` sampled with `wrap` (WRAP_*) and `filter`
  /// (FILTER_*); `srgb` decodes 8- and 16-bit files from sRGB (colour
  /// images) or leaves them as code / max (normal, roughness maps). Returns
  /// its index. Throws InputError naming the file when it is missing, not an
  /// image OpenImageIO reads, or would take the texels past max_texel_bytes,
  /// and for an unknown wrap or filter.
  uint32_t add_image(const std::filesystem::path& path, uint32_t wrap = WRAP_REPEAT,
                     uint32_t filter = FILTER_BILINEAR, bool srgb = true);

  /// Adds an image embedded in a scene file: `bytes` is an encoded PNG or
  /// JPEG, `name` both names it in messages and keys the sharing, as the
  /// canonical path does for add_image (the same name and bytes added twice
  /// are decoded once). Throws InputError naming it as add_image does.
  uint32_t add_image_bytes(const std::string& name, const std::vector<unsigned char>& bytes,
                           uint32_t wrap = WRAP_REPEAT, uint32_t filter = FILTER_BILINEAR,
                           bool srgb = true);

  /// Adds an image already in memory (linear RGBA, top row first, as
  /// read_image returns it); `name` is for error messages. Never shared.
  uint32_t add_image_pixels(const std::string& name, const Image& image,
                            uint32_t wrap = WRAP_REPEAT, uint32_t filter = FILTER_BILINEAR);

  /// Adds a checkerboard. Throws InputError for a scale that is not finite
  /// and positive or an unknown space.
  uint32_t add_checker(const CheckerDesc& desc);

  /// Adds a noise texture. Throws InputError for an unknown mode or space, a
  /// scale that is not finite and positive, octaves outside
  /// 1..MAX_NOISE_OCTAVES or a vein strength that is not finite.
  uint32_t add_noise(const NoiseDesc& desc);

  /// One entry per texture, in the order added (the GPU's textures[]).
  const std::vector<TextureData>& textures() const { return textures_; }
  /// Every image's texels, linear RGBA, bottom row first (the GPU's texels[]).
  const std::vector<glm::vec4>& texels() const { return texels_; }
  /// Number of textures.
  size_t size() const { return textures_.size(); }
  /// True when no texture was added.
  bool empty() const { return textures_.empty(); }
  /// Number of image files decoded (a file added twice counts once).
  size_t files_loaded() const { return files_.size(); }

private:
  /// Where one decoded image sits in texels_.
  struct Pixels {
    uint32_t offset = 0;
    uint32_t width = 0;
    uint32_t height = 0;
  };
  /// Appends `image` flipped bottom row first; `name` is for errors.
  Pixels append_pixels(const std::string& name, const Image& image);
  /// Appends a TextureData and returns its index.
  uint32_t push(const TextureData& data);

  std::vector<TextureData> textures_;
  std::vector<glm::vec4> texels_;
  std::map<std::pair<std::string, bool>, Pixels> files_; ///< (canonical path, srgb)
  std::map<std::tuple<std::string, bool, uint32_t>, uint32_t>
      entries_; ///< (path, srgb, flags) -> index
};

/// Reads an image file into linear RGBA float, top row first, for a texture:
/// 8- and 16-bit files exactly (srgb_decode(code / max) when `srgb` is set
/// and the file does not declare itself linear, code / max otherwise), float
/// files through read_image. Throws InputError naming the file.
Image read_texture_image(const std::filesystem::path& path, bool srgb);

/// The same for an encoded PNG or JPEG in memory, `name` naming it in
/// messages; float images are refused.
Image read_texture_bytes(const std::string& name, const std::vector<unsigned char>& bytes,
                         bool srgb);

} // namespace vkray
