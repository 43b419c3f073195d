#pragma once
// No rolling resistance: spheres roll freely.
#include <string_view>

#include "kernel/contact/contact_geometry.hpp"
#include "kernel/contact/sub_model.hpp"

namespace demcal::contact::rolling {

struct None : SubModel<Slot::Rolling> {
  static constexpr std::string_view kName = "none";
  static constexpr std::string_view kSummary = "no rolling resistance";
  static constexpr bool kActive = false;
  struct Params {};
  static Params resolve(const PairProperties&) { return {}; }
  DEMCAL_FORCE_INLINE static PlainVec3 torque(const Params&, const RollingInput&, double*) { return PlainVec3::Zero(); }
};

}  // namespace demcal::contact::rolling
