#pragma once
// Walton-Braun hysteretic linear spring (Walton & Braun 1986, J. Rheol. 30:949).
//   loading (delta at its running maximum): F = k1 delta
//   unloading / reloading:                  F = k2 (delta - delta_0),  delta_0 = delta_max (1 - k1/k2)
//   F >= 0 always (this part is never attractive); k2 = k1 / e^2, so the restitution is sqrt(k1/k2) = e.
// k1 is the interaction's `normal_stiffness` or the series rule of linear_spring_dashpot.
// History: the largest overlap of the contact so far (1 double). No dashpot: the energy is lost plastically.
// Nor does a tangential spring that follows k1 (linear_spring_coulomb) get one (tangential_damping() = 0):
// the normal force starts from zero at first contact as the spring does, so the spring has no dashpot
// onset to keep up with, and the law has no viscous damping ratio to hand on.
#include <algorithm>
#include <cmath>
#include <string_view>

#include "kernel/contact/contact_geometry.hpp"
#include "kernel/contact/normal/linear_spring_dashpot.hpp"

namespace demcal::contact::normal {

struct HystereticLinearSpring : SubModel<Slot::Normal> {
  static constexpr std::string_view kName = "hysteretic_linear_spring";
  static constexpr std::string_view kSummary =
      "Walton-Braun: loading k1 d, unloading k2 (d - d0) with k2 = k1 / e^2, residual (plastic) overlap "
      "d0 = d_max (1 - e^2), never attractive";
  static constexpr std::array kParameters{&param::normal_stiffness, &param::restitution};
  static constexpr int kHistory = 1;
  struct Params {
    double normal_stiffness;  // k1 [N/m]; <= 0: derived per contact
    double young_i, young_j;  // [Pa]
    double unloading_ratio;   // k2 / k1 = 1 / e^2 [-]
    bool plane_strain;        // 2D discs: k_i = E_i
  };
  static Params resolve(const PairProperties& p) {
    const double e = p.interaction[param::restitution];
    return {p.interaction.given(param::normal_stiffness).value_or(0.0), p.a.young, p.b.young, 1.0 / (e * e), p.dimension == 2};
  }
  DEMCAL_FORCE_INLINE static double tangential_damping(const Params&) { return 0.0; }
  // The unloading spring k2 = k1 / e^2 is the stiffest.
  static StepLimit critical_step(const StepPair& p) {
    if (!p.interaction) return {};
    const double e = (*p.interaction)[param::restitution];
    return LinearSpringDashpot::spring_step(p, 1.0 / (e * e));
  }
  // Plastic overlap left after unloading from delta_max.
  static double residual_overlap(double delta_max, double unloading_ratio) {
    return delta_max * (1.0 - 1.0 / unloading_ratio);
  }
  DEMCAL_FORCE_INLINE static NormalResult force(const Params& p, const NormalInput& in, double* history) {
    const double k1 = p.normal_stiffness > 0.0 ? p.normal_stiffness
                      : p.plane_strain ? p.young_i * p.young_j / (p.young_i + p.young_j)
                                       : series_stiffness(p.young_i, in.r_i, p.young_j, in.r_j);
    double& delta_max = history[0];
    if (in.overlap >= delta_max) {
      delta_max = in.overlap;
      const double f = k1 * in.overlap;
      return {f, f, k1, std::sqrt(in.r_eff * in.overlap)};
    }
    const double k2 = k1 * p.unloading_ratio;
    const double f = std::max(0.0, k2 * (in.overlap - residual_overlap(delta_max, p.unloading_ratio)));
    return {f, f, f > 0.0 ? k2 : k1, std::sqrt(in.r_eff * in.overlap)};
  }
};

}  // namespace demcal::contact::normal
