// The progress lines of a campaign (calibration/campaign/campaign_progress.hpp): the ETA counts the
// trials that run side by side, so a first round of trials that ran together does not read as one
// after another.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "calibration/campaign/campaign_progress.hpp"

namespace demcal::calibration {
namespace {

std::string last_line(const std::ostringstream& log) {
  std::string s = log.str();
  if (!s.empty() && s.back() == '\n') s.pop_back();
  return s.substr(s.rfind('\n') == std::string::npos ? 0 : s.rfind('\n') + 1);
}

std::string eta_of(const std::string& line) { return line.substr(line.rfind("ETA ") + 4); }

TEST(CampaignProgress, TheEtaIsTheMeanTrialTimesTheTrialsLeftOverThoseRunningSideBySide) {
  std::ostringstream log;
  {
    CampaignProgress progress(&log, false, 5, db::TrialCounts{}, 5);
    db::TrialRecord trial;
    trial.point_id = 1;
    trial.replicate = 1;
    TrialOutcome outcome;
    outcome.wall_seconds = 100.0;
    progress.trial_done(trial, outcome, std::nullopt, 2);
    EXPECT_EQ(eta_of(last_line(log)), "0:03:20");  // 100 s x 4 left / 2 at once
    outcome.wall_seconds = 300.0;
    progress.trial_done(trial, outcome, std::nullopt, 2);
    EXPECT_EQ(eta_of(last_line(log)), "0:05:00");  // mean 200 s x 3 left / 2
    progress.trial_done(trial, outcome, std::nullopt, 1);
    EXPECT_EQ(eta_of(last_line(log)), "0:07:47");  // one search left: 233.3 s x 2, one after the other
    progress.trial_done(trial, outcome, std::nullopt, 2);
    EXPECT_EQ(eta_of(last_line(log)), "0:04:10");  // the last trial runs alone: 250 s
    progress.trial_done(trial, outcome, std::nullopt, 2);
    EXPECT_EQ(eta_of(last_line(log)), "0:00:00");
  }
  EXPECT_NE(log.str().find("[1/5] point 1 rep 1 complete 1e+02 s  ETA"), std::string::npos) << log.str();
}

}  // namespace
}  // namespace demcal::calibration
