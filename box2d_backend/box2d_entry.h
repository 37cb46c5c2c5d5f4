#pragma once
// The Box2D row's answers to what callers of the backend table ask (backend/backend.h,
// BackendEntry): the check before a run, the time-step knob, the half step and the accuracy knobs.

#include <string>

#include <nlohmann/json.hpp>

#include "backend/backend.h"

namespace shaker {

/// The step guard and the derived settings (box2d::plan_box2d).
void check_box2d_scene(const Scene& scene);
/// box2d.static_dt = fraction x t_c (a rigid body has no contact time of its own).
void set_box2d_time_step_fraction(nlohmann::json& spec, double fraction, double t_c);
/// box2d.steps_per_cycle = 2 x steps_per_cycle.
nlohmann::json box2d_half_step(const nlohmann::json& spec, double dt, long steps_per_cycle);
/// The steps-per-cycle ladder, or the iterations, restitution threshold or length unit.
AccuracySetting box2d_accuracy_setting(const nlohmann::json& source_spec, const std::string& contact_model,
                                       double steps_per_cycle);

}  // namespace shaker
