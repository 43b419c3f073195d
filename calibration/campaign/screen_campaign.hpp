#pragma once
// A multi-fidelity ("screen") campaign: every design point at the study's coarse screen level,
// then the best of them again at level 0 (the reference), in one `demcal run`. Resumable like a
// design campaign: the screen plan is the same on every start, and the promoted points follow
// from the stored screen results once every screen trial has finished, so a restart finds the
// same level-0 points by their hashes and runs only what is missing.
#include <cstdint>
#include <vector>

#include "calibration/campaign/campaign.hpp"
#include "calibration/study/fidelity.hpp"
#include "db/records.hpp"

namespace demcal::calibration {

// The point ids of `ranking` (best first) to re-run at level 0: rows at the screen level only,
// those passing every criterion when spec.promote_passing, at most spec.promote_best of them.
std::vector<std::int64_t> promoted_point_ids(const std::vector<db::RankingRow>& ranking, const FidelitySpec& spec);

CampaignReport run_screen_campaign(const Study& study, const CampaignOptions& options);

}  // namespace demcal::calibration
