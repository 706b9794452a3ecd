// image_io.h — writing and reading images (PNG, JPEG, EXR, PPM): PNG written
// through libpng, the rest and all reading through OpenImageIO, loaded the
// first time it is needed (core/image_codec.h).
//
// 8-bit formats (PNG, JPEG, PPM) hold sRGB-encoded RGB clamped to [0, 1];
// EXR holds linear 32-bit float RGBA. Writes go to a temporary file in the
// target's directory that is renamed onto the target, so a reader never sees
// a half-written image.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/image.h"
#include "core/image_codec.h" // ImageAttributes

namespace vkray {

/// The image file formats vkray writes.
enum class ImageFormat {
  png,        ///< .png: 8-bit sRGB RGB
  jpeg,       ///< .jpg, .jpeg: 8-bit sRGB RGB, quality 95, 4:4:4
  exr,        ///< .exr: linear 32-bit float RGBA, zip compressed
  ppm_binary, ///< .ppm: P6, 8-bit sRGB RGB
  ppm_ascii,  ///< .ppm with ppm_ascii set: P3, 8-bit sRGB RGB
};

/// The format for `path`, chosen by its extension (case-insensitive): .png,
/// .jpg or .jpeg, .exr, .ppm (P6, or P3 when `ppm_ascii` is set).
/// Throws InputError for any other extension or none, its message starting
/// with "OUT: " (the CLI option that names the output file).
ImageFormat image_format_for(const std::filesystem::path& path, bool ppm_ascii = false);

/// Writes `image` to `path` in the format of its extension (image_format_for).
/// PNG, JPEG and PPM get RGB clamped to [0, 1] (NaN to 0), sRGB-encoded and
/// rounded to 8 bits; alpha is dropped. EXR gets linear float RGBA as is.
/// Creates missing parent directories, encodes the file in memory, writes it
/// under a temporary name beside the target, checking every write, the fsync
/// and the close (core/file.h write_file_atomically), and renames it onto
/// `path`, replacing any existing file; a failed write keeps the old file.
/// Throws InputError for an unsupported extension, RuntimeError (naming the
/// file and OpenImageIO's or the file system's message) for a failed write,
/// after removing the temporary file.
void write_image(const std::filesystem::path& path, const Image& image, bool ppm_ascii = false);

/// write_image with `attributes` in the header of an EXR file (other
/// formats ignore them).
void write_image(const std::filesystem::path& path, const Image& image, bool ppm_ascii,
                 const ImageAttributes& attributes);

/// Writes display-encoded pixels (render/tonemap.h's tone_map) to an 8-bit
/// format (PNG, JPEG, PPM): RGB clamped to [0, 1] (NaN to 0) and rounded to
/// 8 bits, with no further encoding; alpha is dropped. Otherwise as
/// write_image. tone_map's default (clamp, no exposure, sRGB) followed by
/// this writes the same bytes as write_image of the linear image. Throws
/// RuntimeError for an .exr path: EXR holds linear radiance (write_image).
void write_display_image(const std::filesystem::path& path, const Image& display,
                         bool ppm_ascii = false);

/// Writes the first channel_names.size() (1 to 4) channels of `image` to an
/// OpenEXR file as linear 32-bit float, named as given ({"R", "G", "B"},
/// {"Z"} ...), zip compressed; otherwise as write_image (temporary file,
/// rename). Throws InputError unless `path` ends in .exr, RuntimeError for
/// a bad channel count or a failed write.
void write_exr_channels(const std::filesystem::path& path, const Image& image,
                        const std::vector<std::string>& channel_names);

/// Throws InputError "NAME: the image is W x H pixels, more than the N pixels
/// an image may have (...)" when an image of that size (read, or to render)
/// passes max_texels() (core/limits.h); checked before
/// its pixels are allocated.
void check_image_size(uint64_t width, uint64_t height, uint64_t channels, const std::string& name);

/// Whether this build of OpenImageIO can write OpenEXR files.
bool can_write_exr();

/// Reads the image at `path` (any format OpenImageIO reads) into linear RGBA
/// float. Integer-valued files (PNG, JPEG, PPM ...) are taken as sRGB and
/// decoded, unless the file declares itself linear; float files (EXR) are
/// read as is. Grey files fill R, G and B; alpha is 1 when absent.
/// Throws InputError naming the file when it is missing or unreadable.
Image read_image(const std::filesystem::path& path);

} // namespace vkray
