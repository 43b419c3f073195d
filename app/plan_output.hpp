#pragma once
// A campaign's expected wall time as `demcal validate --workers W --threads T` prints it: lines for
// people, or one JSON object for programs (--json).
#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

#include "calibration/analysis/campaign_estimate.hpp"

namespace demcal::app {

// `store`: the path the costs came from; empty without one.
void print_plan(std::ostream& out, const calibration::CampaignEstimate& e, const std::string& store);
nlohmann::json plan_json(const calibration::CampaignEstimate& e, const std::string& store);

// 42 s, 3.5 min, 2.1 h, 3.4 d: the unit that keeps the number between about 1 and 100.
std::string duration_text(double seconds);

}  // namespace demcal::app
