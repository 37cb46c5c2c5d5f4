#pragma once
// Runtime stability guard of the native backend: NaN/Inf, excessive overlap, kinetic-energy
// blow-up. Checked every guard_interval steps: vectorised sweeps screen the state, and only a
// flagged one goes to the one-by-one checks that name the particle.

#include <cstdint>
#include <optional>
#include <vector>

#include "backend/backend.h"
#include "native_backend/neighbour_list.h"
#include "native_backend/particle_arrays.h"
#include "native_backend/walls.h"

namespace shaker::native {

struct GuardLimits {
  double max_overlap_fraction = 0.1;  ///< overlap / smaller diameter
  double energy_scale = 0;            ///< J: 1/2 M (a omega)^2 + M g L + initial KE
  double ke_factor = 100;
  double dt = 0;                      ///< s, for the per-step travel limit
};

/// What a fast screen of particles [i0, i1) and of their list rows found: a non-finite, escaped or
/// too fast particle, the largest overlap fraction (pairs and walls), and the kinetic energy
/// (summed in vector lanes: a screen only). Screens of blocks of particles merge in any order
/// into the same decision (an OR, a max, and a sum that decide_guards reads with a margin).
struct GuardScreen {
  bool flagged = false;
  double worst = 0, ke = 0;
  void merge(const GuardScreen& other);
};

/// The pairs the step's force pass found overlapping (d^2 < (r_i + r_j)^2), with their separations
/// (x_i - x_j, y_i - y_j) at the positions the guard reads. The screen's largest overlap starts at
/// 0 and a pair apart has a negative one, so these pairs give the maximum of every listed pair's,
/// at a tenth of the cost; the one pair they can differ by lies at d^2 = (r_i + r_j)^2 to within a
/// rounding, with an overlap fraction of a few 1e-16, so a limit below
/// kOverlapLimitForTouchingScreen screens the whole list instead.
struct TouchingSeparations {
  const std::int32_t* i = nullptr;
  const std::int32_t* j = nullptr;
  const double* dx = nullptr;
  const double* dy = nullptr;
  std::size_t n = 0;
};
inline constexpr double kOverlapLimitForTouchingScreen = 1e-9;

/// With `touching` (may be null), the pair overlaps of particles [i0, i1) are screened over those
/// pairs (see TouchingSeparations), else over the list's rows.
GuardScreen screen_guards(const ParticleArrays& p, const NeighbourList& nl, const WallGeometry& g, const GuardLimits& lim,
                          std::size_t i0, std::size_t i1, const TouchingSeparations* touching = nullptr);

/// From the whole state's screen: no failure, or the one the full serial check finds (the first
/// in the particles' order, described exactly).
std::optional<NumericalFailure> decide_guards(const GuardScreen& screen, const ParticleArrays& p, const NeighbourList& nl,
                                              const WallGeometry& g, const GuardLimits& lim, long step,
                                              const std::vector<std::int32_t>& id);

/// screen_guards over all particles, then decide_guards. `id`: the spawn id of each slot (the
/// arrays may be spatially re-sorted), for the failure's particle and message.
std::optional<NumericalFailure> check_guards(const ParticleArrays& p, const NeighbourList& nl, const WallGeometry& g,
                                             const GuardLimits& lim, long step, const std::vector<std::int32_t>& id,
                                             const TouchingSeparations* touching = nullptr);

double kinetic_energy(const ParticleArrays& p);

}  // namespace shaker::native
