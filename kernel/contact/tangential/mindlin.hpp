#pragma once
// Mindlin no-slip tangential spring with Coulomb cap (the tangential part of Hertz-Mindlin no-slip).
//   k_t = 8 G* sqrt(R* delta),  F_t = -k_t xi - c_e sqrt(m* k_t) v_t,  |F_t| <= mu F_n
// xi is the accumulated tangential displacement (history, 3 doubles), kept in the contact plane.
// When the cap is hit, the force is mu F_n along the trial force and xi is reset so that the spring
// alone carries it (k_t xi = -F_t): the dashpot, which opposes the slip as the friction does, then
// keeps the next trial force above the cap while the contact slides, and the spring unloads smoothly
// when the slip stops. (Resetting xi so that spring plus dashpot equal the cap, as LAMMPS does, leaves
// the spring stretched against the slip by the dashpot's excess; when k_t grows with the overlap the
// next trial force then falls below the cap, and a sliding impact lost 8 to 14 % of its friction
// impulse.) The dashpot's coefficient c_e is the Tsuji formula's for the restitution
// (hertz_damping.hpp): the tangential spring-dashpot gets the damping ratio the normal one has before
// the normal force's clip at zero, which the tangential spring does not have.
#include <cmath>
#include <string_view>

#include "kernel/contact/contact_geometry.hpp"
#include "kernel/contact/normal/hertz_damping.hpp"
#include "kernel/contact/parameters.hpp"
#include "kernel/contact/sub_model.hpp"

namespace demcal::contact::tangential {

struct Mindlin : SubModel<Slot::Tangential> {
  static constexpr std::string_view kName = "mindlin";
  static constexpr std::string_view kSummary =
      "Mindlin no-slip spring k_t = 8 G* sqrt(R* d) with dashpot and Coulomb cap";
  static constexpr std::array kParameters{&param::friction, &param::restitution};
  static constexpr int kHistory = 3;
  static constexpr bool kNeedsHertz = true;
  static constexpr std::string_view kNeedsHertzBecause = "needs the Hertz contact radius";
  static constexpr bool kValidIn2d = false;
  struct Params {
    double g_star;               // [Pa]
    double friction;             // mu [-]
    double damping_coefficient;  // c_e [-], Tsuji's formula of the restitution
  };
  static Params resolve(const PairProperties& p) {
    return {p.g_star, p.interaction[param::friction],
            normal::tsuji_damping_coefficient(p.interaction[param::restitution])};
  }
  DEMCAL_FORCE_INLINE static double stiffness(const Params& p, const TangentialInput& in) {
    return 8.0 * p.g_star * in.contact_radius;
  }
  DEMCAL_FORCE_INLINE static PlainVec3 force(const Params& p, const TangentialInput& in, double* history) {
    PlainVec3 x = PlainVec3::load(history);
    rotate_onto_plane(x, in.n);
    x += in.v_t * in.dt;
    const double k_t = 8.0 * p.g_star * in.contact_radius;
    const PlainVec3 damping = -p.damping_coefficient * std::sqrt(in.m_eff * k_t) * in.v_t;
    const PlainVec3 f = -k_t * x + damping;
    const double cap = p.friction * in.normal_force;
    const double f2 = f.squaredNorm();
    const bool slides = f2 > cap * cap;
    const PlainVec3 capped = f * (slides ? cap / std::sqrt(f2) : 1.0);
    const PlainVec3 reset = select(k_t > 0.0, capped * (-1.0 / k_t), PlainVec3::Zero());  // k_t xi = -F_t
    select(slides, reset, x).store(history);
    return select(slides, capped, f);
  }
};

}  // namespace demcal::contact::tangential
