#pragma once
// A trial request and its outcome as JSON text: what a trial process reads on stdin and writes on
// stdout (`demcal trial`), and what the MPI ranks send each other. Numbers survive exactly
// (nlohmann::json writes the shortest text that reads back to the same double), so a trial run
// from its JSON gives the bits the same trial gives in the campaign's own process.
#include <string>

#include <nlohmann/json.hpp>

#include "calibration/campaign/trial_runner.hpp"

namespace demcal::calibration {

nlohmann::json request_to_json(const TrialRequest& request);
// Throws InputError naming what is missing or of the wrong type.
TrialRequest request_from_json(const nlohmann::json& j);

// Measurements that are not finite travel as the strings "nan", "inf" and "-inf" (JSON has no
// number for them).
nlohmann::json outcome_to_json(const TrialOutcome& outcome);
// Throws InputError naming what is missing or of the wrong type.
TrialOutcome outcome_from_json(const nlohmann::json& j);

}  // namespace demcal::calibration
