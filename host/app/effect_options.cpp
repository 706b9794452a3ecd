// effect_options.cpp — see effect_options.h.
#include "app/effect_options.h"

#include "app/finite_number.h"
#include "core/error.h"
#include "shared/scene_layout.h"

namespace vkray::app {

void add_effect_options(CLI::App& render, EffectOptions& o) {
  const char* group = "Distribution effects (Cook, Porter and Carpenter 1984) and textures";
  render.add_option("--aa", o.aa,
                    "Where a pixel's samples go: jitter (stratified, jittered; the default) |\n"
                    "grid (the strata's centres) | none (the pixel centre)")
      ->check(CLI::IsMember({"jitter", "grid", "none"}))
      ->group(group);
  render.add_flag("--no-aa", o.no_aa, "No anti-aliasing: every sample at the pixel centre (= --aa none)")
      ->group(group);
  render.add_option("--filter", o.filter,
                    "Reconstruction filter, importance sampled: box (default) | tent | gaussian")
      ->check(CLI::IsMember({"box", "tent", "gaussian"}))
      ->group(group);
  render.add_option("--filter-radius", o.filter_radius,
                    "Filter radius in pixels (default: box 0.5, tent 1, gaussian 1.5)")
      ->check(positive_number())
      ->group(group);
  render.add_option("--soft-shadows", o.soft_shadows,
                    "Shadow samples per light with an extent (sphere, square, rectangle, disk)\n"
                    "at each shading point, stratified (default: the scene's, else 1)")
      ->check(CLI::Range(1u, MAX_LIGHT_SAMPLES))
      ->group(group);
  render.add_flag("--no-soft-shadows", o.no_soft_shadows,
                  "Treat every light as a point at its centre: hard shadows")
      ->group(group);
  render.add_option("--glossy", o.glossy,
                    "Reflection rays a glossy surface seen by a camera ray sends into its lobe\n"
                    "(deeper glossy hits send one; default: the scene's, else 1)")
      ->check(CLI::Range(1u, MAX_GLOSSY_SAMPLES))
      ->group(group);
  render.add_flag("--no-glossy", o.no_glossy, "Glossy surfaces reflect as perfect mirrors")->group(group);
  render.add_option("--depth-of-field", o.depth_of_field,
                    "APERTURE [FOCUS]: thin lens of that radius, sharp at distance FOCUS along the\n"
                    "view; without FOCUS, autofocus on the surface under the image centre")
      ->expected(1, 2)
      ->check(non_negative_number())
      ->group(group);
  render.add_flag("--dof", o.dof, "Render the scene's depth of field (the default)")->group(group);
  render.add_flag("--no-dof", o.no_dof, "A pinhole camera, whatever the scene's aperture")->group(group);
  render.add_option("--shutter", o.shutter,
                    "OPEN CLOSE: the shutter interval; motion is given over time [0, 1]\n"
                    "(default: the scene's, else 0 1)")
      ->expected(2)
      ->check(finite_number())
      ->group(group);
  render.add_flag("--motion-blur", o.motion_blur, "Render motion blur (the default)")->group(group);
  render.add_flag("--no-motion-blur", o.no_motion_blur,
                  "Render every ray at the shutter's opening: moving objects stand still")
      ->group(group);
  render.add_flag("--no-textures", o.no_textures,
                  "Render materials with their plain colours and image backgrounds with their colour")
      ->group(group);
}

void apply_effect_options(const EffectOptions& o, Camera& camera, RenderSettings& s) {
  if (o.dof && o.no_dof) throw InputError("--dof and --no-dof contradict each other");
  if (o.motion_blur && o.no_motion_blur)
    throw InputError("--motion-blur and --no-motion-blur contradict each other");
  if (o.no_aa && !o.aa.empty() && o.aa != "none")
    throw InputError("--no-aa and --aa " + o.aa + " contradict each other");
  if (o.no_soft_shadows && o.soft_shadows)
    throw InputError("--soft-shadows and --no-soft-shadows contradict each other");
  if (o.no_glossy && o.glossy) throw InputError("--glossy and --no-glossy contradict each other");

  if (!o.aa.empty()) s.aa = o.aa == "grid" ? AaMode::grid : o.aa == "none" ? AaMode::none : AaMode::jitter;
  if (o.no_aa) s.aa = AaMode::none;
  if (!o.filter.empty())
    s.filter = o.filter == "tent"       ? PixelFilter::tent
               : o.filter == "gaussian" ? PixelFilter::gaussian
                                        : PixelFilter::box;
  if (o.filter_radius) s.filter_radius = o.filter_radius;
  if (o.soft_shadows) s.light_samples = *o.soft_shadows;
  if (o.no_soft_shadows) s.light_samples = 0;
  if (o.glossy) s.glossy_samples = *o.glossy;
  if (o.no_glossy) s.glossy_samples = 0;
  if (!o.depth_of_field.empty()) {
    float aperture = o.depth_of_field[0];
    if (!(aperture >= 0)) throw InputError("--depth-of-field: the aperture radius must be >= 0");
    camera.aperture_radius = aperture;
    camera.focus_distance.reset();
    if (o.depth_of_field.size() == 2) {
      if (!(o.depth_of_field[1] > 0))
        throw InputError("--depth-of-field: the focus distance must be > 0 (leave it out to autofocus)");
      camera.focus_distance = o.depth_of_field[1];
    }
  }
  if (o.dof) s.depth_of_field = true;
  if (o.no_dof) s.depth_of_field = false;
  if (!o.shutter.empty()) {
    if (!(o.shutter[1] >= o.shutter[0]))
      throw InputError("--shutter: CLOSE must not be before OPEN");
    s.shutter_open = o.shutter[0];
    s.shutter_close = o.shutter[1];
  }
  if (o.motion_blur) s.motion_blur = true;
  if (o.no_motion_blur) s.motion_blur = false;
  if (o.no_textures) s.textures = false;
}

} // namespace vkray::app
