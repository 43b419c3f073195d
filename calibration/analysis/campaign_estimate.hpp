#pragma once
// The expected wall time of a campaign on W workers of T threads each, from what the trials already in
// a store cost: `demcal validate STUDY.json --workers W --threads T --db STORE`, so that a user sizes a
// cluster allocation before submitting. Nothing here runs a simulation.
//
// The rule, stated with every estimate:
// - A trial's cost is its CPU seconds, taken as its work on one thread. Trials stored without CPU time
//   (the campaign ran several at once) count their wall seconds instead, which equal one thread's CPU
//   seconds when each ran on one thread (the default when a campaign has at least as many trials as
//   cores). A planned trial costs the mean of the finished trials of its kind (the same tests, the
//   study or its stage, at the same fidelity level), failed and unstable ones included: planned trials
//   will end in the same ways, and a failed trial may have run to a time limit. A kind with no finished
//   trial of its own is costed as the first kind that has some and runs the same tests (as written) at
//   the same level: a stage that re-runs an earlier stage's best points on more packings. Trials
//   already finished in the store cost nothing.
// - On T threads a trial of C CPU seconds takes C / (T x e) wall seconds: e = 1 on one thread; on two
//   or more, e is the range docs/performance.md measured for two threads against one (below). Nothing
//   beyond two threads was measured, so the same range is assumed there.
// - Trials go to the next free worker in the order the runner claims them (trial_schedule.hpp): an
//   optimiser's batches wait for each other, a screen's promoted points for its coarse pass, a stage
//   for the stage before it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "calibration/study/stages.hpp"
#include "calibration/study/study.hpp"
#include "db/trial_costs.hpp"

namespace demcal::calibration {

// `demcal bench`'s CPU efficiency of two threads against one (M particle-steps per CPU second, 2
// threads over 1) on settled beds of 10 000 (0.64) to 200 000 spheres (0.85): docs/performance.md,
// "Threads and jobs". A smaller bed scales worse, so the low end goes with small scenes.
inline constexpr double kTwoThreadEfficiencyLow = 0.64;
inline constexpr double kTwoThreadEfficiencyHigh = 0.85;

struct PlanRequest {
  int workers = 1;  // trials at once (ranks or jobs)
  int threads = 1;  // OpenMP threads of each
};

// The trials of one kind (same tests, same fidelity level) and what its complete trials cost.
struct TrialKind {
  std::string label;             // "stage 'bulk', level 1 'coarse'"; empty when the study has one kind
  std::string stage;             // the stage it belongs to; empty for a study on its own
  int fidelity_level = 0;
  std::int64_t planned = 0;      // in the plan (an upper bound when `at_most`)
  std::int64_t finished = 0;     // of them, finished in the store: they cost nothing
  std::int64_t to_run = 0;       // planned - finished (never below 0)
  bool at_most = false;          // an optimiser's evaluations, a screen's passing points: a bound
  std::int64_t measured = 0;     // finished trials of the store measured: complete, failed or unstable
  std::int64_t not_complete = 0; // of them, failed or unstable
  std::int64_t from_wall = 0;    // of them, without CPU time (wall seconds taken as CPU seconds)
  double mean_cpu_seconds = 0, min_cpu_seconds = 0, max_cpu_seconds = 0;  // [s] of `measured`
  std::optional<double> cpu_per_wall;            // CPU s per wall s of those with CPU time: threads busy
  double mean_particles = 0, mean_steps = 0;     // per trial, summed over its tests
  std::optional<double> particle_steps_per_cpu_second;
  std::string tests;      // the content hash of its tests as written (names and scenes)
  std::string costed_as;  // with no trial of its own: the label of the kind its costs are taken from
  bool costed() const { return measured > 0 || !costed_as.empty(); }
};

struct CampaignEstimate {
  PlanRequest request;
  bool with_store = false;
  std::vector<TrialKind> kinds;
  std::int64_t planned = 0, finished = 0, to_run = 0;
  bool at_most = false;
  // [s] at the high and the low thread efficiency (equal on one thread); empty when it cannot be
  // estimated, and `why` says why.
  std::optional<double> wall_low_seconds, wall_high_seconds;
  std::string why;
  std::vector<std::string> notes;  // what was assumed, for people
};

// A store given for planning must hold this study's trials (or none yet): InputError naming `path`,
// the study the store holds and the one expected, as `demcal run` refuses it.
void check_store_of_study(const std::string& path, const std::vector<db::StoredStudy>& stored, const Study& study);
void check_store_of_staged_study(const std::string& path, const std::vector<db::StoredStudy>& stored,
                                 const StagedStudy& staged);

// `stored`: the finished trials of the study's store; nullptr without a store.
CampaignEstimate estimate_campaign(const Study& study, const db::StoredCosts* stored, PlanRequest request);
CampaignEstimate estimate_staged_campaign(const StagedStudy& staged, const db::StoredCosts* stored,
                                          PlanRequest request);

}  // namespace demcal::calibration
