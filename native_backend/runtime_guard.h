#pragma once
// Runtime stability guard of the native backend: NaN/Inf, excessive overlap, kinetic-energy
// blow-up. Checked every guard_interval steps (a full scan costs about one force pass).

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

GuardScreen screen_guards(const ParticleArrays& p, const NeighbourList& nl, const WallGeometry& g, const GuardLimits& lim,
                          std::size_t i0, std::size_t i1);

/// From the whole state's screen: no failure, or the one the full serial check finds (the first
/// in the particles' order, described exactly).
std::optional<NumericalFailure> decide_guards(const GuardScreen& screen, const ParticleArrays& p, const NeighbourList& nl,
                                              const WallGeometry& g, const GuardLimits& lim, long step,
                                              const std::vector<std::int32_t>& id);

/// screen_guards over all particles, then decide_guards. `id`: the spawn id of each slot (the
/// arrays may be spatially re-sorted), for the failure's particle and message.
std::optional<NumericalFailure> check_guards(const ParticleArrays& p, const NeighbourList& nl, const WallGeometry& g,
                                             const GuardLimits& lim, long step, const std::vector<std::int32_t>& id);

double kinetic_energy(const ParticleArrays& p);

}  // namespace shaker::native
