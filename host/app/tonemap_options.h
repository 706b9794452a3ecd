// tonemap_options.h — the command line's switches for tone mapping the
// 8-bit outputs (PNG, JPEG, PPM): --tonemap, --exposure, --key, --burn,
// --gamma. EXR output is linear radiance and is never tone mapped.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "render/tonemap.h"

namespace vkray::app {

/// What the switches asked for, as given (nullopt: not given).
struct ToneMapOptions {
  std::optional<std::string> tonemap; ///< clamp | reinhard | aces
  std::optional<float> exposure_stops;
  std::optional<float> key;   ///< Reinhard only
  std::optional<float> burn;  ///< Reinhard only, percent
  std::optional<float> gamma; ///< a 1/gamma curve instead of sRGB
};

/// Adds the switches to `render`, writing into `options`.
void add_tone_map_options(CLI::App& render, ToneMapOptions& options);

/// The settings the switches give on top of `base` (the scene's, else the
/// defaults: clamp, sRGB): each switch given replaces its field. Throws
/// InputError for --key or --burn when the operator is not reinhard and for
/// values out of range.
ToneMapSettings tone_map_settings(const ToneMapOptions& options,
                                  const ToneMapSettings& base = {});

} // namespace vkray::app
