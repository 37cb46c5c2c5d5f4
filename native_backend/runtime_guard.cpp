#include "native_backend/runtime_guard.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace shaker::native {

double kinetic_energy(const ParticleArrays& p) {
  double ke = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    ke += 0.5 * p.m[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]);
    if (p.inv_I[i] > 0) ke += 0.5 * p.w[i] * p.w[i] / p.inv_I[i];
  }
  return ke;
}

namespace {

/// A pair's overlap as a fraction of the smaller diameter, from its separation (dx, dy): the one
/// expression of the exact check and both screens, so they agree to the bit.
inline double pair_overlap_fraction(double r_i, double r_j, double dx, double dy) {
  return (r_i + r_j - std::sqrt(dx * dx + dy * dy)) / (2 * std::min(r_i, r_j));
}

/// The checks one by one, in order, with the particle and the message of the first that fails.
std::optional<NumericalFailure> find_failure(const ParticleArrays& p, const NeighbourList& nl, const WallGeometry& g,
                                             const GuardLimits& lim, long step, const std::vector<std::int32_t>& id) {
  auto fail = [&](std::string kind, int i, double value, std::string msg) {
    NumericalFailure f;
    f.kind = std::move(kind), f.step = step, f.particle = i < 0 ? i : id[static_cast<std::size_t>(i)], f.value = value,
    f.message = std::move(msg);
    return f;
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!std::isfinite(p.x[i]) || !std::isfinite(p.y[i]) || !std::isfinite(p.vx[i]) || !std::isfinite(p.vy[i]) ||
        !std::isfinite(p.w[i]))
      return fail("nan", static_cast<int>(i), NAN, "non-finite position or velocity");
  }
  // A particle outside the container (over a wall's top, or through a face) meets the walls' half-
  // plane contacts from behind, and they would fling it with an overlap of many diameters: stop the
  // run with the reason instead (found in fig3_amplitude at f = 5 Hz, Gamma = 2, walls 100 d).
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.r[i];
    const bool out_left = g.left && g.left_distance(p.x[i], p.y[i]) < -r;
    const bool out_right = g.right && g.right_distance(p.x[i], p.y[i]) < -r;
    const bool below = g.floor && p.y[i] < g.y_floor - r;
    if (out_left || out_right || below) {
      std::ostringstream m;
      m << "particle " << id[i] << " left the container (x = " << p.x[i] << " m, height above the floor " << p.y[i] - g.y_floor
        << " m, walls " << g.top - g.y_floor << " m tall)"
        << (below ? ": through the floor (time step too large?)" : ": over a side wall; raise container.wall_height");
      return fail("escape", static_cast<int>(i),
                  out_left ? g.left_distance(p.x[i], p.y[i]) : out_right ? -g.right_distance(p.x[i], p.y[i]) : p.y[i] - g.y_floor, m.str());
    }
  }
  // A particle that moves a large part of its diameter per step can pass through a partner or a
  // wall between two force evaluations (silently wrong, not unstable-looking): stop it.
  for (std::size_t i = 0; i < p.size(); ++i) {
    double step_len = std::sqrt(p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) * lim.dt;
    if (step_len > 0.25 * 2 * p.r[i]) {
      std::ostringstream m;
      m << "particle moves " << step_len / (2 * p.r[i]) << " diameters per step (limit 0.25): contacts would be stepped over";
      return fail("speed", static_cast<int>(i), step_len / (2 * p.r[i]), m.str());
    }
  }
  // Overlaps: particle pairs from the list (complete within the skin) and the walls.
  double worst = 0;
  int worst_i = -1;
  const auto& start = nl.row_start();
  const auto& partner = nl.partner();
  const auto& rs2 = nl.touch_distance2();
  for (std::size_t i = 0; i + 1 < start.size(); ++i)
    for (std::int32_t k = start[i]; k < start[i + 1]; ++k) {
      std::int32_t j = partner[k];
      double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
      if (dx * dx + dy * dy >= rs2[k]) continue;  // not touching: no overlap, no square root
      const double frac = pair_overlap_fraction(p.r[i], p.r[j], dx, dy);
      if (frac > worst) worst = frac, worst_i = static_cast<int>(i);
    }
  for (std::size_t i = 0; i < p.size(); ++i) {
    double d = 2 * p.r[i];
    if (g.floor) {
      double frac = (p.r[i] - (p.y[i] - g.y_floor)) / d;
      if (frac > worst) worst = frac, worst_i = static_cast<int>(i);
    }
    if (p.y[i] <= g.top) {
      const double fl = (p.r[i] - g.left_distance(p.x[i], p.y[i])) / d, fr = (p.r[i] - g.right_distance(p.x[i], p.y[i])) / d;
      if (g.left && fl > worst) worst = fl, worst_i = static_cast<int>(i);
      if (g.right && fr > worst) worst = fr, worst_i = static_cast<int>(i);
    }
  }
  if (worst > lim.max_overlap_fraction) {
    std::ostringstream m;
    m << "overlap " << worst << " of the particle diameter exceeds native.max_overlap_fraction = "
      << lim.max_overlap_fraction << " (time step too large for the stiffness or impact speed?)";
    return fail("overlap", worst_i, worst, m.str());
  }
  double ke = kinetic_energy(p);
  if (lim.energy_scale > 0 && ke > lim.ke_factor * lim.energy_scale) {
    std::ostringstream m;
    m << "kinetic energy " << ke << " J exceeds " << lim.ke_factor << " x the energy scale " << lim.energy_scale
      << " J (1/2 M (a omega)^2 + M g L + initial KE)";
    return fail("energy", -1, ke / lim.energy_scale, m.str());
  }
  return std::nullopt;
}

}  // namespace

namespace {

/// std::max by value: std::max returns a reference, and a select between references to temporaries
/// is a load from a stack slot that GCC (12) does not vectorise.
inline double larger(double a, double b) { return a < b ? b : a; }

/// screen_guards on a view (by value: its restrict-qualified members hold, see ParticleSpan).
GuardScreen screen(ConstParticleView p, const NeighbourList& nl, const WallGeometry& g, const GuardLimits& lim,
                   std::size_t i0, std::size_t i1, const TouchingSeparations* touching) {
  // The same predicates as find_failure, in loops the compiler vectorises (no early exit, no
  // message): a healthy state, the common case, costs a few sweeps.
  int flagged = 0;
  double worst = 0, ke = 0;
  const double big = std::numeric_limits<double>::max();
  // The kinetic energy in vector lanes: summed in another order than kinetic_energy(), so only a
  // screen; find_failure decides with the serial sum.
  // Every operation runs in every lane and a select picks (a division under a condition is control
  // flow that GCC, with trapping math, the default, keeps scalar).
  const bool has_floor = g.floor, has_left = g.left, has_right = g.right;
#pragma omp simd reduction(| : flagged) reduction(max : worst) reduction(+ : ke)
  for (std::size_t i = i0; i < i1; ++i) {
    const double inv_I = p.inv_I[i], r = p.r[i], x = p.x[i], y = p.y[i];
    const double spin_ke = 0.5 * p.w[i] * p.w[i] / (inv_I > 0 ? inv_I : 1.0);
    ke += 0.5 * p.m[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) + (inv_I > 0 ? spin_ke : 0.0);
    // |v| <= max is false for NaN and infinities: std::isfinite, in a form that vectorises.
    const bool finite = (std::abs(x) <= big) & (std::abs(y) <= big) & (std::abs(p.vx[i]) <= big) &
                        (std::abs(p.vy[i]) <= big) & (std::abs(p.w[i]) <= big);
    const double s_left = g.left_distance(x, y), s_right = g.right_distance(x, y);
    const bool out = (has_left & (s_left < -r)) | (has_right & (s_right < -r)) | (has_floor & (y < g.y_floor - r));
    const bool fast = std::sqrt(p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) * lim.dt > 0.25 * 2 * r;
    flagged |= static_cast<int>(!finite | out | fast);
    const double d = 2 * r;
    const double floor_frac = (r - (y - g.y_floor)) / d, left_frac = (r - s_left) / d, right_frac = (r - s_right) / d;
    const bool side = y <= g.top;
    const double wall_frac = larger(has_floor ? floor_frac : 0.0,
                                    larger(has_left & side ? left_frac : 0.0, has_right & side ? right_frac : 0.0));
    worst = larger(worst, wall_frac);
  }
  if (!flagged && touching && lim.max_overlap_fraction >= kOverlapLimitForTouchingScreen) {
    const std::int32_t* __restrict ti = touching->i;
    const std::int32_t* __restrict tj = touching->j;
    const double* __restrict tdx = touching->dx;
    const double* __restrict tdy = touching->dy;
#pragma omp simd reduction(max : worst)
    for (std::size_t h = 0; h < touching->n; ++h) {
      worst = std::max(worst, pair_overlap_fraction(p.r[ti[h]], p.r[tj[h]], tdx[h], tdy[h]));
    }
  } else if (!flagged) {  // (non-finite positions would make the overlaps meaningless)
    const std::int32_t* __restrict owner = nl.owner().data();
    const std::int32_t* __restrict partner = nl.partner().data();
    const auto k0 = static_cast<std::size_t>(nl.row_start()[i0]), k1 = static_cast<std::size_t>(nl.row_start()[i1]);
#pragma omp simd reduction(max : worst)
    for (std::size_t k = k0; k < k1; ++k) {
      const std::int32_t i = owner[k], j = partner[k];
      worst = std::max(worst, pair_overlap_fraction(p.r[i], p.r[j], p.x[i] - p.x[j], p.y[i] - p.y[j]));
    }
  }
  return {flagged != 0, worst, ke};
}


}  // namespace

GuardScreen screen_guards(const ParticleArrays& p, const NeighbourList& nl, const WallGeometry& g, const GuardLimits& lim,
                          std::size_t i0, std::size_t i1, const TouchingSeparations* touching) {
  return screen(p.view(), nl, g, lim, i0, i1, touching);
}

void GuardScreen::merge(const GuardScreen& o) {
  flagged = flagged || o.flagged;
  worst = std::max(worst, o.worst);
  ke += o.ke;
}

std::optional<NumericalFailure> decide_guards(const GuardScreen& screen, const ParticleArrays& p, const NeighbourList& nl,
                                              const WallGeometry& g, const GuardLimits& lim, long step,
                                              const std::vector<std::int32_t>& id) {
  // The margin covers the screen's different rounding of the energy sum (relative n eps, ~1e-12
  // at 64k particles): anything near a limit goes to find_failure, which decides exactly as before.
  const bool energy = lim.energy_scale > 0 && screen.ke > (1 - 1e-9) * lim.ke_factor * lim.energy_scale;
  if (screen.flagged || screen.worst > lim.max_overlap_fraction || energy) return find_failure(p, nl, g, lim, step, id);
  return std::nullopt;
}

std::optional<NumericalFailure> check_guards(const ParticleArrays& p, const NeighbourList& nl, const WallGeometry& g,
                                             const GuardLimits& lim, long step, const std::vector<std::int32_t>& id,
                                             const TouchingSeparations* touching) {
  return decide_guards(screen_guards(p, nl, g, lim, 0, p.size(), touching), p, nl, g, lim, step, id);
}

}  // namespace shaker::native
