#pragma once
// Hertz spring-dashpot (the normal part of the Hertz-Mindlin no-slip model).
//   F_n = max(4/3 E* sqrt(R*) delta^{3/2} - c_e sqrt(m* S_n) v_n, 0),   S_n = 2 E* sqrt(R* delta)
// The dashpot has the Hertz-Mindlin (Tsuji) form, so the restitution does not depend on the impact
// speed. The force is clipped at zero: near the end of an impact the separating dashpot would
// otherwise pull the surfaces together (for e = 0.5 over the last ~20 % of the contact time), a
// tension a dry contact cannot carry, and friction, capped by the repulsive force, would then get a
// larger impulse than mu times the normal one (3 % more in a sliding impact at e = 0.5).
// Without the clip the linear-oscillator formula c_e = 2 sqrt(5/6) (-ln e) / sqrt(ln^2 e + pi^2)
// gives e exactly (the solved oscillator agrees with it to 1e-6); with the clip it gives too high a
// restitution (0.55 for 0.5, 0.25 for 0.1), so c_e is solved from e on the clipped dimensionless
// oscillator (hertz_damping.hpp).
// A tangential spring whose stiffness follows S_n (linear_spring_coulomb) gets the dashpot
// -c sqrt(m* k_t) v_t with Tsuji's c, as mindlin's does: the formula's damping ratio is the one the
// normal dashpot has before the clip, which a tangential spring does not have (tangential_damping()).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>

#include "kernel/contact/contact_geometry.hpp"
#include "kernel/contact/normal/hertz_damping.hpp"
#include "kernel/contact/parameters.hpp"
#include "kernel/contact/sub_model.hpp"

namespace demcal::contact::normal {

// Rayleigh time of a sphere, t_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766) [s].
inline double rayleigh_time(double radius, double density, double shear_modulus, double poisson) {
  return std::numbers::pi * radius * std::sqrt(density / shear_modulus) / (0.1631 * poisson + 0.8766);
}

struct Hertz : SubModel<Slot::Normal> {
  static constexpr std::string_view kName = "hertz";
  static constexpr std::string_view kSummary =
      "Hertz spring-dashpot: F = max(4/3 E* sqrt(R*) d^1.5 - c_e sqrt(m* S_n) v_n, 0), S_n = 2 E* sqrt(R* d); "
      "c_e solved from e exactly for this clipped dashpot form";
  static constexpr std::array kParameters{&param::restitution};
  static constexpr bool kHertzian = true;
  static constexpr bool kValidIn2d = false;  // Hertzian contact of spheres
  struct Params {
    double e_star;               // [Pa]
    double damping_coefficient;  // c_e [-], solved from the restitution
    double tangential_damping;   // [-], Tsuji's formula of the restitution (tangential_damping())
  };
  static Params resolve(const PairProperties& p) {
    const double e = p.interaction[param::restitution];
    return {p.e_star, hertz_damping_coefficient(e), tsuji_damping_coefficient(e)};
  }
  DEMCAL_FORCE_INLINE static double tangential_damping(const Params& p) { return p.tangential_damping; }
  // The Rayleigh time of the smallest sphere of either material: the Hertz contact is stiffest for the
  // smallest, and the Rayleigh wave bounds the step whatever the pair (walls included).
  static StepLimit critical_step(const StepPair& p) {
    auto rayleigh = [](const Material& m, double r) { return rayleigh_time(r, m.density, m.shear_modulus(), m.poisson); };
    const double t_a = rayleigh(p.a, p.r_min_a);
    return {p.wall ? t_a : std::min(t_a, rayleigh(p.b, p.r_min_b)), "rayleigh"};
  }
  DEMCAL_FORCE_INLINE static NormalResult force(const Params& p, const NormalInput& in, double*) {
    const double a = std::sqrt(in.r_eff * in.overlap);  // contact radius [m]
    const double s_n = 2.0 * p.e_star * a;
    const double elastic = (2.0 / 3.0) * s_n * in.overlap;
    const double damping = -p.damping_coefficient * std::sqrt(in.m_eff * s_n) * in.v_n;
    return {std::max(elastic + damping, 0.0), elastic, s_n, a};
  }
};

}  // namespace demcal::contact::normal
