#pragma once
// Hertz spring-dashpot (the normal part of the Hertz-Mindlin no-slip model).
//   F_n = 4/3 E* sqrt(R*) delta^{3/2} - c_e sqrt(m* S_n) v_n,   S_n = 2 E* sqrt(R* delta)
// The dashpot has the Hertz-Mindlin (Tsuji) form, so the restitution does not depend on the impact
// speed. Its coefficient c_e is found from e by solving the dimensionless damped Hertz oscillator
// (hertz_damping.hpp) instead of the linear-oscillator formula 2 sqrt(5/6) ln e / sqrt(ln^2 e + pi^2),
// which misses the requested e by several percent.
#include <cmath>
#include <string_view>

#include "kernel/contact/contact_geometry.hpp"
#include "kernel/contact/normal/hertz_damping.hpp"
#include "kernel/materials/material.hpp"

namespace demcal::contact::normal {

struct Hertz {
  static constexpr std::string_view kName = "hertz";
  static constexpr int kHistory = 0;
  struct Params {
    double e_star;               // [Pa]
    double damping_coefficient;  // c_e [-], from the restitution
  };
  static Params resolve(const PairProperties& p) {
    return {p.e_star, hertz_damping_coefficient(p.interaction.restitution)};
  }
  DEMCAL_FORCE_INLINE static NormalResult force(const Params& p, const NormalInput& in, double*) {
    const double a = std::sqrt(in.r_eff * in.overlap);  // contact radius [m]
    const double s_n = 2.0 * p.e_star * a;
    const double elastic = (2.0 / 3.0) * s_n * in.overlap;
    const double damping = -p.damping_coefficient * std::sqrt(in.m_eff * s_n) * in.v_n;
    return {elastic + damping, elastic, s_n, a};
  }
};

}  // namespace demcal::contact::normal
