// path_options.cpp — see path_options.h.
#include "app/path_options.h"

#include <string>

#include "app/finite_number.h"
#include "core/error.h"

namespace vkray::app {

void add_path_options(CLI::App& render, PathOptions& o) {
  const char* group = "Path tracer (--integrator path)";
  render.add_flag("--nee", o.nee, "Next-event estimation: sample a light at every vertex (the default)")
      ->group(group);
  render.add_flag("--no-nee", o.no_nee, "Reach lights only by BSDF sampling")->group(group);
  render.add_flag("--mis", o.mis,
                  "Multiple importance sampling of NEE and BSDF sampling, power heuristic (default)")
      ->group(group);
  render.add_flag("--no-mis", o.no_mis,
                  "Count sampled lights by NEE alone (BSDF rays that hit them add nothing)")
      ->group(group);
  render.add_flag("--rr", o.rr, "Russian roulette on the path throughput (the default)")->group(group);
  render.add_flag("--no-rr", o.no_rr, "Trace every path to --max-depth")->group(group);
  render.add_option("--rr-depth", o.rr_depth,
                    "Russian roulette from this many bounces on (default: the scene's, else 3)")
      ->check(CLI::Range(1, 16))
      ->group(group);
  render.add_option("--clamp", o.clamp,
                    "Clamp each sample's radiance to this, against fireflies (biased; default off)")
      ->check(positive_number())
      ->group(group);
}

void apply_path_options(const PathOptions& o, RenderSettings& s) {
  if (o.rr_depth) s.rr_depth = *o.rr_depth;
  if (o.clamp) s.clamp = *o.clamp;
}

void apply_path_switches(const PathOptions& o, KernelOptions& k) {
  auto check = [](bool on, bool off, const std::string& name) {
    if (on && off) throw InputError("--" + name + " and --no-" + name + " contradict each other");
  };
  check(o.nee, o.no_nee, "nee");
  check(o.mis, o.no_mis, "mis");
  check(o.rr, o.no_rr, "rr");
  if (o.nee) k.nee = true;
  if (o.mis) k.mis = true;
  if (o.rr) k.rr = true;
  if (o.no_nee) k.nee = false;
  if (o.no_mis) k.mis = false;
  if (o.no_rr) k.rr = false;
}

} // namespace vkray::app
