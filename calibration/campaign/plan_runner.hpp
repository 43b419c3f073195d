#pragma once
// Running the pending trials of one enumerated plan into the store: what a design campaign does,
// and each phase of a multi-fidelity one.
#include <string>

#include "calibration/campaign/campaign.hpp"
#include "calibration/study/plan.hpp"

namespace demcal::calibration {

// Enqueues `plan` (known hashes find their rows), resets trials a killed run left running, and
// runs every pending trial. `phase` prefixes the progress lines ("" for a one-phase campaign).
CampaignReport run_plan(const Study& study, const Plan& plan, const CampaignOptions& options,
                        const std::string& phase = {});

}  // namespace demcal::calibration
