#pragma once
// The one b2ContactListener a world may have, composed of two optional parts:
//  - the particle-wall material override (PreSolve), when fixture mixing cannot give the pair values;
//  - the wall-load recorder (BeginContact, PostSolve), while an observer records wall loads.
// It is registered with the world only while at least one part is on; otherwise Box2D keeps
// calling its built-in no-op listener, as with no listener at all.

#include <box2d/b2_world_callbacks.h>

#include "box2d_backend/material_map.h"
#include "box2d_backend/wall_load_recorder.h"

namespace shaker::box2d {

class ContactListener final : public b2ContactListener {
 public:
  void set_material_override(const MaterialMap* m) { materials_ = m; }
  void set_wall_load_recorder(WallLoadRecorder* r) { recorder_ = r; }
  bool active() const { return materials_ || recorder_; }

  void BeginContact(b2Contact* contact) override;
  void PreSolve(b2Contact* contact, const b2Manifold* old_manifold) override;
  void PostSolve(b2Contact* contact, const b2ContactImpulse* impulse) override;

 private:
  const MaterialMap* materials_ = nullptr;
  WallLoadRecorder* recorder_ = nullptr;
};

}  // namespace shaker::box2d
