// tonemap_options.h — the command line's switches for tone mapping the
// 8-bit outputs (PNG, JPEG, PPM): --tonemap, --exposure, --key, --burn,
// --gamma. Each switch given overrides that field of the scene's
// render.tonemap (RenderSettings::tone_map). EXR output is linear radiance
// and is never tone mapped.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "render/tonemap.h"

namespace vkray::app {

/// What the switches asked for, as given; nullopt: not given.
struct ToneMapOptions {
  std::optional<std::string> tonemap; ///< clamp | reinhard | aces
  std::optional<float> exposure_stops;
  std::optional<float> key;   ///< Reinhard only
  std::optional<float> burn;  ///< Reinhard only, percent
  std::optional<float> gamma; ///< a 1/gamma curve instead of sRGB
};

/// Adds the switches to `render`, writing into `options`.
void add_tone_map_options(CLI::App& render, ToneMapOptions& options);

/// The scene's settings with the switches given applied over them. Throws
/// InputError for --key or --burn when the operator (the switch's or else
/// the scene's) is not reinhard, and for values out of range.
ToneMapSettings tone_map_settings(const ToneMapOptions& options, const ToneMapSettings& scene = {});

} // namespace vkray::app
