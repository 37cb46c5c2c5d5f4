#include "scene/time_step_limits.h"

#include <cmath>
#include <sstream>
#include <string>

#include "contact/contact_law.h"
#include "contact/linear_contact.h"
#include "util/number_format.h"
#include "util/spec_error.h"

namespace shaker {

namespace {


/// The contact time of the mean particle pair's linear law (every model is calibrated to it), or
/// throws when the dashpot is at or above critical damping: then the overlap never returns to zero
/// and there is no contact time to take a fraction of.
double mean_pair_contact_time(const Scene& s) {
  const double d = s.particles.d_mean();
  const double m_eff = pair_effective_mass(s, d, d);
  const MaterialPair& pp = s.materials.pp;
  const double k = pp.k_n;
  double nu = pp.nu_n;
  if (pp.restitution) nu = dashpot_for_restitution(*pp.restitution, k, m_eff, s.native.clamp_normal);
  const double critical = 2 * std::sqrt(k * m_eff);
  if (!pp.restitution && !(nu < critical))
    throw SpecError("/materials/particle_particle/nu_n",
                    "must be < " + format_number(critical) + " N s/m, the critical damping 2 sqrt(k_n m_eff) of the mean pair (m_eff " +
                        format_number(m_eff) + " kg), when the time step is a fraction of the contact time: at nu_n = " + format_number(nu) +
                        " the pair is overdamped and has no contact time (give time_step.dt, or a smaller nu_n)");
  return linear_impact(k, nu, m_eff, s.native.clamp_normal).t_c;
}

}  // namespace

void check_time_step_limits(const Scene& s) {
  if (s.time_step.dt) return check_step_counts(s, *s.time_step.dt, "/time_step/dt");
  const double fraction = s.time_step.fraction_of_contact.value_or(0.1);
  check_step_counts(s, fraction * mean_pair_contact_time(s), "/time_step/fraction_of_contact_time");
}

void check_step_counts(const Scene& s, double dt, const std::string& field) {
  auto refuse = [&](const std::string& what, double steps, double limit, double min_dt) {
    throw SpecError(field, "gives " + format_number(steps) + " " + what + " (dt = " + format_number(dt) + " s); at most " + format_number(limit) +
                               ", so dt must be >= " + format_number(min_dt) + " s");
  };
  if (!(dt > 0) || !std::isfinite(dt)) throw SpecError(field, "gives no positive time step (dt = " + format_number(dt) + " s)");
  if (s.vibration.active()) {
    const double period = 1.0 / s.vibration.frequency;
    const double spc = std::ceil(period / dt);
    if (!(spc <= kMaxStepsPerCycle)) refuse("steps per cycle", spc, kMaxStepsPerCycle, period / kMaxStepsPerCycle);
    const double cycles = static_cast<double>(s.run.warmup_cycles) + static_cast<double>(s.run.measure_cycles);
    if (!(cycles * spc <= kMaxRunSteps))
      refuse("steps over the warm-up and measured cycles", cycles * spc, kMaxRunSteps, cycles * period / kMaxRunSteps);
  }
  for (double t : {s.run.duration, s.run.settle_enabled ? s.run.settle.max_time : 0.0}) {
    if (t / dt > kMaxRunSteps) refuse("steps over the run's duration or settling time", t / dt, kMaxRunSteps, t / kMaxRunSteps);
  }
}

}  // namespace shaker
