// The sub-model registry: every preset resolves to its triple of sub-models, each row declares
// the PairLaw parameters it reads and the history it keeps, and an unknown name is a SpecError
// naming the JSON pointer with a did-you-mean.

#include <string>

#include <gtest/gtest.h>

#include "contact/contact_model.h"
#include "contact/contact_model_table.h"
#include "util/spec_error.h"

namespace shaker {
namespace {

struct ExpectedPreset {
  const char* name;
  NormalModel normal;
  DampingModel damping;
  TangentialModel tangential;
  int history_size;
};

TEST(ContactModelTable, EveryPresetResolvesToItsTriple) {
  const ExpectedPreset expected[] = {
      {"paper_linear", NormalModel::Linear, DampingModel::ConstantDashpot, TangentialModel::SpringCoulomb, 1},
      {"hertz_mindlin", NormalModel::Hertz, DampingModel::HertzDashpot, TangentialModel::Mindlin, 1},
      {"viscous_coulomb", NormalModel::Linear, DampingModel::ConstantDashpot, TangentialModel::ViscousCoulomb, 0},
      {"frictionless", NormalModel::Linear, DampingModel::ConstantDashpot, TangentialModel::None, 0},
  };
  ASSERT_EQ(contact_model_names().size(), std::size(expected)) << "a preset without an expected triple here";
  EXPECT_EQ(contact_model_names().front(), "paper_linear") << "the first preset is the paper's";
  for (const ExpectedPreset& e : expected) {
    SCOPED_TRACE(e.name);
    const ContactModel m = find_contact_model(e.name, "/contact_model");
    EXPECT_EQ(m.name, e.name);
    EXPECT_EQ(m.normal, e.normal);
    EXPECT_EQ(m.damping, e.damping);
    EXPECT_EQ(m.tangential, e.tangential);
    EXPECT_EQ(m.history_size, e.history_size);
    EXPECT_EQ(m.keeps_history(), e.history_size > 0);
    // The model reads what its rows read, and every model reads a normal stiffness and dashpot.
    EXPECT_EQ(m.reads, sub_model(e.normal).reads | sub_model(e.damping).reads | sub_model(e.tangential).reads);
    EXPECT_TRUE(m.reads_param(kNormalStiffness));
    EXPECT_TRUE(m.reads_param(kNormalDashpot));
  }
}

TEST(ContactModelTable, RowsDeclareTheirSchemaAndHistory) {
  EXPECT_EQ(pair_param_names(sub_model(TangentialModel::SpringCoulomb).reads), (std::vector<std::string>{"k_t", "mu"}));
  EXPECT_EQ(pair_param_names(sub_model(TangentialModel::ViscousCoulomb).reads),
            (std::vector<std::string>{"mu", "gamma_t"}));
  EXPECT_TRUE(pair_param_names(sub_model(TangentialModel::None).reads).empty());
  EXPECT_EQ(pair_param_names(sub_model(DampingModel::HertzDashpot).reads), (std::vector<std::string>{"nu_n"}));
  EXPECT_EQ(pair_param_names(sub_model(NormalModel::Hertz).reads), (std::vector<std::string>{"k_n"}));
  EXPECT_EQ(sub_model(TangentialModel::Mindlin).history_size, 1);
  EXPECT_EQ(sub_model(NormalModel::Linear).history_size, 0);
  // Names are unique within a role, and every row has a description.
  for (const SubModel& a : kSubModels) {
    EXPECT_FALSE(a.description.empty()) << a.name;
    int same = 0;
    for (const SubModel& b : kSubModels) same += a.role == b.role && a.name == b.name;
    EXPECT_EQ(same, 1) << a.name;
  }
  EXPECT_EQ(sub_model_names(Role::Damping), (std::vector<std::string>{"constant_dashpot", "hertz_dashpot"}));
}

TEST(ContactModelTable, WithoutTangentialTakesTheHistoryOfTheNoneRow) {
  const ContactModel m = find_contact_model("hertz_mindlin", "/contact_model").with_tangential(TangentialModel::None);
  EXPECT_EQ(m.normal, NormalModel::Hertz);
  EXPECT_EQ(m.damping, DampingModel::HertzDashpot);
  EXPECT_EQ(m.tangential, TangentialModel::None);
  EXPECT_EQ(m.history_size, 0);
  EXPECT_FALSE(m.applies_torque());
  EXPECT_FALSE(m.reads_param(kFriction));
}

TEST(ContactModelTable, ComposesATripleOfNames) {
  const ContactModel m = compose_contact_model("custom", "", "hertz", "constant_dashpot", "spring_coulomb", "/x");
  EXPECT_EQ(m.normal, NormalModel::Hertz);
  EXPECT_EQ(m.damping, DampingModel::ConstantDashpot);
  EXPECT_EQ(m.tangential, TangentialModel::SpringCoulomb);
  EXPECT_EQ(m.history_size, 1);
}

TEST(ContactModelTable, UnknownSubModelNameIsASpecErrorWithDidYouMean) {
  try {
    compose_contact_model("custom", "", "hertz", "hertz_dashpto", "mindlin", "/contact_model");
    FAIL() << "no SpecError";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.path(), "/contact_model/damping");
    EXPECT_STREQ(e.what(),
                 "/contact_model/damping: unknown damping sub-model \"hertz_dashpto\"; did you mean \"hertz_dashpot\"? "
                 "(allowed: constant_dashpot, hertz_dashpot)");
  }
  try {
    find_sub_model(Role::Tangential, "mindlen", "/p");
    FAIL() << "no SpecError";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.path(), "/p");
    EXPECT_NE(std::string(e.what()).find("did you mean \"mindlin\"?"), std::string::npos) << e.what();
  }
  // A name of another role is not a sub-model of this one.
  EXPECT_THROW(find_sub_model(Role::Normal, "mindlin", "/p"), SpecError);
}

TEST(ContactModelTable, UnknownPresetIsASpecErrorWithDidYouMean) {
  try {
    find_contact_model("paper_linaer", "/contact_model");
    FAIL() << "no SpecError";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.path(), "/contact_model");
    EXPECT_STREQ(e.what(),
                 "/contact_model: unknown contact model \"paper_linaer\"; did you mean \"paper_linear\"? (allowed: "
                 "paper_linear, hertz_mindlin, viscous_coulomb, frictionless)");
  }
}

}  // namespace
}  // namespace shaker
