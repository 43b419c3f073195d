#pragma once
// Sliding friction only: F_t = -mu F_n v_t / |v_t|, no tangential spring and no history.
// Regularised near zero slip: the force is limited to what stops the slip within one step,
// |F_t| <= (2/7) m* |v_t| / dt (2/7 m* is the effective mass of a sphere's contact point in
// tangential motion), so a sphere that stops sliding does not chatter in sign every step.
#include <algorithm>
#include <cmath>
#include <string_view>

#include "kernel/contact/contact_geometry.hpp"
#include "kernel/contact/parameters.hpp"
#include "kernel/contact/sub_model.hpp"

namespace demcal::contact::tangential {

struct Coulomb : SubModel<Slot::Tangential> {
  static constexpr std::string_view kName = "coulomb";
  static constexpr std::string_view kSummary =
      "sliding friction only, F_t = -mu F_n v_t/|v_t|, regularised so one step cannot reverse the slip";
  static constexpr std::array kParameters{&param::friction, &param::tangential_stiffness_ratio};
  struct Params {
    double friction;         // mu [-]
    double stiffness_ratio;  // k_t / k_n, only for rolling models that need a tangential stiffness [-]
  };
  static Params resolve(const PairProperties& p) {
    return {p.interaction[param::friction], p.interaction[param::tangential_stiffness_ratio]};
  }
  DEMCAL_FORCE_INLINE static double stiffness(const Params& p, const TangentialInput& in) {
    return p.stiffness_ratio * in.normal_stiffness;
  }
  DEMCAL_FORCE_INLINE static PlainVec3 force(const Params& p, const TangentialInput& in, double*) {
    const double slip = in.v_t.norm();
    const double f = std::min(p.friction * in.normal_force, (2.0 / 7.0) * in.m_eff * slip / in.dt);
    return (slip > 0.0 ? -f / slip : 0.0) * in.v_t;  // no slip: no force
  }
};

}  // namespace demcal::contact::tangential
