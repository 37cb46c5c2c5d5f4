#pragma once
// Runtime stability guard of the native backend: NaN/Inf, excessive overlap, kinetic-energy
// blow-up. Checked every guard_interval steps (a full scan costs about one force pass).

#include <cstdint>
#include <optional>
#include <vector>

#include "backend/backend.h"
#include "native_backend/force_pass.h"
#include "native_backend/neighbour_list.h"
#include "native_backend/particle_arrays.h"

namespace shaker::native {

struct GuardLimits {
  double max_overlap_fraction = 0.1;  ///< overlap / smaller diameter
  double energy_scale = 0;            ///< J: 1/2 M (a omega)^2 + M g L + initial KE
  double ke_factor = 100;
  double dt = 0;                      ///< s, for the per-step travel limit
};

/// `id`: the spawn id of each slot (the arrays may be spatially re-sorted), for the failure's
/// particle and message.
std::optional<NumericalFailure> check_guards(const ParticleArrays& p, const NeighbourList& nl, const WallGeometry& g,
                                             const GuardLimits& lim, long step, const std::vector<std::int32_t>& id);

double kinetic_energy(const ParticleArrays& p);

}  // namespace shaker::native
