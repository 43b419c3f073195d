#pragma once
// Running one trial in a process of its own (`demcal trial`: the request as JSON on its stdin,
// the outcome as JSON on its stdout), so that a trial that crashes, is killed or runs out of
// memory takes only that process down and its caller learns how it died. What an MPI worker rank
// does with every trial it gets (mpi_pool.hpp).
#include <optional>
#include <string>

#include "calibration/campaign/trial_runner.hpp"

namespace demcal::calibration {

struct ProcessRun {
  std::optional<TrialOutcome> outcome;  // empty: the process died
  std::string death;                    // how: "killed by signal 9 (Killed)", "exited with status 2: ..."
};

// exe: the demcal program; request_json: a trial request (trial_wire.hpp) as text. label names
// the trial on the process's command line (`demcal trial --trial 7`), for ps and for tests.
// Blocks until the process has ended.
ProcessRun run_trial_process(const std::string& exe, const std::string& request_json, const std::string& label);

// A trial whose process died runs once more, on another worker where there is one; when that
// process dies too, the trial is stored failed with this reason, so that a trial that kills every
// process it runs in cannot hold a campaign up forever.
constexpr int kTrialProcessRuns = 2;
TrialOutcome died_every_time(const std::string& first_death, const std::string& last_death);

// What `demcal trial` does: reads a request from `in`, runs it on its threads and writes the
// outcome to `out`; a request it cannot read gets {"error": "..."} and exit status 2.
int serve_one_trial(int in_fd, int out_fd);

}  // namespace demcal::calibration
