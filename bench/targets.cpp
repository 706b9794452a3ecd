// targets.cpp — see targets.h.
#include "targets.h"

#include <string>

namespace vkray::bench {

namespace {

using json = nlohmann::ordered_json;

/// doc at a path of keys, or null where any is missing.
const json* at(const json& doc, std::initializer_list<const char*> path) {
  const json* node = &doc;
  for (const char* key : path) {
    if (!node->is_object() || !node->contains(key)) return nullptr;
    node = &(*node)[key];
  }
  return node->is_number() ? node : nullptr;
}

void row(json& table, const std::string& work, const json* value, const char* unit,
         bool at_least, double target) {
  if (!value) return;
  double v = value->get<double>();
  table.push_back({{"work", work},
                   {"value", v},
                   {"unit", unit},
                   {"target", std::string(at_least ? ">= " : "<= ") + std::to_string(target)},
                   {"met", at_least ? v >= target : v <= target}});
}

} // namespace

json issue13_targets(const json& doc) {
  json table = json::array();
  if (doc.contains("cornell_box")) {
    const json& c = doc["cornell_box"];
    row(table, "Cornell box path traced, lavapipe vs Mitsuba 3", at(c, {"lavapipe_over_mitsuba"}),
        "x", true, 1.0);
    if (const json* l = at(c, {"lavapipe", "msamples_per_s"}))
      if (const json* r = at(c, {"cpu_reference", "msamples_per_s"})) {
        json ratio = l->get<double>() / r->get<double>();
        row(table, "Cornell box path traced, lavapipe vs the CPU reference", &ratio, "x", true,
            2.0);
      }
    const json* setup = at(c, {"lavapipe", "setup_ms"});
    const json* first = at(c, {"lavapipe", "first_sample_ms"});
    const json* m_first = at(c, {"mitsuba", "first_render_s"});
    const json* m_render = at(c, {"mitsuba", "render_s"});
    if (setup && first && m_first && m_render) {
      json cold = (setup->get<double>() + first->get<double>()) / 1000;
      double mitsuba = m_first->get<double>() - m_render->get<double>();
      row(table, "Cornell box: cold set-up and JIT before the first sample (s), vs Mitsuba's "
                 "first-render overhead",
          &cold, "s", false, mitsuba);
    }
  }
  for (const json& scene : doc.value("ray_casting", json::array())) {
    if (scene.value("scene", "") != "terrain") continue;
    row(table, "terrain primary rays, lavapipe vs Embree",
        at(scene, {"rays", "primary", "lavapipe", "ratio_to_embree"}), "x", true, 0.5);
    row(table, "terrain shadow rays, lavapipe vs Embree",
        at(scene, {"rays", "shadow", "lavapipe", "ratio_to_embree"}), "x", true, 0.35);
    row(table, "terrain diffuse rays, lavapipe vs Embree",
        at(scene, {"rays", "diffuse", "lavapipe", "ratio_to_embree"}), "x", true, 0.35);
  }
  if (doc.contains("blas_build")) {
    row(table, "terrain BLAS build (compile_scene) vs Embree medium, time ratio",
        at(doc["blas_build"], {"compile_scene_blas", "ratio_to_embree"}), "x", false, 1.0);
    row(table, "same, median of the same-round ratios",
        at(doc["blas_build"], {"compile_scene_blas", "median_ratio_to_embree_same_round"}), "x",
        false, 1.0);
  }
  if (doc.contains("first_sample")) {
    row(table, "vkray render, cold shader cache: time to the first sample",
        at(doc["first_sample"], {"scene_integrator", "cold_s"}), "s", false, 5.0);
    row(table, "vkray render, warm shader cache: time to the first sample",
        at(doc["first_sample"], {"scene_integrator", "warm_s"}), "s", false, 0.5);
  }
  return table;
}

} // namespace vkray::bench
