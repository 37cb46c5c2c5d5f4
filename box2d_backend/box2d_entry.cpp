#include "box2d_backend/box2d_entry.h"

#include <cmath>

#include "box2d_backend/box2d_plan.h"
#include "util/number_format.h"

namespace shaker {

using nlohmann::json;

void check_box2d_scene(const Scene& scene) { (void)box2d::plan_box2d(scene); }

void set_box2d_time_step_fraction(json& spec, double fraction, double t_c) {
  spec["box2d"] = {{"static_dt", fraction * t_c}};
}

json box2d_half_step(const json& spec, double /*dt*/, long steps_per_cycle) {
  json s = spec;
  s["box2d"]["steps_per_cycle"] = 2 * steps_per_cycle;
  return s;
}

AccuracySetting box2d_accuracy_setting(const json& src, const std::string& /*contact_model*/, double steps_per_cycle) {
  AccuracySetting w;
  const json blk = src.contains("box2d") && src["box2d"].is_object() ? src["box2d"] : json::object();
  json other = blk;
  other.erase("steps_per_cycle");
  if (other.empty()) {
    w.ladder = true;
    w.fineness = steps_per_cycle;
    w.knob = "steps per cycle";
    w.value = std::isfinite(steps_per_cycle)          ? format_number(steps_per_cycle)
              : blk.contains("steps_per_cycle") ? json_leaf_text(blk["steps_per_cycle"])
                                                : "?";
    w.short_label = w.value;
    return w;
  }
  if (other.size() == 2 && other.contains("velocity_iterations") && other.contains("position_iterations")) {
    w.knob = "iterations (velocity/position)";
    w.value = json_leaf_text(other["velocity_iterations"]) + "/" + json_leaf_text(other["position_iterations"]);
    w.short_label = "it " + w.value;
  } else if (other.size() == 1 && other.contains("restitution_threshold")) {
    w.knob = "restitution threshold [m/s]";
    w.value = json_leaf_text(other["restitution_threshold"]);
    w.short_label = "thr " + w.value;
  } else if (other.size() == 1 && other.contains("length_unit")) {
    w.knob = "length unit [m]";
    w.value = json_leaf_text(other["length_unit"]);
    w.short_label = "unit " + w.value;
  } else {
    w.knob = "box2d settings";
    for (const auto& [k, v] : other.items()) w.value += (w.value.empty() ? "" : ", ") + k + "=" + json_leaf_text(v);
    w.short_label = w.value;
  }
  if (blk.contains("steps_per_cycle")) w.value += " at " + json_leaf_text(blk["steps_per_cycle"]) + " steps/cycle";
  return w;
}

}  // namespace shaker
