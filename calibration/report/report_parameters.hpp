#pragma once
// The report's table of calibrated parameters: for each ranked point, every parameter a study of the
// store fitted for it (its own study's, and for a study of stages each earlier stage's whose best
// point it inherited), with the standard error its value targets' replicate noise gives it and the
// interval its range targets leave it (calibration/analysis/parameter_uncertainty.hpp).
#include <sstream>
#include <vector>

#include "db/store.hpp"

namespace demcal::calibration {

void calibrated_parameters_section(std::ostringstream& o, const db::Store& store, const std::vector<db::RankingRow>& rows,
                                   const std::vector<db::PointMeasurements>& means, int top);

}  // namespace demcal::calibration
