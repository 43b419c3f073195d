#pragma once
// Constant directional torque (EDEM's "type A", LIGGGHTS' rolling_friction cdt):
//   M_r = -mu_r R* F_n w_r / |w_r|,  w_r = (omega_i - omega_j) with its twist (normal) part removed.
// The torque is limited so that within one step it can at most bring w_r to rest
// (|M_r| dt <= I_eff |w_r|): without this the direction flips every step once rolling has stopped
// and the sphere creeps. No history.
#include <cmath>
#include <string_view>

#include "kernel/contact/contact_geometry.hpp"
#include "kernel/contact/parameters.hpp"
#include "kernel/contact/sub_model.hpp"

namespace demcal::contact::rolling {

struct ConstantTorque : SubModel<Slot::Rolling> {
  static constexpr std::string_view kName = "constant_torque";
  static constexpr std::string_view kSummary =
      "constant directional torque M = -mu_r R* F_n w_r/|w_r| (EDEM type A, LIGGGHTS cdt), "
      "limited so one step cannot reverse the rolling";
  static constexpr std::array kParameters{&param::rolling_friction};
  struct Params {
    double rolling_friction;  // mu_r [-]
  };
  static Params resolve(const PairProperties& p) { return {p.interaction[param::rolling_friction]}; }
  DEMCAL_FORCE_INLINE static PlainVec3 torque(const Params& p, const RollingInput& in, double*) {
    const PlainVec3 w_r = in.w_rel - in.w_rel.dot(in.n) * in.n;
    const double w = w_r.norm();
    const double limit = in.inertia_eff * w / in.dt;
    const double m = std::min(p.rolling_friction * in.r_eff * in.normal_force, limit);
    const double scale = w > 0.0 ? -m / w : 0.0;
    return scale * w_r;
  }
};

}  // namespace demcal::contact::rolling
