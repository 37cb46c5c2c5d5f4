#include "contact/contact_model.h"

#include "util/spec_error.h"

namespace shaker {

const std::vector<ContactModelDef>& contact_model_table() {
  // To add a model: add its roles' kernels in native_backend/contact/, then a row here.
  static const std::vector<ContactModelDef> table = {
      {"paper_linear", "linear spring + constant dashpot, linear tangential spring + Coulomb slider (the paper)",
       NormalRole::Linear, DampingRole::ConstantDashpot, TangentialRole::SpringCoulomb},
      {"hertz_mindlin", "Hertzian spring + restitution dashpot, Mindlin tangential spring + Coulomb slider",
       NormalRole::Hertz, DampingRole::HertzDashpot, TangentialRole::Mindlin},
      {"viscous_coulomb", "linear spring + constant dashpot, viscous tangential force capped by Coulomb (Haff-Werner)",
       NormalRole::Linear, DampingRole::ConstantDashpot, TangentialRole::ViscousCoulomb},
      {"frictionless", "linear spring + constant dashpot, no tangential force",
       NormalRole::Linear, DampingRole::ConstantDashpot, TangentialRole::None},
  };
  return table;
}

std::vector<std::string> contact_model_names() {
  std::vector<std::string> names;
  for (const auto& m : contact_model_table()) names.push_back(m.name);
  return names;
}

const ContactModelDef& find_contact_model(const std::string& name, const std::string& path) {
  for (const auto& m : contact_model_table())
    if (m.name == name) return m;
  auto names = contact_model_names();
  std::string hint = did_you_mean(name, names);
  std::string all;
  for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
  throw SpecError(path, "unknown contact model \"" + name + "\"" +
                            (hint.empty() ? "" : "; did you mean \"" + hint + "\"?") + " (allowed: " + all + ")");
}

const char* to_string(NormalRole r) { return r == NormalRole::Linear ? "linear" : "hertz"; }
const char* to_string(DampingRole r) {
  return r == DampingRole::ConstantDashpot ? "constant_dashpot" : "hertz_dashpot";
}
const char* to_string(TangentialRole r) {
  switch (r) {
    case TangentialRole::SpringCoulomb: return "spring_coulomb";
    case TangentialRole::Mindlin: return "mindlin";
    case TangentialRole::ViscousCoulomb: return "viscous_coulomb";
    case TangentialRole::None: return "none";
  }
  return "?";
}

}  // namespace shaker
