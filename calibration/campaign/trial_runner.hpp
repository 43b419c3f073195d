#pragma once
// Running one trial: every test scene of the study at one design point. Never throws for what a
// simulation does: bad input or an exception becomes a `failed` trial with the reason, an
// unstable run an `unstable` one, so that one bad point cannot end a campaign.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibration/study/plan.hpp"
#include "calibration/study/study.hpp"
#include "db/records.hpp"

namespace demcal::calibration {

struct TrialOutcome {
  db::TrialStatus status = db::TrialStatus::complete;
  std::string reason;
  double wall_seconds = 0;
  std::int64_t particles = 0;  // summed over the tests
  std::int64_t steps = 0;
  std::int64_t particle_steps = 0;         // particles x steps of each scene, summed
  std::optional<double> cpu_seconds;       // CPU time over the trial: its thread's, or the process's (see WorkerPool)
  std::map<std::string, double> measurements;  // prefixed "<test>." when the study has several tests
  // A scene's "series" object (e.g. draft_force's force_trace: {"travel": [...], "Rx": [...], ...}),
  // one record per member, named like the measurements.
  std::vector<db::SeriesRecord> series;
};

// What a scene's "status" makes of the trial: `complete`, and `not_converged` (a draft_force run that
// reached its travel cap before the standard error of Rx met the precision: the steady-window
// numbers are there, with their standard errors and stopped_on_precision = 0) are complete trials;
// `unstable` is unstable; anything else (no_steady_window, drifting: a window whose Rx still trends
// beyond what the precision allows, no heap, ...) is failed.
db::TrialStatus trial_status_of_scene(const std::string& scene_status);

// What one trial runs, worked out from the study: each test's scene with the point's models and
// parameters, then its fidelity level's patches, written in. It needs no study to run, so it is
// what a trial process on another machine gets (trial_wire.hpp); run_trial is run_trial_request of it.
struct TrialTest {
  std::string name;   // its measurements' prefix ("" for a lone test)
  std::string file;   // relative paths inside the scene resolve against it
  nlohmann::json scene;
  std::string error;  // why the scene could not be patched; the trial fails there when it gets to it
};
struct TrialRequest {
  std::vector<TrialTest> tests;
  int threads = 1;  // OpenMP threads of the trial, also written into each scene's "threads"
};

// seed: the trial's packing seed (see patched_scene). threads: as for run_trial.
TrialRequest trial_request(const Study& study, const PlannedPoint& point, int threads, std::int64_t seed);

// Runs the tests in order; the first that does not end complete ends the trial with its reason.
// The calling thread's OpenMP thread count is left as it is (the worker sets it).
TrialOutcome run_trial_request(const TrialRequest& request);

// seed: the trial's packing seed (see patched_scene).
TrialOutcome run_trial(const Study& study, const PlannedPoint& point, int threads, std::int64_t seed);

}  // namespace demcal::calibration
