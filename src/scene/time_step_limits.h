#pragma once
// The time step a scene asks for, checked before any backend plans with it: a step given as a
// fraction of the contact time needs a contact time (an underdamped pair), and every step count
// derived from dt must be a count a run can take (steps per cycle, steps of a duration or of the
// settling). A backend converts these to integers; out of range they would wrap.

#include <string>

#include "scene/scene.h"

namespace shaker {

/// Most steps in one vibration cycle.
inline constexpr double kMaxStepsPerCycle = 1e9;
/// Most steps of a duration, of the settling's max_time, or of the measured cycles together.
inline constexpr double kMaxRunSteps = 1e13;

/// Throws SpecError naming /time_step/dt, /time_step/fraction_of_contact_time or
/// /materials/particle_particle/nu_n with the allowed range.
void check_time_step_limits(const Scene& s);

/// The step counts of a run at time step `dt` (s): throws SpecError naming `field` (the knob that
/// set dt) when one is beyond kMaxStepsPerCycle or kMaxRunSteps.
void check_step_counts(const Scene& s, double dt, const std::string& field);

}  // namespace shaker
