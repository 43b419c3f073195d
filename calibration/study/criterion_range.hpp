#pragma once
// One band of seed 001's angle-and-ratio criterion, as a study states it. Its own header so that the
// study (which reads the bands) need not include the criterion's formulas and scoring
// (calibration/scoring/angle_ratio_criterion.hpp), which sit in the room above.
#include <string>

namespace demcal::calibration {

struct CriterionRange {
  std::string name;  // upsilon_deg | psi_deg | xi_deg | m | n
  double low, high;  // inclusive
};

}  // namespace demcal::calibration
