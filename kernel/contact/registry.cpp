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
  static const ParameterDoc stiffness{"normal_stiffness", "N/m", "derived",
                                      "k_n; when absent, E_i pi r_i / 2 and E_j pi r_j / 2 in series (seed 002: E A / d per body)"};
  static const ParameterDoc ratio{"tangential_stiffness_ratio", "-", "0.2857142857142857 (2/7)", "k_t / k_n"};
  static const std::vector<ModelDoc> rows{
      {"normal", "hertz", int(NormalKind::Hertz),
       "Hertz spring-dashpot: F = 4/3 E* sqrt(R*) d^1.5 - c_e sqrt(m* S_n) v_n, S_n = 2 E* sqrt(R* d); "
       "c_e solved from e exactly for this dashpot form",
       0,
       {restitution}},
      {"normal", "linear_spring_dashpot", int(NormalKind::LinearSpringDashpot),
       "linear spring-dashpot: F = k_n d - 2 zeta sqrt(m* k_n) v_n, zeta = -ln e / sqrt(pi^2 + ln^2 e)",
       0,
       {stiffness, restitution}},
      {"normal", "hysteretic_linear_spring", int(NormalKind::HystereticLinearSpring),
       "Walton-Braun: loading k1 d, unloading k2 (d - d0) with k2 = k1 / e^2, residual (plastic) overlap "
       "d0 = d_max (1 - e^2), never attractive",
       1,
       {{"normal_stiffness", "N/m", "derived", "loading stiffness k1; derived as for linear_spring_dashpot"},
        {"restitution", "-", "0.5", "e = sqrt(k1 / k2)"}}},
      {"tangential", "mindlin", int(TangentialKind::Mindlin),
       "Mindlin no-slip spring k_t = 8 G* sqrt(R* d) with dashpot and Coulomb cap", 3, {friction, restitution}},
      {"tangential", "linear_spring_coulomb", int(TangentialKind::LinearSpringCoulomb),
       "incremental linear spring k_t = ratio k_n with Coulomb cap (seed 002, eq. 6-12)",
       3,
       {friction, ratio}},
      {"tangential", "mindlin_deresiewicz", int(TangentialKind::MindlinDeresiewicz),
       "Mindlin-Deresiewicz micro-slip (Thornton & Yin 1991, constant-N form): k_t = 8 G* a theta, theta from "
       "the loading, unloading or reloading branch, |F_t| <= mu F_n; hertz normal only",
       9,
       {friction}},
      {"tangential", "coulomb", int(TangentialKind::Coulomb),
       "sliding friction only, F_t = -mu F_n v_t/|v_t|, regularised so one step cannot reverse the slip",
       0,
       {friction, {"tangential_stiffness_ratio", "-", "2/7", "k_t / k_n, used only by the epsd rolling model"}}},
      {"adhesion", "none", int(AdhesionKind::None), "no adhesion", 0, {}},
      {"adhesion", "constant", int(AdhesionKind::Constant), "constant attraction while the surfaces overlap", 0,
       {{"adhesion_force", "N", "0", "attractive force F_c"}}},
      {"adhesion", "linear_cohesion", int(AdhesionKind::LinearCohesion),
       "EDEM-style cohesion: attraction k_coh * contact area (pi R* d)", 0,
       {{"cohesion_energy_density", "J/m^3", "0", "k_coh"}}},
      {"adhesion", "jkr", int(AdhesionKind::Jkr),
       "Johnson-Kendall-Roberts (seed 000 eq. 19-22): force from the contact radius, contact made at d = 0 and "
       "kept to d_c < 0, pull-off 1.5 pi gamma R*; friction capped by the repulsive part; hertz normal only",
       0,
       {{"surface_energy", "J/m^2", "0",
         "gamma in seed 000's convention: the work of adhesion of the pair (twice one surface's energy)"}}},
      {"adhesion", "bonded", int(AdhesionKind::Bonded),
       "parallel bonds (seed 000 eq. 14-18): formed at bond_time between pairs within bond_gap, incremental "
       "normal/shear force and twist/bending torque, broken by tensile or shear stress; replaces the contact law "
       "while intact. 2D discs: a unit-thickness beam section, A = 2 R_B, I = (2 R_B)^3 / 12, in-plane bending, "
       "no twist",
       10,
       {{"bond_normal_stiffness", "N/m^3", "1e10", "S_n"},
        {"bond_shear_stiffness", "N/m^3", "1e10", "S_t"},
        {"bond_normal_strength", "Pa", "1e5", "tensile strength sigma_max"},
        {"bond_shear_strength", "Pa", "1e5", "shear strength tau_max"},
        {"bond_radius_ratio", "-", "1", "bond radius R_B / smaller particle radius (2D: half-width); 0: this pair never bonds"},
        {"bond_gap", "m", "0", "largest surface gap bonded at formation"},
        {"bond_time", "s", "0", "when bonds form"}}},
      {"rolling", "none", int(RollingKind::None), "no rolling resistance", 0, {}},
      {"rolling", "constant_torque", int(RollingKind::ConstantTorque),
       "constant directional torque M = -mu_r R* F_n w_r/|w_r| (EDEM type A, LIGGGHTS cdt), "
       "limited so one step cannot reverse the rolling",
       0,
       {{"rolling_friction", "-", "0", "rolling friction coefficient mu_r"}}},
      {"rolling", "epsd", int(RollingKind::Epsd),
       "elastic-plastic spring-dashpot (seed 002): k_theta = beta k_s r_i r_j, limit epsilon r_mean |F_n|, "
       "viscous damping below the limit",
       3,
       {{"rolling_friction", "-", "0", "epsilon: the lever arm of the limit is epsilon times the mean radius"},
        {"rolling_stiffness_factor", "-", "50", "beta"},
        {"rolling_damping_ratio", "-", "0.3", "rolling dashpot as a fraction of critical"}}},
  };
  return rows;
}

std::optional<ModelDoc> find_model(const std::string& slot, const std::string& name) {
  for (const auto& row : model_registry())
    if (row.slot == slot && row.name == name) return row;
  return std::nullopt;
}

std::string model_name(const std::string& slot, int kind) {
  for (const auto& row : model_registry())
    if (row.slot == slot && row.kind == kind) return row.name;
  return "?";
}

std::string invalid_combination_reason(const ModelChoice& m) {
  const std::string normal = model_name("normal", int(m.normal));
  if ((m.tangential == TangentialKind::Mindlin || m.tangential == TangentialKind::MindlinDeresiewicz) &&
      m.normal != NormalKind::Hertz)
    return "tangential '" + model_name("tangential", int(m.tangential)) +
           "' needs the Hertz contact radius: use normal 'hertz', not '" + normal + "'";
  if (m.adhesion == AdhesionKind::Jkr && m.normal != NormalKind::Hertz)
    return "adhesion 'jkr' replaces the Hertz spring: use normal 'hertz', not '" + normal + "'";
  return "";
}

std::string invalid_in_2d_reason(const ModelChoice& m) {
  auto refuse = [](const std::string& slot, int kind) {
    return slot + " model '" + model_name(slot, kind) + "' is 3D-only (Hertzian contact of spheres); 2D discs take "
           "linear_spring_dashpot or hysteretic_linear_spring, linear_spring_coulomb or coulomb, none, constant or "
           "bonded, and any rolling model";
  };
  if (m.normal == NormalKind::Hertz) return refuse("normal", int(m.normal));
  if (m.tangential == TangentialKind::Mindlin || m.tangential == TangentialKind::MindlinDeresiewicz)
    return refuse("tangential", int(m.tangential));
  if (m.adhesion == AdhesionKind::Jkr || m.adhesion == AdhesionKind::LinearCohesion) return refuse("adhesion", int(m.adhesion));
  return "";
}

std::vector<ModelChoice> valid_combinations() {
  std::vector<ModelChoice> out;
  const auto& rows = model_registry();
  for (const auto& n : rows)
    for (const auto& t : rows)
      for (const auto& a : rows)
        for (const auto& r : rows) {
          if (n.slot != "normal" || t.slot != "tangential" || a.slot != "adhesion" || r.slot != "rolling") continue;
          const ModelChoice c{NormalKind(n.kind), TangentialKind(t.kind), AdhesionKind(a.kind), RollingKind(r.kind)};
          if (invalid_combination_reason(c).empty()) out.push_back(c);
        }
  return out;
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
