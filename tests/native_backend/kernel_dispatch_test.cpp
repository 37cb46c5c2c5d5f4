// The native force pass runs the kernels of the scene's preset (with_kernels picks the
// instantiation from the resolved model): active() reports the triple, the history is the
// tangential row's, and a scene without friction runs the "none" tangential kernel. The spec
// fields no sub-model reads are reported as ignored.

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "contact/contact_model.h"
#include "native_backend/native_backend.h"
#include "scene/scene_json.h"
#include "support/small_scenes.h"

namespace shaker {
namespace {

nlohmann::json pair_spec(const std::string& model) {
  auto spec = test::two_particle_collision(1e-3, 1e-3, 0.1, 1e-5);
  spec["contact_model"] = model;
  return spec;
}

bool ignored(const Scene& s, const std::string& leaf) {
  const auto v = native_ignored_fields(s);
  return std::find(v.begin(), v.end(), leaf) != v.end();
}

TEST(NativeKernelDispatch, ForceKernelsAreThePresetsTriple) {
  for (const std::string& name : contact_model_names()) {
    SCOPED_TRACE(name);
    const ContactModel m = find_contact_model(name, "/contact_model");
    auto spec = pair_spec(name);
    spec["materials"]["particle_particle"]["mu"] = 0.5;  // friction, so the preset's own tangential law runs
    const Scene scene = parse_scene(spec);
    auto b = create_native_backend(scene, 1);
    const auto k = b->active()["force_kernels"];
    EXPECT_EQ(k["normal"], std::string(to_string(m.normal)));
    EXPECT_EQ(k["damping"], std::string(to_string(m.damping)));
    EXPECT_EQ(k["tangential"], std::string(to_string(m.tangential)));
    EXPECT_EQ(b->active()["tangential_history"].get<bool>(), sub_model(m.tangential).history_size > 0);
    EXPECT_EQ(b->active()["rotation"].get<bool>(), m.tangential != TangentialModel::None);
    // k_t is read by the spring laws only, mu by every law with friction.
    EXPECT_EQ(ignored(scene, "/materials/particle_particle/k_t"), !m.reads_param(kTangentialStiffness));
    EXPECT_EQ(ignored(scene, "/materials/particle_particle/mu"), !m.reads_param(kFriction));
    b->step();  // the picked instantiation runs
    EXPECT_EQ(b->steps_taken(), 1);
  }
}

TEST(NativeKernelDispatch, WithoutFrictionTheTangentialKernelIsNone) {
  auto spec = pair_spec("hertz_mindlin");
  spec["materials"]["particle_particle"]["mu"] = 0.0;
  auto b = create_native_backend(parse_scene(spec), 1);
  const auto k = b->active()["force_kernels"];
  EXPECT_EQ(k["normal"], "hertz");
  EXPECT_EQ(k["damping"], "hertz_dashpot");
  EXPECT_EQ(k["tangential"], "none");
  EXPECT_FALSE(b->active()["tangential_history"].get<bool>());
  EXPECT_FALSE(b->active()["rotation"].get<bool>());
}

}  // namespace
}  // namespace shaker
