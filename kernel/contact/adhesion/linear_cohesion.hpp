#pragma once
// EDEM-style linear cohesion: attraction proportional to the contact area,
//   F = -k_coh A,  A = pi a^2 = pi R* delta,  k_coh = `cohesion_energy_density` [J/m^3 = N/m^2].
// Friction is capped by the repulsive contact force alone.
#include <numbers>
#include <string_view>

#include "kernel/contact/contact_geometry.hpp"
#include "kernel/contact/sub_model.hpp"

namespace demcal::contact {
namespace param {
inline constexpr ModelParameter cohesion_energy_density{"cohesion_energy_density", "J/m^3", 0.0, "", at_least_zero(), "k_coh"};
}  // namespace param

namespace adhesion {

struct LinearCohesion : SubModel<Slot::Adhesion> {
  static constexpr std::string_view kName = "linear_cohesion";
  static constexpr std::string_view kSummary = "EDEM-style cohesion: attraction k_coh * contact area (pi R* d)";
  static constexpr std::array kParameters{&param::cohesion_energy_density};
  static constexpr bool kValidIn2d = false;
  static constexpr std::string_view kNot2dBecause = "the contact area of spheres";
  struct Params {
    double energy_density;  // [J/m^3]
  };
  static Params resolve(const PairProperties& p) { return {p.interaction[param::cohesion_energy_density]}; }
  static double reach(const Params&, double) { return 0.0; }
  DEMCAL_FORCE_INLINE static AdhesionResult force(const Params& p, const AdhesionInput& in, double*) {
    const double area = std::numbers::pi * in.r_eff * (in.overlap > 0.0 ? in.overlap : 0.0);
    return {-p.energy_density * area, in.repulsive};
  }
};

}  // namespace adhesion
}  // namespace demcal::contact
