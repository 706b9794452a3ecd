// tonemap_options.cpp — see tonemap_options.h.
#include "app/tonemap_options.h"

#include "app/finite_number.h"
#include "core/error.h"

namespace vkray::app {

void add_tone_map_options(CLI::App& render, ToneMapOptions& o) {
  const char* group = "Tone mapping (PNG, JPEG and PPM only: EXR is always linear radiance)";
  render.add_option("--tonemap", o.tonemap,
                    "clamp (each channel to [0, 1]; the default unless the scene's render.tonemap\n"
                    "says otherwise) | reinhard (Reinhard et al. 2002,\n"
                    "global photographic operator) | aces (Narkowicz 2015 ACES filmic fit)")
      ->check(CLI::IsMember({"clamp", "reinhard", "aces"}))
      ->group(group);
  render.add_option("--exposure", o.exposure_stops,
                    "Exposure in stops: the radiance is multiplied by 2^STOPS before the operator\n"
                    "(default 0)")
      ->check(finite_number())
      ->group(group);
  render.add_option("--key", o.key,
                    "Reinhard: the key, the display value of the log-average luminance (default 0.18)")
      ->check(positive_number())
      ->group(group);
  render.add_option("--burn", o.burn,
                    "Reinhard: the percentage of pixels that burn out to white, 0-100; it sets\n"
                    "L_white (default 0: the brightest pixel is white)")
      ->check(finite_number() & CLI::Range(0.0f, 100.0f))
      ->group(group);
  render.add_option("--gamma", o.gamma,
                    "Encode with a 1/GAMMA power curve instead of the sRGB transfer function")
      ->check(positive_number())
      ->group(group);
}

ToneMapSettings tone_map_settings(const ToneMapOptions& o, const ToneMapSettings& scene) {
  ToneMapSettings s = scene;
  if (o.tonemap) {
    if (*o.tonemap == "clamp") s.op = ToneMapOperator::clamp;
    else if (*o.tonemap == "reinhard") s.op = ToneMapOperator::reinhard;
    else if (*o.tonemap == "aces") s.op = ToneMapOperator::aces;
    else throw InputError("--tonemap: expected clamp, reinhard or aces, got '" + *o.tonemap + "'");
  }
  if (s.op != ToneMapOperator::reinhard && (o.key || o.burn))
    throw InputError(std::string(o.key ? "--key" : "--burn") +
                     " applies to --tonemap reinhard only, not " + tone_map_operator_name(s.op));
  if (o.exposure_stops) s.exposure_stops = *o.exposure_stops;
  if (o.key) s.key = *o.key;
  if (o.burn) s.burn_percent = *o.burn;
  if (o.gamma) {
    s.encoding = DisplayEncoding::gamma;
    s.gamma = *o.gamma;
  }
  validate_tone_map_settings(s);
  return s;
}

} // namespace vkray::app
