#pragma once
// Contact models by name, composed from normal / damping / tangential roles (LAMMPS GRANULAR style).
// The table is THE list of names; a model is resolved once per run into plain parameters that the
// backends' kernels read, so no per-contact virtual call or string compare ever happens.

#include <string>
#include <vector>

namespace shaker {

enum class NormalRole { Linear, Hertz };
enum class DampingRole {
  ConstantDashpot,  ///< F_d = nu * d(delta)/dt, nu constant (the paper)
  HertzDashpot,     ///< F_d = eta * delta^(1/4) * d(delta)/dt: constant e for a Hertzian spring
};
enum class TangentialRole {
  SpringCoulomb,   ///< Cundall-Strack: linear spring in series with a Coulomb slider (the paper)
  Mindlin,         ///< spring of stiffness proportional to the contact radius, Coulomb slider
  ViscousCoulomb,  ///< F_t = -min(gamma_t |u_t|, mu F_n) sign(u_t), no spring (Haff-Werner)
  None,            ///< frictionless
};

struct ContactModelDef {
  std::string name;
  std::string description;
  NormalRole normal;
  DampingRole damping;
  TangentialRole tangential;
  bool keeps_tangential_history() const {
    return tangential == TangentialRole::SpringCoulomb || tangential == TangentialRole::Mindlin;
  }
};

/// All contact models, in report order; the first is the paper's.
const std::vector<ContactModelDef>& contact_model_table();
/// Looks a model up by name; throws SpecError(path) with a did-you-mean when unknown.
const ContactModelDef& find_contact_model(const std::string& name, const std::string& path);
std::vector<std::string> contact_model_names();

const char* to_string(NormalRole);
const char* to_string(DampingRole);
const char* to_string(TangentialRole);

}  // namespace shaker
