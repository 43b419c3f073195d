#pragma once
// Incremental linear tangential spring with a Coulomb cap (seed 002, eq. 6-12):
//   F_s^trial = F_s^{n-1} - k_s v_t dt,   F_s = F_s^trial if |F_s^trial| <= mu F_n,
//   else F_s = mu F_n F_s^trial / |F_s^trial|.
// k_s = tangential_stiffness_ratio * k_n, with k_n the normal model's tangent stiffness.
// History is the tangential force itself (3 doubles), rotated with the contact plane.
// The spring starts from zero at first contact while a dashpot normal force starts at once (the linear
// dashpot) or grows as delta^{1/4} (Hertz), so in an impact the contact sticks until the spring has
// loaded to mu F_n and a sliding impact gets less than mu times the normal impulse: up to 8 % less at
// k_t = 2/7 k_n with Hertz, e = 0.5, and the less, the stiffer the spring (docs/validation.md).
#include <cmath>
#include <string_view>

#include "kernel/contact/contact_geometry.hpp"
#include "kernel/contact/parameters.hpp"
#include "kernel/contact/sub_model.hpp"

namespace demcal::contact::tangential {

struct LinearSpringCoulomb : SubModel<Slot::Tangential> {
  static constexpr std::string_view kName = "linear_spring_coulomb";
  static constexpr std::string_view kSummary =
      "incremental linear spring k_t = ratio k_n with Coulomb cap (seed 002, eq. 6-12)";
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
    PlainVec3 f = PlainVec3::load(history);
    rotate_onto_plane(f, in.n);
    f -= p.stiffness_ratio * in.normal_stiffness * in.dt * in.v_t;
    const double cap = p.friction * in.normal_force;
    const double f2 = f.squaredNorm();
    const bool slides = f2 > cap * cap;
    f = select(slides, f * (cap / std::sqrt(f2)), f);
    f.store(history);
    return f;
  }
};

}  // namespace demcal::contact::tangential
