#pragma once
// Seed 001's direction angles and ratios of a tillage tool's draft force components, the one place
// the formulas live (the draft_force scene reports them, calibration scores them):
//   upsilon = atan(Ry / Rx), psi = atan(Rz / Rx), xi = atan(Rz / Ry)   [deg]
//   m = Rz / Rx, n = Ry / Rx                                             [-]
// Rx opposes travel, Ry is lateral, Rz vertical [N]; sign conventions: docs/scenes.md, "Axes and signs".
// A ratio with a zero denominator comes out as NaN (undefined, and it fails any range it is scored on).
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace demcal {

struct DraftAngles {
  double upsilon_deg, psi_deg, xi_deg, m, n;
};

// Their names, in DraftAngles' order: the draft_force scene's measurement names and the keys of a
// study's criterion ranges.
inline constexpr std::array<const char*, 5> kDraftAngleNames{"upsilon_deg", "psi_deg", "xi_deg", "m", "n"};
inline std::array<double, 5> values(const DraftAngles& a) { return {a.upsilon_deg, a.psi_deg, a.xi_deg, a.m, a.n}; }

inline DraftAngles draft_angles(double rx, double ry, double rz) {
  auto ratio = [](double num, double den) { return den != 0.0 ? num / den : std::numeric_limits<double>::quiet_NaN(); };
  auto degrees = [](double radians) { return radians * 180.0 / std::numbers::pi; };
  const double n = ratio(ry, rx), m = ratio(rz, rx), rz_ry = ratio(rz, ry);
  return {degrees(std::atan(n)), degrees(std::atan(m)), degrees(std::atan(rz_ry)), m, n};
}

}  // namespace demcal
