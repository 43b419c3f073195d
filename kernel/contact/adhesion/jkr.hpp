#pragma once
// Johnson-Kendall-Roberts adhesion (seed 000 eq. 19-22), with gamma = `surface_energy` taken as the
// work of adhesion of the pair, so that the pull-off force is exactly seed 000's eq. 22:
//   delta(a) = a^2 / R* - sqrt(2 pi gamma a / E*),   F_JKR(a) = 4 E* a^3 / (3 R*) - sqrt(8 pi gamma E* a^3)
//   pull-off (force control)  F_p = -1.5 pi gamma R*  at a_p = (9 pi gamma R*^2 / (8 E*))^(1/3)
//   separation (displacement control) where d delta / da = 0:
//     a_c = (pi gamma R*^2 / (8 E*))^(1/3),  delta_c = -3 a_c^2 / R*
// (Seed 000 prints eq. 19 with sqrt(4 pi gamma a / E*) and eq. 20-21 for a_c, which hold for gamma as the
// energy of ONE surface; with that reading eq. 22 would be 3 pi gamma R*. demcal fixes the convention
// to the work of adhesion, and this header follows it throughout.)
// Contact forms at delta = 0 and is kept to delta_c < 0. The model replaces the Hertz spring of the
// `hertz` normal model by F_JKR (it returns F_JKR - F_Hertz); the Hertz dashpot stays. Friction is capped
// by the repulsive part 4 E* a^3 / (3 R*), as seed 000 says.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>

#include "kernel/contact/contact_geometry.hpp"
#include "kernel/contact/cube_root.hpp"
#include "kernel/contact/sub_model.hpp"

namespace demcal::contact {
namespace param {
inline constexpr ModelParameter surface_energy{
    "surface_energy", "J/m^2", 0.0, "", at_least_zero(),
    "gamma in seed 000's convention: the work of adhesion of the pair (twice one surface's energy)"};
}  // namespace param

namespace adhesion {

struct Jkr : SubModel<Slot::Adhesion> {
  static constexpr std::string_view kName = "jkr";
  static constexpr std::string_view kSummary =
      "Johnson-Kendall-Roberts (seed 000 eq. 19-22): force from the contact radius, contact made at d = 0 and "
      "kept to d_c < 0, pull-off 1.5 pi gamma R*; friction capped by the repulsive part; hertz normal only";
  static constexpr std::array kParameters{&param::surface_energy};
  static constexpr bool kNeedsHertz = true;
  static constexpr std::string_view kNeedsHertzBecause = "replaces the Hertz spring";
  static constexpr bool kValidIn2d = false;
  static constexpr bool kActsBeyondContact = true;
  struct Params {
    double e_star;  // [Pa]
    double gamma;   // work of adhesion [J/m^2]
  };
  static Params resolve(const PairProperties& p) { return {p.e_star, p.interaction[param::surface_energy]}; }

  static double separation_radius(const Params& p, double r_eff) {  // a_c [m]
    return cube_root(std::numbers::pi * p.gamma * r_eff * r_eff / (8.0 * p.e_star));
  }
  // |delta_c|: how far beyond contact a touching pair still holds together [m].
  DEMCAL_FORCE_INLINE static double reach(const Params& p, double r_eff) {
    const double a_c = separation_radius(p, r_eff);
    return 3.0 * a_c * a_c / r_eff;
  }
  static double pull_off_force(const Params& p, double r_eff) { return 1.5 * std::numbers::pi * p.gamma * r_eff; }
  static double overlap_of(const Params& p, double r_eff, double a) {
    return a * a / r_eff - std::sqrt(2.0 * std::numbers::pi * p.gamma * a / p.e_star);
  }
  static double force_of(const Params& p, double r_eff, double a) {
    return 4.0 * p.e_star * a * a * a / (3.0 * r_eff) - std::sqrt(8.0 * std::numbers::pi * p.gamma * p.e_star * a * a * a);
  }
  // Contact radius on the stable branch a >= a_c, in closed form (after Parteli et al. 2014, Sci. Rep.
  // 4:6227): with s = sqrt(a) and c = 2 pi gamma / E*, delta(a) is the quartic s^4 - R* sqrt(c) s - R* delta
  // = 0. Ferrari's resolvent m^3 + R* delta m - R*^2 c / 8 = 0 has one positive root for delta >= delta_c
  // (its discriminant is zero at delta_c), taken by Cardano as m = -Q / (u^2 + P/3 + P^2 / (9 u^2)),
  // a form without cancellation, and the quartic's largest root is
  //   s = (sqrt(2m) + sqrt(2 R* sqrt(c) / sqrt(2m) - 2m)) / 2.
  // No iteration and no branch: the batch loop runs it vectorised. It is asked only for delta > delta_c
  // (the loop lets a pair go at its reach); the clamps keep rounding at delta_c from making a NaN.
  DEMCAL_FORCE_INLINE static double contact_radius(const Params& p, double r_eff, double overlap) {
    const double c = 2.0 * std::numbers::pi * p.gamma / p.e_star;
    const double big_p = r_eff * overlap, big_q = -r_eff * r_eff * c / 8.0;
    const double discriminant = std::max(big_q * big_q / 4.0 + big_p * big_p * big_p / 27.0, 0.0);
    const double u = cube_root(-big_q / 2.0 + std::sqrt(discriminant));
    const double m = -big_q / (u * u + big_p / 3.0 + big_p * big_p / (9.0 * u * u));
    const double root_2m = std::sqrt(2.0 * m);
    const double s = 0.5 * (root_2m + std::sqrt(std::max(2.0 * r_eff * std::sqrt(c) / root_2m - 2.0 * m, 0.0)));
    return s * s;
  }
  DEMCAL_FORCE_INLINE static AdhesionResult force(const Params& p, const AdhesionInput& in, double*) {
    const double a = contact_radius(p, in.r_eff, in.overlap);
    const double repulsive = 4.0 * p.e_star * a * a * a / (3.0 * in.r_eff);
    const double total = repulsive - std::sqrt(8.0 * std::numbers::pi * p.gamma * p.e_star * a * a * a);
    const bool adheres = p.gamma > 0.0;  // gamma = 0: the Hertz contact as it is
    return {adheres ? total - in.elastic_force : 0.0, adheres ? repulsive : in.repulsive};
  }
};

}  // namespace adhesion
}  // namespace demcal::contact
