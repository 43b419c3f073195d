#pragma once
// Running the pending trials of one enumerated plan into the store: what a design campaign does,
// and each phase of a multi-fidelity one.
#include <string>
#include <vector>

#include "calibration/campaign/campaign.hpp"
#include "calibration/study/plan.hpp"

namespace demcal::calibration {

// Enqueues `plan` (known hashes find their rows), resets trials a killed run left running, and
// runs every pending trial. `phase` prefixes the progress lines ("" for a one-phase campaign).
CampaignReport run_plan(const Study& study, const Plan& plan, const CampaignOptions& options,
                        const std::string& phase = {});

// Several studies' plans at once (a design stage's combinations): every plan enqueued, then all
// their trials on the same jobs, claimed in the order they were enqueued. The first study's `jobs`
// and `budget` hold for the run.
struct StudyPlan {
  const Study* study;
  const Plan* plan;
};
CampaignReport run_plans(const std::vector<StudyPlan>& plans, const CampaignOptions& options,
                         const std::string& phase = {});

}  // namespace demcal::calibration
