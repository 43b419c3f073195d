#include "calibration/angle_ratio_criterion.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace demcal::calibration {

namespace {
double ratio(double num, double den) { return den != 0.0 ? num / den : std::nan(""); }
double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }
}  // namespace

AngleRatios angle_ratios(const DraftForces& f) {
  const double n = ratio(f.ry, f.rx), m = ratio(f.rz, f.rx), rz_ry = ratio(f.rz, f.ry);
  return {degrees(std::atan(n)), degrees(std::atan(m)), degrees(std::atan(rz_ry)), m, n};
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
