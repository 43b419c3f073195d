#pragma once
// Constant attraction F_c (`adhesion_force`, N) while the surfaces overlap; friction is capped by the
// repulsive contact force alone.
#include <string_view>

#include "kernel/contact/contact_geometry.hpp"
#include "kernel/contact/sub_model.hpp"

namespace demcal::contact {
namespace param {
inline constexpr ModelParameter adhesion_force{"adhesion_force", "N", 0.0, "", at_least_zero(), "attractive force F_c"};
}  // namespace param

namespace adhesion {

struct Constant : SubModel<Slot::Adhesion> {
  static constexpr std::string_view kName = "constant";
  static constexpr std::string_view kSummary = "constant attraction while the surfaces overlap";
  static constexpr std::array kParameters{&param::adhesion_force};
  struct Params {
    double force;  // [N]
  };
  static Params resolve(const PairProperties& p) { return {p.interaction[param::adhesion_force]}; }
  static double reach(const Params&, double) { return 0.0; }
  DEMCAL_FORCE_INLINE static AdhesionResult force(const Params& p, const AdhesionInput& in, double*) {
    return {-p.force, in.repulsive};
  }
};

}  // namespace adhesion
}  // namespace demcal::contact
