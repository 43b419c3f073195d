#include "kernel/contact/registry.hpp"

namespace demcal::contact {

const std::vector<std::string>& slot_names() {
  static const std::vector<std::string> names{"normal", "tangential", "adhesion", "rolling"};
  return names;
}

const std::vector<ParameterDoc>& material_parameters() {
  static const std::vector<ParameterDoc> docs{
      {"density", "kg/m^3", "required", "particle (or wall) material density"},
      {"young", "Pa", "required", "Young's modulus E"},
      {"poisson", "-", "required", "Poisson's ratio nu, in [0, 0.5)"},
  };
  return docs;
}

const std::vector<ModelDoc>& model_registry() {
  static const ParameterDoc restitution{"restitution", "-", "0.5",
                                        "normal coefficient of restitution e in (0, 1]; sets the dashpot"};
  static const ParameterDoc friction{"friction", "-", "0.5", "sliding (static) friction coefficient mu; |F_t| <= mu F_n"};
  static const std::vector<ModelDoc> rows{
      {"normal", "hertz", int(NormalKind::Hertz),
       "Hertz spring-dashpot: F = 4/3 E* sqrt(R*) d^1.5 - c_e sqrt(m* S_n) v_n, S_n = 2 E* sqrt(R* d); "
       "c_e solved from e exactly for this dashpot form",
       0,
       {restitution}},
      {"normal", "linear_spring_dashpot", int(NormalKind::LinearSpringDashpot),
       "linear spring-dashpot: F = k_n d - 2 zeta sqrt(m* k_n) v_n, zeta = -ln e / sqrt(pi^2 + ln^2 e)",
       0,
       {{"normal_stiffness", "N/m", "derived",
         "k_n; when absent, E_i pi r_i / 2 and E_j pi r_j / 2 in series (seed 002: E A / d per body)"},
        restitution}},
      {"tangential", "mindlin", int(TangentialKind::Mindlin),
       "Mindlin no-slip spring k_t = 8 G* sqrt(R* d) with dashpot and Coulomb cap", 3, {friction, restitution}},
      {"tangential", "linear_spring_coulomb", int(TangentialKind::LinearSpringCoulomb),
       "incremental linear spring k_t = ratio k_n with Coulomb cap (seed 002, eq. 6-12)",
       3,
       {friction,
        {"tangential_stiffness_ratio", "-", "0.2857142857142857 (2/7)", "k_t / k_n"}}},
      {"adhesion", "none", int(AdhesionKind::None), "no adhesion", 0, {}},
      {"rolling", "none", int(RollingKind::None), "no rolling resistance", 0, {}},
      {"rolling", "constant_torque", int(RollingKind::ConstantTorque),
       "constant directional torque M = -mu_r R* F_n w_r/|w_r| (EDEM type A, LIGGGHTS cdt), "
       "limited so one step cannot reverse the rolling",
       0,
       {{"rolling_friction", "-", "0", "rolling friction coefficient mu_r"}}},
  };
  return rows;
}

std::optional<ModelDoc> find_model(const std::string& slot, const std::string& name) {
  for (const auto& row : model_registry())
    if (row.slot == slot && row.name == name) return row;
  return std::nullopt;
}

std::string known_models(const std::string& slot) {
  std::string out;
  for (const auto& row : model_registry()) {
    if (row.slot != slot) continue;
    if (!out.empty()) out += ", ";
    out += row.name;
  }
  return out;
}

}  // namespace demcal::contact
