#include "calibration/scoring/angle_ratio_criterion.hpp"

#include <algorithm>
#include <stdexcept>

namespace demcal::calibration {

AngleRatios angle_ratios(const DraftForces& f) {
  // The formulas live in the kernel (the draft_force scene reports the same values).
  return draft_angles(f.rx, f.ry, f.rz);
}

std::vector<CriterionValue> score_angle_ratios(const AngleRatios& a, const std::vector<CriterionRange>& ranges) {
  std::vector<CriterionValue> out;
  for (const CriterionRange& r : ranges) {
    const auto at = std::find(kDraftAngleNames.begin(), kDraftAngleNames.end(), r.name);
    if (at == kDraftAngleNames.end()) {
      std::string known;
      for (const char* name : kDraftAngleNames) known += (known.empty() ? "" : ", ") + std::string(name);
      throw std::invalid_argument("unknown criterion '" + r.name + "'; known: " + known);
    }
    const double v = values(a)[at - kDraftAngleNames.begin()];
    out.push_back({r.name, v, r.low, r.high, v >= r.low && v <= r.high});  // NaN fails
  }
  return out;
}

}  // namespace demcal::calibration
