#pragma once
// No adhesion: contact forces act only while the surfaces overlap.
#include <string_view>

#include "kernel/contact/contact_geometry.hpp"
#include "kernel/contact/sub_model.hpp"

namespace demcal::contact::adhesion {

struct None : SubModel<Slot::Adhesion> {
  static constexpr std::string_view kName = "none";
  static constexpr std::string_view kSummary = "no adhesion";
  static constexpr bool kActive = false;
  struct Params {};
  static Params resolve(const PairProperties&) { return {}; }
  static double reach(const Params&, double) { return 0.0; }
  DEMCAL_FORCE_INLINE static AdhesionResult force(const Params&, const AdhesionInput& in, double*) {
    return {0.0, in.repulsive};
  }
};

}  // namespace demcal::contact::adhesion
