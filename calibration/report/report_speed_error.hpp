#pragma once
// The HTML report's speed-against-error section: the numbers `demcal analyze --speed-error`
// prints (calibration/analysis/speed_error.hpp, not recomputed here) as one log-log plot per measurement of
// cost (wall seconds per trial) against error relative to level 0, with the Pareto front, the
// max-error threshold, the reference's noise and the cheapest level within the threshold, and a
// table of the same numbers.
#include <set>
#include <string>

#include "calibration/analysis/speed_error.hpp"

namespace demcal::calibration {

// scored: the measurement names the study scores; when any of them differs between the levels,
// only those are drawn and tabulated (the others are named in one line), else every measurement
// that differs is. At most max_plots plots; the table has all of them. A store with one fidelity
// level gets one line.
std::string speed_error_html(const SpeedErrorAnalysis& analysis, const std::set<std::string>& scored, int max_plots);

}  // namespace demcal::calibration
