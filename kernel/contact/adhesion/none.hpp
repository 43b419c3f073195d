#pragma once
// No adhesion: contact forces act only while the surfaces overlap.
#include <string_view>

#include "kernel/contact/contact_geometry.hpp"
#include "kernel/materials/material.hpp"

namespace demcal::contact::adhesion {

struct None {
  static constexpr std::string_view kName = "none";
  static constexpr int kHistory = 0;
  static constexpr bool kActive = false;
  static constexpr bool kBond = false;
  static constexpr bool kActsBeyondContact = false;
  struct Params {};
  static Params resolve(const PairProperties&) { return {}; }
  static double reach(const Params&, double) { return 0.0; }
  DEMCAL_FORCE_INLINE static AdhesionResult force(const Params&, const AdhesionInput& in, double*) {
    return {0.0, in.repulsive};
  }
};

}  // namespace demcal::contact::adhesion
