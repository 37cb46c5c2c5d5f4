// THE list of observables: name -> observer. The spec parser accepts exactly these names
// (scene_json.cpp kObservables); the runner gets them in this fixed order whatever the spec's order.
// To add one: write the class (one concept per file), add an include and a row.

#include <memory>

#include "observe/bed_state.h"
#include "observe/convection_cells.h"
#include "observe/displacement_field.h"
#include "observe/momentum_closure.h"
#include "observe/observer.h"
#include "observe/particle_frames.h"
#include "observe/stability_audit.h"
#include "observe/surface_profile.h"
#include "observe/wall_contacts.h"
#include "observe/wall_shear.h"

namespace shaker {

namespace {

struct ObserverRow {
  const char* name;
  std::unique_ptr<Observer> (*create)();
};

template <class T>
std::unique_ptr<Observer> make() {
  return std::make_unique<T>();
}

const ObserverRow kObserverTable[] = {
    {"displacement_field", make<DisplacementField>},
    {"convection", make<ConvectionCells>},
    {"wall_shear", make<WallShear>},
    {"wall_contacts", make<WallContacts>},
    {"bed_state", make<BedState>},
    {"momentum_closure", make<MomentumClosure>},
    {"surface_profile", make<SurfaceProfile>},
    {"stability_audit", make<StabilityAudit>},
    {"frames", make<ParticleFrames>},
};

}  // namespace

std::vector<std::unique_ptr<Observer>> make_observers(const Scene& scene) {
  std::vector<std::unique_ptr<Observer>> out;
  for (const ObserverRow& row : kObserverTable)
    if (scene.wants(row.name)) out.push_back(row.create());
  return out;
}

}  // namespace shaker
