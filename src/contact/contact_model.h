#pragma once
// Contact models composed from named sub-models, one per role (LAMMPS GRANULAR style): a normal
// spring, a normal dashpot (damping) and a tangential law. contact_model_table.h is THE list of
// sub-models and of the presets (a preset is a named triple of sub-model names). A model is
// resolved once per run into the role enums below; the kernels (normal_kernels.h,
// damping_kernels.h, tangential_kernels.h) are chosen from them at compile time
// (kernel_dispatch.h), so no per-contact virtual call or string compare ever happens.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace shaker {

enum class Role : std::uint8_t { Normal, Damping, Tangential };

/// One enum per role; a value is the `kind` of its row in the sub-model table.
enum class NormalModel : std::uint8_t { Linear, Hertz };
enum class DampingModel : std::uint8_t { ConstantDashpot, HertzDashpot };
enum class TangentialModel : std::uint8_t { SpringCoulomb, Mindlin, ViscousCoulomb, None };

/// The PairLaw parameters a sub-model reads, as bits of its schema (see PairLaw for units).
enum PairParam : unsigned {
  kNormalStiffness = 1u << 0,      ///< PairLaw::k_n
  kNormalDashpot = 1u << 1,        ///< PairLaw::nu_n
  kTangentialStiffness = 1u << 2,  ///< PairLaw::k_t
  kFriction = 1u << 3,             ///< PairLaw::mu
  kTangentialViscosity = 1u << 4,  ///< PairLaw::gamma_t
};
/// The PairLaw field names of the bits in `params`, in PairLaw order.
std::vector<std::string> pair_param_names(unsigned params);

/// A row of the sub-model table.
struct SubModel {
  Role role;
  std::uint8_t kind;             ///< the role enum's value (NormalModel, DampingModel or TangentialModel)
  std::string_view name;
  std::string_view description;
  unsigned reads;                ///< PairParam bits: the PairLaw parameters the kernel reads
  int history_size;              ///< doubles of history kept per contact (0: none)
};

/// A row of the preset table: a named triple of sub-model names.
struct ContactPreset {
  std::string_view name;
  std::string_view description;
  std::string_view normal, damping, tangential;
};

/// A contact model resolved to its three sub-models.
struct ContactModel {
  std::string name;
  std::string description;
  NormalModel normal = NormalModel::Linear;
  DampingModel damping = DampingModel::ConstantDashpot;
  TangentialModel tangential = TangentialModel::None;
  /// Doubles of history per contact: the tangential row's (the normal and damping rows keep none).
  int history_size = 0;
  /// PairParam bits read by any of the three sub-models.
  unsigned reads = 0;
  bool keeps_history() const { return history_size > 0; }
  /// A tangential force, hence a torque on each partner.
  bool applies_torque() const { return tangential != TangentialModel::None; }
  bool reads_param(PairParam p) const { return (reads & p) != 0; }
  /// The same model with another tangential sub-model (e.g. none, for a scene without friction).
  ContactModel with_tangential(TangentialModel t) const;
};

const char* to_string(Role);
std::string_view to_string(NormalModel);
std::string_view to_string(DampingModel);
std::string_view to_string(TangentialModel);

/// The row of a role's sub-model.
const SubModel& sub_model(NormalModel);
const SubModel& sub_model(DampingModel);
const SubModel& sub_model(TangentialModel);
/// Looks a sub-model up by role and name; throws SpecError(path) with a did-you-mean when unknown.
const SubModel& find_sub_model(Role role, std::string_view name, const std::string& path);
/// The sub-model names of a role, in table order.
std::vector<std::string> sub_model_names(Role role);

/// Resolves a triple of sub-model names (errors name `path` + "/normal", "/damping", "/tangential").
ContactModel compose_contact_model(std::string name, std::string description, std::string_view normal,
                                   std::string_view damping, std::string_view tangential, const std::string& path);
/// Resolves a preset by name; throws SpecError(path) with a did-you-mean when unknown.
ContactModel find_contact_model(const std::string& name, const std::string& path);
/// The preset names, in report order; the first is the paper's.
std::vector<std::string> contact_model_names();

}  // namespace shaker
