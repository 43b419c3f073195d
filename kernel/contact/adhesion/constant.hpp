#pragma once
// Constant attraction F_c (`adhesion_force`, N) while the surfaces overlap; friction is capped by the
// repulsive contact force alone.
#include <string_view>

#include "kernel/contact/contact_geometry.hpp"
#include "kernel/materials/material.hpp"

namespace demcal::contact::adhesion {

struct Constant {
  static constexpr std::string_view kName = "constant";
  static constexpr int kHistory = 0;
  static constexpr bool kActive = true;
  static constexpr bool kBond = false;
  static constexpr bool kActsBeyondContact = false;
  struct Params {
    double force;  // [N]
  };
  static Params resolve(const PairProperties& p) { return {p.interaction.adhesion_force}; }
  static double reach(const Params&, double) { return 0.0; }
  DEMCAL_FORCE_INLINE static AdhesionResult force(const Params& p, const AdhesionInput& in, double*) {
    return {-p.force, in.repulsive};
  }
};

}  // namespace demcal::contact::adhesion
