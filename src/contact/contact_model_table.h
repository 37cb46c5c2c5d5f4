#pragma once
// THE list of contact sub-models and presets. To add a sub-model: a value in its role's enum
// (contact_model.h), a row here, and its kernel (a specialisation in normal_kernels.h,
// damping_kernels.h or tangential_kernels.h). To add a preset: a row of kContactPresets; the
// force pass is instantiated for every preset's triple (kernel_dispatch.h), and a preset that
// names an unknown sub-model does not compile.

#include <array>
#include <stdexcept>

#include "contact/contact_model.h"

namespace shaker {

inline constexpr std::array kSubModels = {
    // Normal springs (the elastic part of F_n).
    SubModel{Role::Normal, static_cast<std::uint8_t>(NormalModel::Linear), "linear",
             "linear spring F = k_n delta (N/m)", kNormalStiffness, 0},
    SubModel{Role::Normal, static_cast<std::uint8_t>(NormalModel::Hertz), "hertz",
             "Hertzian spring F = k_n delta^1.5 (N/m^1.5)", kNormalStiffness, 0},
    // Normal dashpots.
    SubModel{Role::Damping, static_cast<std::uint8_t>(DampingModel::ConstantDashpot), "constant_dashpot",
             "F = nu_n d(delta)/dt, nu_n constant (N s/m; the paper)", kNormalDashpot, 0},
    SubModel{Role::Damping, static_cast<std::uint8_t>(DampingModel::HertzDashpot), "hertz_dashpot",
             "F = nu_n delta^(1/4) d(delta)/dt (N s/m^1.25): a speed-independent e with a Hertzian spring",
             kNormalDashpot, 0},
    // Tangential laws.
    SubModel{Role::Tangential, static_cast<std::uint8_t>(TangentialModel::SpringCoulomb), "spring_coulomb",
             "Cundall-Strack: linear spring k_t (N/m) in series with a Coulomb slider mu (the paper)",
             kTangentialStiffness | kFriction, 1},
    SubModel{Role::Tangential, static_cast<std::uint8_t>(TangentialModel::Mindlin), "mindlin",
             "spring of stiffness k_t sqrt(delta) (N/m^1.5) in series with a Coulomb slider mu",
             kTangentialStiffness | kFriction, 1},
    SubModel{Role::Tangential, static_cast<std::uint8_t>(TangentialModel::ViscousCoulomb), "viscous_coulomb",
             "F_t = -min(gamma_t |u_t|, mu F_n) sign(u_t), no spring (Haff-Werner; gamma_t in N s/m)",
             kTangentialViscosity | kFriction, 0},
    SubModel{Role::Tangential, static_cast<std::uint8_t>(TangentialModel::None), "none", "frictionless", 0u, 0},
};

inline constexpr std::array kContactPresets = {
    ContactPreset{"paper_linear",
                  "linear spring + constant dashpot, linear tangential spring + Coulomb slider (the paper)", "linear",
                  "constant_dashpot", "spring_coulomb"},
    ContactPreset{"hertz_mindlin",
                  "Hertzian spring + restitution dashpot, Mindlin tangential spring + Coulomb slider", "hertz",
                  "hertz_dashpot", "mindlin"},
    ContactPreset{"viscous_coulomb",
                  "linear spring + constant dashpot, viscous tangential force capped by Coulomb (Haff-Werner)",
                  "linear", "constant_dashpot", "viscous_coulomb"},
    ContactPreset{"frictionless", "linear spring + constant dashpot, no tangential force", "linear",
                  "constant_dashpot", "none"},
};

/// The row of (role, name); outside constant evaluation, for names the tables themselves hold.
/// In a constant expression an unknown name does not compile (the throw is not a constant).
constexpr const SubModel& sub_model_row(Role role, std::string_view name) {
  for (const SubModel& m : kSubModels)
    if (m.role == role && m.name == name) return m;
  throw std::logic_error("contact_model_table: no such sub-model");
}

/// The row of (role, kind).
constexpr const SubModel& sub_model_row(Role role, std::uint8_t kind) {
  for (const SubModel& m : kSubModels)
    if (m.role == role && m.kind == kind) return m;
  throw std::logic_error("contact_model_table: no row for this enum value");
}

}  // namespace shaker
