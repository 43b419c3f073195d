#pragma once
// Mindlin no-slip tangential spring with Coulomb cap (the tangential part of Hertz-Mindlin no-slip).
//   k_t = 8 G* sqrt(R* delta),  F_t = -k_t xi - c_e sqrt(m* k_t) v_t,  |F_t| <= mu F_n
// xi is the accumulated tangential displacement (history, 3 doubles), kept in the contact plane.
// When the cap is hit, xi is reset so that the spring plus dashpot equals the capped force, so
// sliding resumes smoothly (as LIGGGHTS does). The damping coefficient c_e is the normal model's,
// derived from the restitution.
#include <cmath>
#include <string_view>

#include "kernel/contact/contact_geometry.hpp"
#include "kernel/contact/normal/hertz_damping.hpp"
#include "kernel/materials/material.hpp"

namespace demcal::contact::tangential {

struct Mindlin {
  static constexpr std::string_view kName = "mindlin";
  static constexpr int kHistory = 3;
  struct Params {
    double g_star;               // [Pa]
    double friction;             // mu [-]
    double damping_coefficient;  // c_e [-]
  };
  static Params resolve(const PairProperties& p) {
    return {p.g_star, p.interaction.friction,
            normal::hertz_damping_coefficient(p.interaction.restitution)};
  }
  DEMCAL_FORCE_INLINE static double stiffness(const Params& p, const TangentialInput& in) {
    return 8.0 * p.g_star * in.contact_radius;
  }
  DEMCAL_FORCE_INLINE static Vec3 force(const Params& p, const TangentialInput& in, double* history) {
    Eigen::Map<Vec3> xi(history);
    Vec3 x = xi;
    rotate_onto_plane(x, in.n);
    x += in.v_t * in.dt;
    const double k_t = 8.0 * p.g_star * in.contact_radius;
    const Vec3 damping = -p.damping_coefficient * std::sqrt(in.m_eff * k_t) * in.v_t;
    Vec3 f = -k_t * x + damping;
    const double cap = p.friction * in.normal_force;
    const double f2 = f.squaredNorm();
    if (f2 > cap * cap) {
      f *= cap / std::sqrt(f2);
      // Component by component: as one Eigen expression GCC emits an out-of-line call per sliding
      // contact (same arithmetic either way).
      if (k_t > 0.0) x = Vec3((damping.x() - f.x()) / k_t, (damping.y() - f.y()) / k_t, (damping.z() - f.z()) / k_t);
      else x.setZero();
    }
    xi = x;
    return f;
  }
};

}  // namespace demcal::contact::tangential
