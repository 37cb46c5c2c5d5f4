// Look-ups in the sub-model and preset tables (contact_model_table.h), with did-you-mean errors.

#include "contact/contact_model_table.h"

#include "util/spec_error.h"

namespace shaker {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string all;
  for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
  return all;
}

std::string unknown(const std::string& what, std::string_view name, const std::vector<std::string>& names) {
  const std::string hint = did_you_mean(std::string(name), names);
  return "unknown " + what + " \"" + std::string(name) + "\"" +
         (hint.empty() ? "" : "; did you mean \"" + hint + "\"?") + " (allowed: " + joined(names) + ")";
}

}  // namespace

std::vector<std::string> pair_param_names(unsigned params) {
  static const char* const names[] = {"k_n", "nu_n", "k_t", "mu", "gamma_t"};
  std::vector<std::string> out;
  for (unsigned b = 0; b < 5; ++b)
    if (params & (1u << b)) out.emplace_back(names[b]);
  return out;
}

const char* to_string(Role r) {
  switch (r) {
    case Role::Normal: return "normal";
    case Role::Damping: return "damping";
    case Role::Tangential: return "tangential";
  }
  return "?";
}

const SubModel& sub_model(NormalModel m) { return sub_model_row(Role::Normal, static_cast<std::uint8_t>(m)); }
const SubModel& sub_model(DampingModel m) { return sub_model_row(Role::Damping, static_cast<std::uint8_t>(m)); }
const SubModel& sub_model(TangentialModel m) {
  return sub_model_row(Role::Tangential, static_cast<std::uint8_t>(m));
}
std::string_view to_string(NormalModel m) { return sub_model(m).name; }
std::string_view to_string(DampingModel m) { return sub_model(m).name; }
std::string_view to_string(TangentialModel m) { return sub_model(m).name; }

std::vector<std::string> sub_model_names(Role role) {
  std::vector<std::string> names;
  for (const SubModel& m : kSubModels)
    if (m.role == role) names.emplace_back(m.name);
  return names;
}

const SubModel& find_sub_model(Role role, std::string_view name, const std::string& path) {
  for (const SubModel& m : kSubModels)
    if (m.role == role && m.name == name) return m;
  throw SpecError(path, unknown(std::string(to_string(role)) + " sub-model", name, sub_model_names(role)));
}

namespace {

ContactModel assemble(std::string name, std::string description, const SubModel& n, const SubModel& d,
                      const SubModel& t) {
  ContactModel m;
  m.name = std::move(name);
  m.description = std::move(description);
  m.normal = static_cast<NormalModel>(n.kind);
  m.damping = static_cast<DampingModel>(d.kind);
  m.tangential = static_cast<TangentialModel>(t.kind);
  m.history_size = n.history_size + d.history_size + t.history_size;  // the tangential row's: the others keep none
  m.reads = n.reads | d.reads | t.reads;
  return m;
}

}  // namespace

ContactModel ContactModel::with_tangential(TangentialModel t) const {
  return assemble(name, description, sub_model(normal), sub_model(damping), sub_model(t));
}

ContactModel compose_contact_model(std::string name, std::string description, std::string_view normal,
                                   std::string_view damping, std::string_view tangential, const std::string& path) {
  return assemble(std::move(name), std::move(description), find_sub_model(Role::Normal, normal, path + "/normal"),
                  find_sub_model(Role::Damping, damping, path + "/damping"),
                  find_sub_model(Role::Tangential, tangential, path + "/tangential"));
}

std::vector<std::string> contact_model_names() {
  std::vector<std::string> names;
  for (const ContactPreset& p : kContactPresets) names.emplace_back(p.name);
  return names;
}

ContactModel find_contact_model(const std::string& name, const std::string& path) {
  for (const ContactPreset& p : kContactPresets)
    if (p.name == name)
      return compose_contact_model(std::string(p.name), std::string(p.description), p.normal, p.damping, p.tangential,
                                   path);
  throw SpecError(path, unknown("contact model", name, contact_model_names()));
}

}  // namespace shaker
