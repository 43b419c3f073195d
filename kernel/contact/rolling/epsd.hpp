#pragma once
// Elastic-plastic spring-dashpot rolling resistance (Iwashita & Oda 1998; Ai et al. 2011 "type C";
// seed 002 sec. 2.2.3):
//   spring  M_k += -k_theta (w_r dt),   k_theta = beta k_s r_i r_j          (seed 002)
//   limit   |M_k| <= M_max = f |F_n|,   f = epsilon r_mean, epsilon = `rolling_friction`
//   dashpot M_d = -C_r w_r while the spring is below its limit, C_r = 2 eta_r sqrt(I_r k_theta),
//           with I_r the pair's rolling inertia (inertia_eff) and eta_r = `rolling_damping_ratio`.
// w_r is the rolling part of omega_i - omega_j (twist removed). History: the spring moment (3 doubles),
// kept in the contact plane.
// Stability: `rolling_stiffness_cap` c > 0 caps k_theta at c I_r / dt^2. The time step comes from the
// normal contact, and at beta = 50 the rolling spring is about 10 times stiffer in frequency
// (omega_theta^2 / omega_n^2 = 2.5 beta k_s / k_n for equal spheres): a 6 mm sphere between two plates
// at the scenes' step had omega dt = 2.7, past the explicit step's limit of 2, and its spin grew until
// the spring went plastic and chattered there. In a packing that chatter let the spheres creep under
// a constant load and lowered the strength of a direct shear specimen below that of the same spheres
// without rolling resistance (docs/contact-models.md). c = 0.1 keeps Z springs on one sphere at
// omega dt below sqrt(0.1 Z), 1.1 for the 12 contacts of the densest packing; the limit, which is
// what rolling resistance gives a packing, is unchanged. The default is 0 (no cap): the cap changes
// what a scene computes (a lining under its cover of coarse gravel collapsed with it), so scenes that
// keep the uncapped spring take a smaller time step instead (the lining twin: 0.1 of the critical
// step, omega dt 0.5 for one contact). The critical step itself does not count the rolling spring.
#include <algorithm>
#include <cmath>
#include <string_view>

#include "kernel/contact/contact_geometry.hpp"
#include "kernel/contact/parameters.hpp"
#include "kernel/contact/sub_model.hpp"

namespace demcal::contact {
namespace param {
inline constexpr ModelParameter rolling_stiffness_factor{"rolling_stiffness_factor", "-", 50.0, "", positive(), "beta"};
inline constexpr ModelParameter rolling_damping_ratio{"rolling_damping_ratio", "-", 0.3, "", at_least_zero(1e6),
                                                 "rolling dashpot as a fraction of critical"};
inline constexpr ModelParameter rolling_stiffness_cap{
    "rolling_stiffness_cap", "-", 0.0, "", at_least_zero(1e6),
    "k_theta at most this times I_r / dt^2 (0: no cap; 0.1: stable with 12 contacts a sphere)"};
}  // namespace param

namespace rolling {

struct Epsd : SubModel<Slot::Rolling> {
  static constexpr std::string_view kName = "epsd";
  static constexpr std::string_view kSummary =
      "elastic-plastic spring-dashpot (seed 002): k_theta = beta k_s r_i r_j, limit epsilon r_mean |F_n|, "
      "viscous damping below the limit";
  static constexpr std::array kParameters{&param::rolling_friction, &param::rolling_stiffness_factor,
                                          &param::rolling_damping_ratio, &param::rolling_stiffness_cap};
  static constexpr int kHistory = 3;
  static constexpr bool kNeedsTangentialStiffness = true;
  struct Params {
    double epsilon;           // rolling coefficient [-]: lever arm f = epsilon * r_mean
    double stiffness_factor;  // beta [-]
    double damping_ratio;     // eta_r [-]
    double stiffness_cap;     // c [-]: k_theta <= c I_r / dt^2; 0: none
  };
  static Params resolve(const PairProperties& p) {
    return {p.interaction[param::rolling_friction], p.interaction[param::rolling_stiffness_factor],
            p.interaction[param::rolling_damping_ratio], p.interaction[param::rolling_stiffness_cap]};
  }
  DEMCAL_FORCE_INLINE static PlainVec3 torque(const Params& p, const RollingInput& in, double* history) {
    const PlainVec3 w_r = in.w_rel - in.w_rel.dot(in.n) * in.n;
    const double k_spring = p.stiffness_factor * in.tangential_stiffness * in.r_i * in.r_j;
    const double k_theta =
        p.stiffness_cap > 0.0 ? std::min(k_spring, p.stiffness_cap * in.inertia_eff / (in.dt * in.dt)) : k_spring;
    PlainVec3 m = PlainVec3::load(history);
    rotate_onto_plane(m, in.n);
    m -= k_theta * in.dt * w_r;
    const double limit = p.epsilon * 0.5 * (in.r_i + in.r_j) * in.normal_force;
    const double m2 = m.squaredNorm();
    const bool plastic = m2 > limit * limit;  // full mobilisation, no damping
    const PlainVec3 elastic = m - 2.0 * p.damping_ratio * std::sqrt(in.inertia_eff * k_theta) * w_r;
    m = select(plastic, m * (limit / std::sqrt(m2)), m);
    m.store(history);
    return select(plastic, m, elastic);
  }
};

}  // namespace rolling
}  // namespace demcal::contact
