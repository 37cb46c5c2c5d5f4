#include "native_backend/native_entry.h"

#include "native_backend/native_backend.h"
#include "scene/reference_configuration.h"
#include "util/number_format.h"

namespace shaker {

using nlohmann::json;

void check_native_scene(const Scene& scene) { check_native_time_step(scene); }

void set_native_time_step_fraction(json& spec, double fraction, double /*t_c*/) {
  spec["time_step"] = {{"fraction_of_contact_time", fraction}};
}

json native_half_step(const json& spec, double dt, long /*steps_per_cycle*/) {
  json s = spec;
  s["time_step"] = {{"dt", dt / 2}};
  return s;
}

AccuracySetting native_accuracy_setting(const json& src, const std::string& contact_model, double /*steps_per_cycle*/) {
  AccuracySetting w;
  const json ts = src.contains("time_step") ? src["time_step"] : json();
  const bool settings = src.contains("native") && src["native"].is_object() && !src["native"].empty();
  const json* f = ts.is_object() && ts.contains("fraction_of_contact_time") ? &ts["fraction_of_contact_time"] : nullptr;
  w.fraction = f && f->is_number() ? f->get<double>() : 0;
  if (contact_model != kReferenceContactModel) {
    w.knob = "contact model";
    w.value = contact_model;
  } else if (settings) {
    w.knob = "native settings";
    for (const auto& [k, v] : src["native"].items()) w.value += (w.value.empty() ? "" : ", ") + k + "=" + json_leaf_text(v);
  } else if (w.fraction > 0) {
    w.ladder = true;
    w.fineness = -w.fraction;  // finer = a smaller fraction of the contact time
    w.knob = "dt";
    w.value = fraction_of_contact_time_text(w.fraction);
  } else {
    w.knob = "time_step";
    w.value = ts.is_null() ? "(default)" : ts.dump();
  }
  if (w.fraction > 0 && !w.ladder) w.value += " at " + fraction_of_contact_time_text(w.fraction);
  w.short_label = w.value;
  return w;
}

}  // namespace shaker
