#pragma once
// Where a campaign's trials run. The writer (the campaign's own thread, the store's only user)
// pushes claimed trials on `tasks` and takes finished ones from `done`; what runs them is the
// pool's business: threads of this process (worker_pool.hpp) or the ranks of an MPI job
// (mpi_pool.hpp). The campaign code is the same for both.
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "calibration/campaign/trial_runner.hpp"
#include "calibration/campaign/work_queue.hpp"
#include "calibration/study/plan.hpp"
#include "calibration/study/study.hpp"
#include "db/records.hpp"

namespace demcal::calibration {

struct TrialTask {
  db::TrialRecord trial;
  PlannedPoint point;           // a copy: an optimizer campaign's points are made as it goes
  const Study* study = nullptr;  // the trial's study when not the pool's (searches of several studies)
};

struct TrialDone {
  TrialTask task;
  TrialOutcome outcome;
};

// Destroying a pool lets it finish every trial pushed on `tasks` (their outcomes go unread), then
// stops its workers; also on an exception in the writer.
class TrialPool {
 public:
  virtual ~TrialPool() = default;
  WorkQueue<TrialTask> tasks;
  WorkQueue<TrialDone> done;
};

// The trials that have finished, to be stored in one commit: the first waited for up to `wait`, then
// those already there (at most `most` in all). A commit per batch instead of per trial keeps the
// writer ahead of many short trials, and a kill keeps a batch whole or loses all of it (its trials
// are running in the store, and run again on resume), never half.
inline std::vector<TrialDone> take_finished(WorkQueue<TrialDone>& done, std::chrono::milliseconds wait,
                                            std::size_t most = 256) {
  std::vector<TrialDone> batch;
  for (auto d = done.pop_for(wait); d; d = batch.size() < most ? done.pop_for(std::chrono::milliseconds(0)) : std::nullopt)
    batch.push_back(std::move(*d));
  return batch;
}

// Workers outside this process that a campaign hands its trials to instead of its own threads.
// They live longer than one pool: a screen's two phases, a study's stages, each start a pool on
// the same workers.
class RemoteWorkers {
 public:
  virtual ~RemoteWorkers() = default;
  // Trials that run at once: the campaign keeps this many in flight, whatever its jobs.
  virtual int count() const = 0;
  // "2 MPI worker rank(s)", for the campaign's first line.
  virtual std::string describe() const = 0;
  // study: the trials' study unless a task names its own. threads: each trial's OpenMP threads,
  // the count a local run would give it, so that its numbers are the same.
  virtual std::unique_ptr<TrialPool> start(const Study& study, int threads) = 0;
};

}  // namespace demcal::calibration
