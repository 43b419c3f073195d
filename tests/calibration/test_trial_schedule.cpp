// The runner's hand-out played through: equal trials take ceil(trials / workers) rounds, a batch waits
// for the one before it, and chains beyond `at_once` wait for a running one to end.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "calibration/analysis/trial_schedule.hpp"

namespace demcal::calibration {
namespace {

TEST(TrialSchedule, EqualTrialsTakeCeilTrialsOverWorkersRounds) {
  const SchedulePhase ten = independent_trials(std::vector<double>(10, 2.0));
  EXPECT_DOUBLE_EQ(phase_wall_seconds(ten, 1), 20.0);
  EXPECT_DOUBLE_EQ(phase_wall_seconds(ten, 2), 10.0);
  EXPECT_DOUBLE_EQ(phase_wall_seconds(ten, 4), 6.0);  // 3 rounds
  EXPECT_DOUBLE_EQ(phase_wall_seconds(ten, 5), 4.0);
  EXPECT_DOUBLE_EQ(phase_wall_seconds(ten, 64), 2.0);
}

TEST(TrialSchedule, TrialsGoToTheNextFreeWorkerInOrder) {
  // Two workers: 1, 1 at once; the third 1 on the first free one (t = 1..2), the 3 on the other (1..4).
  EXPECT_DOUBLE_EQ(phase_wall_seconds(independent_trials({1.0, 1.0, 1.0, 3.0}), 2), 4.0);
  // The long trial claimed first runs beside the three short ones.
  EXPECT_DOUBLE_EQ(phase_wall_seconds(independent_trials({3.0, 1.0, 1.0, 1.0}), 2), 3.0);
}

TEST(TrialSchedule, ABatchWaitsForTheOneBefore) {
  SchedulePhase p;
  p.chains.push_back({{{1.0, 1.0}, {1.0, 1.0}}});
  p.chains.push_back({{{1.0, 1.0}, {1.0, 1.0}}});
  EXPECT_DOUBLE_EQ(phase_wall_seconds(p, 4), 2.0);  // both chains at once, one round a batch
  EXPECT_DOUBLE_EQ(phase_wall_seconds(p, 8), 2.0);  // idle workers do not shorten a chain
  p.at_once = 1;
  EXPECT_DOUBLE_EQ(phase_wall_seconds(p, 4), 4.0);  // the second chain starts when the first ends
  EXPECT_DOUBLE_EQ(phase_wall_seconds(p, 1), 8.0);
}

TEST(TrialSchedule, EmptyBatchesAndChainsCostNothing) {
  SchedulePhase p;
  p.chains.push_back({{{}, {2.0}, {}}});
  p.chains.push_back({});
  p.at_once = 1;
  EXPECT_DOUBLE_EQ(phase_wall_seconds(p, 3), 2.0);
  EXPECT_DOUBLE_EQ(phase_wall_seconds(SchedulePhase{}, 3), 0.0);
}

TEST(TrialSchedule, PhasesRunOneAfterTheOther) {
  const std::vector<SchedulePhase> phases{independent_trials({1.0, 1.0}), independent_trials({5.0})};
  EXPECT_DOUBLE_EQ(wall_seconds(phases, 2), 6.0);
}

TEST(TrialSchedule, NoWorkersIsRefused) {
  EXPECT_THROW(phase_wall_seconds(independent_trials({1.0}), 0), std::invalid_argument);
}

}  // namespace
}  // namespace demcal::calibration
