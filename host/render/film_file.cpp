// film_file.cpp — see film_file.h. OpenImageIO (its module, core/image_codec.h)
// writes to memory, the bytes go to the file atomically (core/file.h), as
// core/image_io.cpp does.
#include "render/film_file.h"

#include <string>
#include <vector>

#include "core/error.h"
#include "core/file.h"
#include "core/image_codec.h"
#include "shared/scene_layout.h"

namespace vkray {

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> base_channels = {"R", "G", "B", "samples"};
const std::vector<std::string> aov_channels = {
    "aov.albedo_depth.R", "aov.albedo_depth.G", "aov.albedo_depth.B", "aov.albedo_depth.A",
    "aov.normal.R",       "aov.normal.G",       "aov.normal.B",       "aov.normal.A"};
static_assert(AOV_FILM_STRIDE == 2, "aov_channels names two vec4 sums per pixel");

std::vector<std::string> channels_of(bool aovs) {
  std::vector<std::string> names = base_channels;
  if (aovs) names.insert(names.end(), aov_channels.begin(), aov_channels.end());
  return names;
}

} // namespace

void write_film_part(const fs::path& path, const FilmPart& part) {
  const Film& film = part.film;
  const PixelRegion& r = part.region;
  const std::vector<std::string> names = channels_of(film.has_aovs());
  const size_t nc = names.size();
  std::vector<float> data(size_t(r.width()) * r.height() * nc);
  for (uint32_t y = r.y0; y < r.y1; ++y)
    for (uint32_t x = r.x0; x < r.x1; ++x) {
      const size_t i = size_t(y) * film.width + x;
      float* out = &data[((size_t(y - r.y0) * r.width()) + (x - r.x0)) * nc];
      for (int c = 0; c < 4; ++c) out[c] = film.sums[i][c];
      if (film.has_aovs())
        for (uint32_t k = 0; k < AOV_FILM_STRIDE; ++k)
          for (int c = 0; c < 4; ++c) out[4 + 4 * k + c] = film.aov_sums[AOV_FILM_STRIDE * i + k][c];
    }

  ImageEncoding e;
  e.format = "openexr";
  ImageHeader& h = e.header;
  h.width = int(r.width());
  h.height = int(r.height());
  h.channels = int(nc);
  h.channel_names = names;
  h.x = int(r.x0);
  h.y = int(r.y0);
  h.full_width = int(film.width);
  h.full_height = int(film.height);
  e.attributes = {{"compression", "zip"},
                  {"vkray:scene", part.scene},
                  {"vkray:scene_hash", part.scene_hash},
                  {"vkray:settings", part.settings.dump()},
                  {"vkray:first_sample", std::to_string(part.first_sample)},
                  {"vkray:sample_count", std::to_string(part.sample_count)}};
  std::vector<unsigned char> bytes;
  if (std::string error = image_codec().encode(e, data.data(), bytes); !error.empty())
    throw RuntimeError("cannot write " + path.string() + ": " + error);
  write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

FilmPart read_film_part(const fs::path& path) {
  const std::string name = path.string();
  check_input_file(path, name);
  std::string error;
  std::unique_ptr<ImageReader> in = image_codec().open_file(name, false, error);
  if (!in) throw InputError(name + ": cannot read it as a vkray film file: " + error);
  const ImageHeader spec = in->header(); // a copy: used after the file is closed
  auto fail = [&](const std::string& why) -> InputError {
    return InputError(name + ": not a film file that vkray wrote (--film, --checkpoint): " + why);
  };
  // a render's EXR has vkray:spp and vkray:scene_hash; only a film file has its settings
  if (in->attribute("vkray:settings").empty()) throw fail("no vkray:settings in its header");
  const bool aovs = spec.channels == int(base_channels.size() + aov_channels.size());
  if (spec.channel_names != channels_of(aovs))
    throw fail("its channels are not R, G, B, samples [, aov.*]");
  if (spec.x < 0 || spec.y < 0 || spec.width <= 0 || spec.height <= 0 || spec.full_x != 0 ||
      spec.full_y != 0 || spec.x + spec.width > spec.full_width || spec.y + spec.height > spec.full_height)
    throw fail("its data window is not inside its display window");

  FilmPart part;
  part.region = {uint32_t(spec.x), uint32_t(spec.y), uint32_t(spec.x + spec.width),
                 uint32_t(spec.y + spec.height)};
  part.scene = in->attribute("vkray:scene");
  part.scene_hash = in->attribute("vkray:scene_hash");
  try {
    part.settings = nlohmann::json::parse(in->attribute("vkray:settings"));
    part.first_sample = uint32_t(std::stoul(in->attribute("vkray:first_sample")));
    part.sample_count = uint32_t(std::stoul(in->attribute("vkray:sample_count")));
  } catch (const std::exception& e) {
    throw fail(std::string("a bad vkray:settings, vkray:first_sample or vkray:sample_count (") +
               e.what() + ")");
  }
  const size_t nc = size_t(spec.channels);
  std::vector<float> data(size_t(spec.width) * size_t(spec.height) * nc);
  if (error = in->read(SampleType::float32, data.data()); !error.empty()) throw fail(error);
  in.reset();

  part.film = Film(uint32_t(spec.full_width), uint32_t(spec.full_height), aovs);
  const PixelRegion& r = part.region;
  for (uint32_t y = r.y0; y < r.y1; ++y)
    for (uint32_t x = r.x0; x < r.x1; ++x) {
      const size_t i = size_t(y) * part.film.width + x;
      const float* p = &data[((size_t(y - r.y0) * r.width()) + (x - r.x0)) * nc];
      part.film.sums[i] = glm::vec4(p[0], p[1], p[2], p[3]);
      if (aovs)
        for (uint32_t k = 0; k < AOV_FILM_STRIDE; ++k)
          part.film.aov_sums[AOV_FILM_STRIDE * i + k] =
              glm::vec4(p[4 + 4 * k], p[5 + 4 * k], p[6 + 4 * k], p[7 + 4 * k]);
    }
  return part;
}

Film crop_film(const Film& film, const PixelRegion& r) {
  Film out(r.width(), r.height(), film.has_aovs());
  for (uint32_t y = r.y0; y < r.y1; ++y)
    for (uint32_t x = r.x0; x < r.x1; ++x) {
      const size_t from = size_t(y) * film.width + x, to = size_t(y - r.y0) * r.width() + (x - r.x0);
      out.sums[to] = film.sums[from];
      for (uint32_t k = 0; k < AOV_FILM_STRIDE && film.has_aovs(); ++k)
        out.aov_sums[AOV_FILM_STRIDE * to + k] = film.aov_sums[AOV_FILM_STRIDE * from + k];
    }
  return out;
}

} // namespace vkray
