#include "calibration/scoring/angle_ratio_criterion.hpp"

#include <stdexcept>

#include "kernel/scenes/draft_angles.hpp"

namespace demcal::calibration {

AngleRatios angle_ratios(const DraftForces& f) {
  // The formulas live in the kernel (the draft_force scene reports the same values).
  const DraftAngles a = draft_angles(f.rx, f.ry, f.rz);
  return {a.upsilon_deg, a.psi_deg, a.xi_deg, a.m, a.n};
}

std::vector<CriterionValue> score_angle_ratios(const AngleRatios& a, const std::vector<CriterionRange>& ranges) {
  std::vector<CriterionValue> out;
  for (const CriterionRange& r : ranges) {
    double v;
    if (r.name == "upsilon_deg") v = a.upsilon_deg;
    else if (r.name == "psi_deg") v = a.psi_deg;
    else if (r.name == "xi_deg") v = a.xi_deg;
    else if (r.name == "m") v = a.m;
    else if (r.name == "n") v = a.n;
    else throw std::invalid_argument("unknown criterion '" + r.name + "'; known: upsilon_deg, psi_deg, xi_deg, m, n");
    out.push_back({r.name, v, r.low, r.high, v >= r.low && v <= r.high});  // NaN fails
  }
  return out;
}

}  // namespace demcal::calibration
