#pragma once
// The native row's answers to what callers of the backend table ask (backend/backend.h,
// BackendEntry): the check before a run, the time-step knob, the half step and the accuracy knobs.

#include <string>

#include <nlohmann/json.hpp>

#include "backend/backend.h"

namespace shaker {

/// The stable time-step bound (refused unless scene.allow_unstable).
void check_native_scene(const Scene& scene);
/// time_step.fraction_of_contact_time = fraction (t_c is the native law's own, from the materials).
void set_native_time_step_fraction(nlohmann::json& spec, double fraction, double t_c);
/// time_step.dt = dt / 2.
nlohmann::json native_half_step(const nlohmann::json& spec, double dt, long steps_per_cycle);
/// The dt ladder (time_step.fraction_of_contact_time), or the contact model, or the native block.
AccuracySetting native_accuracy_setting(const nlohmann::json& source_spec, const std::string& contact_model,
                                        double steps_per_cycle);

}  // namespace shaker
