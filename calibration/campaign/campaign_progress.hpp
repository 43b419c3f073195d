#pragma once
// What a campaign tells the person running it after each finished trial. On a terminal: one
// progress line redrawn in place (a bar, trials done/failed/total, the current best objective,
// ETA). Otherwise (a log file, a test): one plain line per trial, as grep and tail want it.
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

#include "calibration/campaign/trial_runner.hpp"
#include "db/records.hpp"
#include "db/store.hpp"

namespace demcal::calibration {

class CampaignProgress {
 public:
  // total: trials in the campaign (for an optimizer, the most it can run: `total_is_bound`);
  // finished: complete/failed/unstable trials already in the store; to_run: what this run expects
  // to run, for the ETA.
  CampaignProgress(std::ostream* log, bool bar, std::int64_t total, const db::TrialCounts& finished,
                   std::int64_t to_run, bool total_is_bound = false);
  ~CampaignProgress();

  // at_once: how many trials the campaign runs side by side now (its workers, or fewer when its
  // searches ask for fewer). The ETA is the mean wall time of this run's trials times the trials
  // left, over that: an estimate from the elapsed time alone counts a first round of trials that ran
  // together as one after another (a 2.5-hour stage on two workers read 5 hours after its first trial).
  void trial_done(const db::TrialRecord& trial, const TrialOutcome& outcome, const std::optional<db::RankingRow>& best,
                  int at_once = 1);
  // A line of its own (e.g. an optimiser's summary): on a terminal the bar is cleared first and
  // redrawn after it.
  void say(const std::string& line);
  // Ends the bar's line so later output starts on a fresh one.
  void finish();

 private:
  void draw();
  // [s] until the trials left have run, from this run's trials so far.
  double eta_seconds() const;

  std::ostream* log_;
  bool bar_;
  std::int64_t total_, done_, failed_, to_run_, ran_ = 0;
  double wall_ = 0;  // [s] summed over this run's trials
  int at_once_ = 1;
  bool bound_;
  std::optional<double> best_;
  bool drawn_ = false;
};

// The study's best point for the progress lines, kept as trials are stored. Only the point a trial
// was stored for changes its scores, so the best either stays, is overtaken by that point, or is
// that point (whose score may have fallen): only then is the ranking read again. Reading the
// ranking (it ranks every point) after each trial made the writer's time per trial grow with the
// store: 2.2 ms a trial over 1000 trials of microseconds, 4 ms over 3000.
class BestPointWatch {
 public:
  const std::optional<db::RankingRow>& after_trial(const db::Store& store, const std::string& study_hash,
                                                   std::int64_t point_id);

 private:
  std::optional<db::RankingRow> best_;
};

// h:mm:ss
std::string clock_text(double seconds);

}  // namespace demcal::calibration
