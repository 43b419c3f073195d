#pragma once
// The report's section for a study with conditions: for each combination and parameter, the value
// each condition's own best point gives it, against the condition value, with the fitted relations
// and the linear one's 95 % band drawn through them (calibration/analysis/condition_analysis.hpp).
#include <sstream>

#include "db/store.hpp"

namespace demcal::calibration {

// Writes nothing for a store whose studies have no conditions.
void conditions_section(std::ostringstream& o, const db::Store& store);

}  // namespace demcal::calibration
