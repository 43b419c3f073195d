// Enqueueing the design idempotently and handing trials out: pending first, then expired leases.
#include <gtest/gtest.h>

#include "db/store.hpp"
#include "test_support.hpp"

namespace demcal::db {
namespace {

using testing::scalar_int;
using testing::StoreFixture;

using StoreTrials = StoreFixture;

TEST_F(StoreTrials, EnsureIsIdempotentByHash) {
  EXPECT_EQ(store.ensure_study("angle of repose", {{"name", "aor"}}, "study-hash"), study);
  const std::int64_t point = add_point("p1");
  EXPECT_EQ(add_point("p1"), point);
  EXPECT_NE(add_point("p2", 2e7), point);
  const std::int64_t trial = store.ensure_trial(point, 0, 0, 17, "t1");
  EXPECT_EQ(store.ensure_trial(point, 0, 0, 17, "t1"), trial);
  EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM points"), 2);
  EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM trials"), 1);
  const auto record = store.trial(trial);
  ASSERT_TRUE(record);
  EXPECT_EQ(record->status, TrialStatus::pending);
  EXPECT_EQ(record->seed, 17);
  EXPECT_EQ(record->hash, "t1");
  EXPECT_EQ(record->attempts, 0);
}

TEST_F(StoreTrials, ReusedHashWithOtherContentIsRefused) {
  const std::int64_t point = add_point("p1", 1e7);
  EXPECT_THROW(add_point("p1", 5e7), DbError);
  store.ensure_trial(point, 0, 0, 17, "t1");
  EXPECT_THROW(store.ensure_trial(point, 1, 0, 18, "t1"), DbError);
  EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM trials"), 1);
}

TEST_F(StoreTrials, TrialNeedsAnExistingPoint) {
  EXPECT_THROW(store.ensure_trial(999, 0, 0, 1, "orphan"), DbError);
  EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM trials"), 0);
}

TEST_F(StoreTrials, ClaimTakesPendingInOrderThenExpiredLeases) {
  const std::int64_t point = add_point("p1");
  const std::int64_t a = store.ensure_trial(point, 0, 0, 1, "a");
  const std::int64_t b = store.ensure_trial(point, 1, 0, 2, "b");

  auto first = store.claim_next_trial("w1", 60, 1000);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->id, a);
  EXPECT_EQ(first->status, TrialStatus::running);
  EXPECT_EQ(first->worker, "w1");
  EXPECT_EQ(first->lease_until, 1060.0);
  EXPECT_EQ(first->started_at, 1000.0);
  EXPECT_EQ(first->attempts, 1);

  // b is pending, so it goes before a's lease can expire-and-be-retaken.
  auto second = store.claim_next_trial("w1", 60, 2000);
  ASSERT_TRUE(second);
  EXPECT_EQ(second->id, b);

  // Nothing pending now; at t=2000 a's lease (until 1060) is expired, b's (until 2060) is live.
  auto retaken = store.claim_next_trial("w2", 60, 2000);
  ASSERT_TRUE(retaken);
  EXPECT_EQ(retaken->id, a);
  EXPECT_EQ(retaken->worker, "w2");
  EXPECT_EQ(retaken->attempts, 2);

  EXPECT_FALSE(store.claim_next_trial("w3", 60, 2001));  // both leases live
}

TEST_F(StoreTrials, LiveLeaseIsNeverClaimedAndCompleteNever) {
  const std::int64_t point = add_point("p1");
  const std::int64_t done = store.ensure_trial(point, 0, 0, 1, "done");
  const std::int64_t live = store.ensure_trial(point, 1, 0, 2, "live");
  ASSERT_EQ(store.claim_next_trial("w", 10, 100)->id, done);
  TrialResult result;
  result.trial_id = done;
  result.status = TrialStatus::complete;
  store.finish_trial(result);
  ASSERT_EQ(store.claim_next_trial("w", 1000, 100)->id, live);

  EXPECT_FALSE(store.claim_next_trial("w", 10, 500));  // live lease until 1100
  auto expired = store.claim_next_trial("w", 10, 2000);
  ASSERT_TRUE(expired);
  EXPECT_EQ(expired->id, live);
  result.trial_id = live;
  result.status = TrialStatus::unstable;
  store.finish_trial(result);
  // Everything is finished: no time in the future makes a finished trial claimable again.
  EXPECT_FALSE(store.claim_next_trial("w", 10, 1e12));
  EXPECT_EQ(store.trial(done)->status, TrialStatus::complete);
  EXPECT_EQ(store.trial(live)->status, TrialStatus::unstable);
}

TEST_F(StoreTrials, RenewLeaseKeepsTrialFromBeingRetaken) {
  const std::int64_t point = add_point("p1");
  const std::int64_t id = store.ensure_trial(point, 0, 0, 1, "a");
  ASSERT_TRUE(store.claim_next_trial("w", 10, 100));
  store.renew_lease(id, 500);
  EXPECT_FALSE(store.claim_next_trial("w2", 10, 200));
  EXPECT_EQ(store.claim_next_trial("w2", 10, 500)->id, id);  // expires exactly at lease_until
  EXPECT_THROW(store.renew_lease(id + 100, 900), DbError);
}

TEST_F(StoreTrials, RenewingAFinishedTrialIsRefused) {
  const std::int64_t point = add_point("p1");
  const std::int64_t id = store.ensure_trial(point, 0, 0, 1, "a");
  store.claim_next_trial("w", 10, 100);
  TrialResult result;
  result.trial_id = id;
  result.status = TrialStatus::failed;
  result.reason = "overlap at start";
  store.finish_trial(result);
  EXPECT_THROW(store.renew_lease(id, 900), DbError);
  EXPECT_EQ(store.trial(id)->status, TrialStatus::failed);
}

TEST_F(StoreTrials, ResetRunningTrialsOnResume) {
  const std::int64_t point = add_point("p1");
  const std::int64_t a = store.ensure_trial(point, 0, 0, 1, "a");
  const std::int64_t b = store.ensure_trial(point, 1, 0, 2, "b");
  store.ensure_trial(point, 2, 0, 3, "c");
  store.claim_next_trial("w", 1e6, 100);
  store.claim_next_trial("w", 1e6, 100);
  EXPECT_EQ(store.trial_counts().running, 2);

  EXPECT_EQ(store.reset_running_trials(), 2);
  const TrialCounts counts = store.trial_counts();
  EXPECT_EQ(counts.running, 0);
  EXPECT_EQ(counts.pending, 3);
  EXPECT_FALSE(store.trial(a)->lease_until);
  EXPECT_EQ(store.trial(b)->worker, "");
  EXPECT_EQ(store.claim_next_trial("w", 10, 200)->id, a);
}

TEST_F(StoreTrials, ClaimSurvivesReopen) {
  const std::int64_t point = add_point("p1");
  const std::int64_t a = store.ensure_trial(point, 0, 0, 1, "a");
  store.claim_next_trial("w", 10, 100);
  store = Store::open(path, OpenMode::create_or_open);  // the killed runner restarts
  auto again = store.claim_next_trial("w", 10, 200);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->id, a);
  EXPECT_EQ(again->attempts, 2);
}

TEST_F(StoreTrials, BatchTransactionIsAllOrNothing) {
  EXPECT_THROW(store.transaction([&] {
    const std::int64_t point = add_point("p1");
    store.ensure_trial(point, 0, 0, 1, "a");
    throw std::runtime_error("design enumeration failed");
  }),
               std::runtime_error);
  EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM points"), 0);
  EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM trials"), 0);

  store.transaction([&] {
    const std::int64_t point = add_point("p1");
    store.ensure_trial(point, 0, 0, 1, "a");
    // A failing write inside the batch that the caller handles undoes only itself.
    EXPECT_THROW(store.ensure_trial(999, 0, 0, 1, "orphan"), DbError);
  });
  EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM trials"), 1);
}

}  // namespace
}  // namespace demcal::db
