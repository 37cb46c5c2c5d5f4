#include "box2d_backend/contact_listener.h"

#include <box2d/b2_contact.h>
#include <box2d/b2_fixture.h>

#include "box2d_backend/fixture_tag.h"

namespace shaker::box2d {

void ContactListener::BeginContact(b2Contact* contact) {
  if (recorder_) recorder_->on_begin_contact(*contact);
}

void ContactListener::PreSolve(b2Contact* contact, const b2Manifold*) {
  // Called for every touching contact before each solve (also before TOI sub-steps), after the
  // contact's mixed values were fixed at creation; setting them here is what the solver uses.
  if (!materials_) return;
  if (wall_of(*contact->GetFixtureA()) || wall_of(*contact->GetFixtureB())) materials_->override_pw(*contact);
}

void ContactListener::PostSolve(b2Contact* contact, const b2ContactImpulse* impulse) {
  if (recorder_) recorder_->on_post_solve(*contact, *impulse);
}

}  // namespace shaker::box2d
