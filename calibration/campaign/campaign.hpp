#pragma once
// The campaign runner behind `demcal run`: enumerates a design study into the store, then runs its
// pending trials on worker threads. One writer (the calling thread) owns the store and is the only
// one to touch SQLite; workers get trials and return results through queues. Each finished trial
// is written with its point's recomputed scores in one transaction, so a campaign killed at any
// moment loses at most the trials that were running, and those are run again on the next start.
#include <atomic>
#include <cstdint>
#include <iosfwd>
#include <string>

#include "calibration/study/study.hpp"
#include "db/records.hpp"

namespace demcal::calibration {

class RemoteWorkers;

struct CampaignOptions {
  std::string db_path;
  int jobs = 0;   // trial workers; 0: the study's "jobs", else one per core
  int cores = 0;  // 0: campaign_cores(); workers x OpenMP threads stay within it
  const std::atomic<bool>* stop = nullptr;  // when set, stop claiming and finish running trials
  std::ostream* log = nullptr;              // progress lines; nullptr: none
  bool progress_bar = false;                // log is a terminal: one line redrawn in place
  // The build that runs the trials, stored with each (`demcal run` sets it from build_info). Its
  // results_key is compared with the stored trials' on every start (build_check.hpp); empty: unknown,
  // nothing is stored or checked.
  db::BuildStamp build;
  bool allow_version_change = false;  // resume a store of another results key anyway
  // Where the trials run: nullptr, on `jobs` threads of this process; else on these workers (the
  // ranks of `mpirun -np N demcal run`), as many at once as they are. Each trial gets the threads
  // it would get here, cores / jobs, so that its numbers do not depend on where it ran.
  RemoteWorkers* workers = nullptr;
};

// The cores a campaign spreads its workers and their OpenMP threads over when `requested` is 0:
// OMP_NUM_THREADS when it is set to a positive number (the user asked for no more threads than that),
// else what the hardware reports.
int campaign_cores(int requested);

enum class CampaignEnd { finished, interrupted, budget };

struct CampaignReport {
  CampaignEnd end = CampaignEnd::finished;
  std::string message;       // why it stopped, for people
  std::int64_t ran = 0;      // trials run by this call
  db::TrialCounts counts;    // the store's trials at the end
};

// An optimizer study runs its optimiser once per model combination (optimizer_campaign.hpp).
// Throws InputError for a store holding a different study or trials of a build with another
// results key (unless allow_version_change), db::DbError for a file that is not a demcal store.
CampaignReport run_campaign(const Study& study, const CampaignOptions& options);

// "host:pid", the worker name stored with claimed trials.
std::string worker_name();

}  // namespace demcal::calibration
