#pragma once
// Seed 001's complex criterion of a tillage tool's draft force components (formulas in
// kernel/scenes/draft_angles.hpp, shared with the draft_force scene):
//   upsilon = atan(Ry / Rx), psi = atan(Rz / Rx), xi = atan(Rz / Ry)   [deg]
//   m = Rz / Rx, n = Ry / Rx                                             [-]
// A design point passes when every value lies within the range the study states, all at once.
// Rx opposes travel, Ry is lateral, Rz vertical [N] (sign conventions: docs/scenes.md, "Axes and signs").
#include <optional>
#include <string>
#include <vector>

#include "calibration/study/criterion_range.hpp"
#include "kernel/scenes/draft_angles.hpp"

namespace demcal::calibration {

struct DraftForces {
  double rx, ry, rz;  // [N]
};

using AngleRatios = DraftAngles;

// Undefined ratios (Rx or Ry of zero) come out as NaN, which fails any range.
AngleRatios angle_ratios(const DraftForces& f);

struct CriterionValue {
  std::string name;
  double value;
  double low, high;
  bool passed;
};

// Scores every stated range; unknown names throw std::invalid_argument naming the known ones.
std::vector<CriterionValue> score_angle_ratios(const AngleRatios& a, const std::vector<CriterionRange>& ranges);

}  // namespace demcal::calibration
