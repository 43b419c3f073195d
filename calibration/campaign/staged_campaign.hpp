#pragma once
// `demcal run` for a study of stages (calibration/study/stages.hpp): the stages in order, all in one
// store. A stage without "from" runs as its own study; a stage with one runs one study per model
// combination, holding (or starting from) the values of that combination's best point in the "from"
// stage: the first point of the stage's ranking that has a complete trial, level 0 first in a study
// with fidelity levels. A stage must finish before the next starts; each stage study is recorded in
// the store's `stages` table with its status and best points, so a restart (after a kill, Ctrl-C or
// a budget stop) skips the stages that finished without replaying them and resumes the first one
// that did not.
// A stage's budget is its own: "max_trials" counts that stage study's trials, not the earlier
// stages'; "max_hours" and "stop_at" are measured from when it starts in this run.
#include <cstdint>
#include <vector>

#include "calibration/campaign/campaign.hpp"
#include "calibration/study/stages.hpp"

namespace demcal::calibration {

struct StagedReport {
  CampaignReport campaign;                 // how the run ended (the stage that stopped it, if one did)
  std::vector<std::int64_t> last_studies;  // study ids of the last stage that ran or was found finished
};

// Throws InputError for a store holding other studies than this one's stages (an earlier version's
// stages count where this version has them unchanged: stages_store.hpp), or trials of a build with
// another results key (unless allow_version_change).
StagedReport run_staged_campaign(const StagedStudy& staged, const CampaignOptions& options);

}  // namespace demcal::calibration
