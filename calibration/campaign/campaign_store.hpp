#pragma once
// The campaign's side of the results store: enqueueing a plan and writing a finished trial with
// its point's scores. Used only by the writer thread.
#include <cstdint>
#include <map>

#include "calibration/campaign/trial_runner.hpp"
#include "calibration/study/plan.hpp"
#include "calibration/study/study.hpp"
#include "db/store.hpp"

namespace demcal::calibration {

// Refuses (InputError) a store that already holds a different study: results of two studies in
// one file would rank together. Then enqueues every point and trial of the plan in one
// transaction; known hashes find their existing rows. Returns point id -> index into plan.points.
std::map<std::int64_t, std::size_t> enqueue_plan(db::Store& store, const Study& study, const Plan& plan);

// finish_trial_with_scores for one outcome, the point's scores recomputed over all its finished
// trials (those already stored and this one), stamped with the build that ran it.
void write_outcome(db::Store& store, const Study& study, const PlannedPoint& point, const db::TrialRecord& trial,
                   const TrialOutcome& outcome, const db::BuildStamp& build);

}  // namespace demcal::calibration
