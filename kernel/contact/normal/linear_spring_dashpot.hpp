#pragma once
// Linear spring-dashpot: F_n = k_n delta - 2 zeta sqrt(m* k_n) v_n.
// k_n is the interaction's `normal_stiffness` when given; otherwise seed 002's rule: each body is a
// spring E A / d, the two in series. In 3D A = pi r^2 and d = 2 r (k = E pi r / 2); for 2D discs of unit
// thickness A = d * 1 m, so k = E [N/m per m of thickness]. A wall acts as a body of the wall's
// material with the particle's radius.
// zeta = -ln e / sqrt(pi^2 + ln^2 e) gives restitution e exactly for the linear oscillator; the
// interaction's `damping_ratio` (seed 002's alpha_c) sets zeta directly instead.
// A tangential spring whose stiffness follows k_n (linear_spring_coulomb) gets no dashpot
// (tangential_damping() = 0): this pair is seed 002's model, whose tangential law is a spring with a
// Coulomb cap and nothing else, kept as published. Its price: the dashpot gives the normal force a
// value at first touch while the tangential spring starts from zero, so a sliding impact sticks
// briefly and gets a little less than mu times the normal impulse (tests/kernel/contact/
// test_sliding_impact.cpp measures how much).
#include <cmath>
#include <numbers>
#include <string_view>

#include "kernel/contact/contact_geometry.hpp"
#include "kernel/contact/parameters.hpp"
#include "kernel/contact/sub_model.hpp"

namespace demcal::contact::normal {

inline double linear_damping_ratio(double restitution) {
  if (restitution >= 1.0) return 0.0;
  const double l = std::log(restitution);
  return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

// Seed 002's k_n = E_i A_i / d_i in series, in 3D (A = pi r^2, d = 2 r). [N/m]
inline double series_stiffness(double young_i, double r_i, double young_j, double r_j) {
  const double k_i = young_i * std::numbers::pi * r_i / 2.0;
  const double k_j = young_j * std::numbers::pi * r_j / 2.0;
  return k_i * k_j / (k_i + k_j);
}

struct LinearSpringDashpot : SubModel<Slot::Normal> {
  static constexpr std::string_view kName = "linear_spring_dashpot";
  static constexpr std::string_view kSummary =
      "linear spring-dashpot: F = k_n d - 2 zeta sqrt(m* k_n) v_n, zeta = -ln e / sqrt(pi^2 + ln^2 e)";
  static constexpr std::array kParameters{&param::normal_stiffness, &param::restitution, &param::damping_ratio};
  struct Params {
    // [N/m]: the given normal stiffness, or for 2D discs (plane strain, k_i = E_i) the series
    // stiffness of the moduli; <= 0: derived per contact from the moduli and radii.
    double fixed_stiffness;
    double young_i, young_j;  // [Pa], for the derived stiffness
    double damping_ratio;     // zeta [-]
  };
  static Params resolve(const PairProperties& p) {
    const double given = p.interaction.given(param::normal_stiffness).value_or(0.0);
    const double plane = p.a.young * p.b.young / (p.a.young + p.b.young);
    return {given > 0.0 ? given : p.dimension == 2 ? plane : 0.0, p.a.young, p.b.young,
            p.interaction.given(param::damping_ratio).value_or(linear_damping_ratio(p.interaction[param::restitution]))};
  }
  DEMCAL_FORCE_INLINE static double tangential_damping(const Params&) { return 0.0; }
  // A select, not a branch: the contact loop runs this law vectorised.
  DEMCAL_FORCE_INLINE static double stiffness(const Params& p, double r_i, double r_j) {
    const double derived = series_stiffness(p.young_i, r_i, p.young_j, r_j);
    return p.fixed_stiffness > 0.0 ? p.fixed_stiffness : derived;
  }
  // The stiffest spring of the pair times `stiffening` (a model that unloads stiffer), on the lightest
  // pair: 3D sqrt(m* / k); 2D discs seed 002's damped step (eq. 16), (2 / omega) (sqrt(1 + eta^2) - eta),
  // omega = sqrt(k / m*), eta the damping ratio.
  static StepLimit spring_step(const StepPair& p, double stiffening) {
    if (!p.interaction) return {};
    const Params params = resolve(make_pair_properties(p.a, p.b, *p.interaction, p.dimension));
    const double k = stiffness(params, p.r_max_a, p.r_max_b) * stiffening;
    const double m_eff = p.m_eff();
    if (p.dimension == 2) {
      const double eta = params.damping_ratio, omega = std::sqrt(k / m_eff);
      return {2.0 / omega * (std::sqrt(1.0 + eta * eta) - eta), "seed002_damped_linear"};
    }
    return {std::sqrt(m_eff / k), "linear_spring"};
  }
  static StepLimit critical_step(const StepPair& p) { return spring_step(p, 1.0); }
  DEMCAL_FORCE_INLINE static NormalResult force(const Params& p, const NormalInput& in, double*) {
    const double k = stiffness(p, in.r_i, in.r_j);
    const double elastic = k * in.overlap;
    const double damping = -2.0 * p.damping_ratio * std::sqrt(in.m_eff * k) * in.v_n;
    return {elastic + damping, elastic, k, std::sqrt(in.r_eff * in.overlap)};
  }
};

}  // namespace demcal::contact::normal
