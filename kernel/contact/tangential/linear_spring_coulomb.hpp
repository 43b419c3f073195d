#pragma once
// Incremental linear tangential spring with a dashpot and a Coulomb cap (the spring is seed 002's,
// eq. 6-12):
//   F_s^trial = F_s^{n-1} - k_s v_t dt,   F^trial = F_s^trial - c sqrt(m* k_s) v_t,
//   F_t = F^trial if |F^trial| <= mu F_n, else F_t = mu F_n F^trial / |F^trial| and F_s = F_t.
// k_s = tangential_stiffness_ratio * k_n, with k_n the normal model's tangent stiffness; c is the
// normal model's dashpot coefficient for a spring of its stiffness form (tangential_damping(): Tsuji's
// for hertz; none for linear_spring_dashpot, which with this spring is seed 002's model as published,
// nor for hysteretic_linear_spring, whose force starts from zero as the spring's does).
// History is the spring force F_s (3 doubles), rotated with the contact plane.
// Why the dashpot: the spring starts from zero at first contact, while a normal dashpot's force starts
// at once (linear) or grows as delta^{1/4} (Hertz), faster than the spring (delta^{3/2} for Hertz). A
// spring alone therefore sticks in an impact until it has loaded to mu F_n, and a sphere that should
// slide throughout gets up to 8 % less than mu times the normal impulse (k_s = 2/7 k_n, Hertz, e = 0.5;
// docs/validation.md).
// The tangential dashpot grows as the normal one does, so the trial force reaches the cap from the
// first step wherever the slip is fast enough to slide; in sticking it damps the spring's oscillation
// with the normal dashpot's damping ratio.
// When the cap is hit the spring alone is set to the capped force (not spring plus dashpot): the
// dashpot, which opposes the slip as the friction does, then keeps the trial force above the cap while
// the contact slides, and the spring unloads smoothly when the slip stops (as in mindlin.hpp).
#include <cmath>
#include <string_view>

#include "kernel/contact/contact_geometry.hpp"
#include "kernel/contact/parameters.hpp"
#include "kernel/contact/sub_model.hpp"

namespace demcal::contact::tangential {

struct LinearSpringCoulomb : SubModel<Slot::Tangential> {
  static constexpr std::string_view kName = "linear_spring_coulomb";
  static constexpr std::string_view kSummary =
      "incremental linear spring k_t = ratio k_n (seed 002, eq. 6-12) with the normal model's dashpot and "
      "a Coulomb cap";
  static constexpr std::array kParameters{&param::friction, &param::tangential_stiffness_ratio};
  static constexpr int kHistory = 3;
  struct Params {
    double friction;         // mu [-]
    double stiffness_ratio;  // k_s / k_n [-]
  };
  static Params resolve(const PairProperties& p) {
    return {p.interaction[param::friction], p.interaction[param::tangential_stiffness_ratio]};
  }
  DEMCAL_FORCE_INLINE static double stiffness(const Params& p, const TangentialInput& in) {
    return p.stiffness_ratio * in.normal_stiffness;
  }
  DEMCAL_FORCE_INLINE static PlainVec3 force(const Params& p, const TangentialInput& in, double* history) {
    PlainVec3 spring = PlainVec3::load(history);
    rotate_onto_plane(spring, in.n);
    const double k_t = p.stiffness_ratio * in.normal_stiffness;
    spring -= k_t * in.dt * in.v_t;
    const PlainVec3 f = spring - in.damping_coefficient * std::sqrt(in.m_eff * k_t) * in.v_t;
    const double cap = p.friction * in.normal_force;
    const double f2 = f.squaredNorm();
    const bool slides = f2 > cap * cap;
    const PlainVec3 capped = f * (slides ? cap / std::sqrt(f2) : 1.0);
    select(slides, capped, spring).store(history);  // capped: the spring alone holds the force
    return capped;
  }
};

}  // namespace demcal::contact::tangential
