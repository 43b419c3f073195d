#pragma once
// The wall time of a campaign's trials on W workers, found by playing the runner's hand-out through:
// a worker that comes free takes the next trial in the order the runner claims them (lowest id
// first), so equal trials take ceil(trials / W) rounds. An optimiser asks for one batch of trials at
// a time (its replicates, a gradient's difference points) and waits for all of them before its next
// batch: a chain of batches. Several chains (one per model combination) run at once when one batch
// leaves workers idle. Phases (a screen's coarse pass, then the promoted points; the stages of a
// study of stages) run one after the other. Costs are in seconds of wall time per trial.
#include <cstddef>
#include <vector>

namespace demcal::calibration {

struct ScheduleChain {
  std::vector<std::vector<double>> batches;  // [s] per trial; a batch starts when the one before ended
};

struct SchedulePhase {
  std::vector<ScheduleChain> chains;  // started in order, at most `at_once` at a time
  std::size_t at_once = 0;            // 0: all at once
};

// The time from the first trial of the phase starting to its last ending, on `workers` (>= 1) [s].
double phase_wall_seconds(const SchedulePhase& phase, int workers);

// The phases one after the other [s].
double wall_seconds(const std::vector<SchedulePhase>& phases, int workers);

// A phase of independent trials (a design), in the order the runner claims them.
SchedulePhase independent_trials(const std::vector<double>& seconds);

}  // namespace demcal::calibration
