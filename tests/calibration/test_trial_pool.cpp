// How the campaign's writer takes finished trials off its pool: all that are there, in the order
// they finished, in one batch (one commit), up to a limit, waiting only for the first.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "calibration/campaign/trial_pool.hpp"

namespace demcal::calibration {
namespace {

TrialDone finished(std::int64_t id) {
  TrialDone d;
  d.task.trial.id = id;
  return d;
}

TEST(TakeFinished, TakesEveryTrialThereInTheOrderTheyFinished) {
  WorkQueue<TrialDone> done;
  for (std::int64_t id : {7, 3, 5}) done.push(finished(id));
  const std::vector<TrialDone> batch = take_finished(done, std::chrono::milliseconds(0));
  ASSERT_EQ(batch.size(), 3u);
  EXPECT_EQ(batch[0].task.trial.id, 7);
  EXPECT_EQ(batch[1].task.trial.id, 3);
  EXPECT_EQ(batch[2].task.trial.id, 5);
  EXPECT_TRUE(take_finished(done, std::chrono::milliseconds(0)).empty());
}

TEST(TakeFinished, StopsAtItsLimitAndLeavesTheRestForTheNextBatch) {
  WorkQueue<TrialDone> done;
  for (std::int64_t id = 1; id <= 5; ++id) done.push(finished(id));
  EXPECT_EQ(take_finished(done, std::chrono::milliseconds(0), 2).size(), 2u);
  const std::vector<TrialDone> rest = take_finished(done, std::chrono::milliseconds(0), 10);
  ASSERT_EQ(rest.size(), 3u);
  EXPECT_EQ(rest.front().task.trial.id, 3);
}

TEST(TakeFinished, WaitsForTheFirstTrialOnly) {
  WorkQueue<TrialDone> done;
  std::thread worker([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    done.push(finished(1));
  });
  // A trial that finishes within the wait is taken; nothing is waited for after it.
  const std::vector<TrialDone> batch = take_finished(done, std::chrono::seconds(10));
  worker.join();
  ASSERT_EQ(batch.size(), 1u);
  EXPECT_EQ(batch[0].task.trial.id, 1);
  // Nothing finishes: an empty batch once the wait is over.
  EXPECT_TRUE(take_finished(done, std::chrono::milliseconds(5)).empty());
}

}  // namespace
}  // namespace demcal::calibration
