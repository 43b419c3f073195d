// Finishing a trial writes everything or nothing; non-finite values become NULL.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "db/store.hpp"
#include "test_support.hpp"

namespace demcal::db {
namespace {

using testing::scalar_int;
using testing::StoreFixture;

struct StoreFinish : StoreFixture {
  std::int64_t point = add_point("p1");
  std::int64_t trial = store.ensure_trial(point, 0, 0, 42, "t1");

  TrialResult complete_result() const {
    TrialResult result;
    result.trial_id = trial;
    result.status = TrialStatus::complete;
    result.wall_seconds = 12.5;
    result.particles = 5000;
    result.steps = 200000;
    result.finished_at = 1234.5;
    result.resolved_parameters = {{"youngs_modulus", 1e7}, {"time_step", 1e-6}};
    result.scene = "drum";
    result.measurements = {{"angle_of_repose", 31.5}, {"bulk_density", 1540.0}};
    result.series = {{"torque", {{"t", {0.0, 0.1}}, {"value", {1.0, 2.0}}}}};
    return result;
  }
};

TEST_F(StoreFinish, WritesStatusCostMeasurementsAndSeries) {
  ASSERT_TRUE(store.claim_next_trial("w", 60, 1000));
  store.finish_trial(complete_result());

  const auto record = store.trial(trial);
  ASSERT_TRUE(record);
  EXPECT_EQ(record->status, TrialStatus::complete);
  EXPECT_EQ(record->wall_seconds, 12.5);
  EXPECT_EQ(record->particles, 5000);
  EXPECT_EQ(record->steps, 200000);
  EXPECT_EQ(record->finished_at, 1234.5);
  EXPECT_FALSE(record->lease_until);
  EXPECT_EQ(record->resolved_parameters["time_step"], 1e-6);
  EXPECT_EQ(record->scene, "drum");
  EXPECT_EQ(record->reason, "");
  EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM trials WHERE reason IS NULL"), 1);

  const PointDetail detail = store.show_point(point);
  ASSERT_EQ(detail.trials.size(), 1u);
  ASSERT_EQ(detail.trials[0].measurements.size(), 2u);
  EXPECT_EQ(detail.trials[0].measurements[0].name, "angle_of_repose");
  EXPECT_EQ(detail.trials[0].measurements[0].value, 31.5);
  const auto series = store.series_of(trial);
  ASSERT_EQ(series.size(), 1u);
  EXPECT_EQ(series[0].json["value"][1], 2.0);
}

TEST_F(StoreFinish, ConstraintFailureMidwayWritesNothingOfTheTrial) {
  ASSERT_TRUE(store.claim_next_trial("w", 60, 1000));
  TrialResult result = complete_result();
  // The first measurement and the status update succeed before the duplicate name fails.
  result.measurements.push_back({"angle_of_repose", 30.0});
  try {
    store.finish_trial(result);
    FAIL() << "duplicate measurement accepted";
  } catch (const DbError& error) {
    EXPECT_EQ(error.file(), path);
    EXPECT_NE(std::string(error.what()).find("trial " + std::to_string(trial) +
                                             ": cannot store measurement \"angle_of_repose\""),
              std::string::npos)
        << error.what();
  }

  EXPECT_EQ(store.trial(trial)->status, TrialStatus::running);
  EXPECT_FALSE(store.trial(trial)->wall_seconds);
  EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM measurements"), 0);
  EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM series"), 0);
  EXPECT_FALSE(store.connection().in_transaction());

  result = complete_result();
  result.measurements.push_back({"", 1.0});  // violates CHECK (length(name) > 0)
  EXPECT_THROW(store.finish_trial(result), DbError);
  EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM measurements"), 0);

  // The trial can still be finished properly afterwards.
  store.finish_trial(complete_result());
  EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM measurements"), 2);
}

TEST_F(StoreFinish, FinishedTrialKeepsItsResults) {
  store.finish_trial(complete_result());
  TrialResult again = complete_result();
  again.status = TrialStatus::failed;
  again.measurements = {{"angle_of_repose", 99.0}};
  EXPECT_THROW(store.finish_trial(again), DbError);
  EXPECT_EQ(store.trial(trial)->status, TrialStatus::complete);
  EXPECT_EQ(store.measurements_of("angle_of_repose"), std::vector<double>{31.5});
}

TEST_F(StoreFinish, RejectsUnfinishedStatusAndUnknownTrial) {
  TrialResult result = complete_result();
  result.status = TrialStatus::running;
  EXPECT_THROW(store.finish_trial(result), DbError);
  result = complete_result();
  result.trial_id = 999;
  EXPECT_THROW(store.finish_trial(result), DbError);
  EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM measurements"), 0);
}

TEST_F(StoreFinish, NonFiniteMeasurementsAreStoredAsNullAndReasonKept) {
  TrialResult result = complete_result();
  result.status = TrialStatus::unstable;
  result.reason = "kinetic energy diverged at step 1200";
  result.wall_seconds = std::numeric_limits<double>::infinity();
  result.measurements = {{"angle_of_repose", std::nan("")},
                         {"bulk_density", std::numeric_limits<double>::infinity()},
                         {"porosity", -std::numeric_limits<double>::infinity()},
                         {"mass", 2.0}};
  store.finish_trial(result);

  EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM measurements WHERE value IS NULL"), 3);
  EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM measurements WHERE value = 2.0"), 1);
  const auto record = store.trial(trial);
  EXPECT_EQ(record->reason, "kinetic energy diverged at step 1200");
  EXPECT_EQ(record->status, TrialStatus::unstable);
  EXPECT_FALSE(record->wall_seconds);
  const auto measurements = store.show_point(point).trials.at(0).measurements;
  ASSERT_EQ(measurements.size(), 4u);
  EXPECT_FALSE(measurements[0].value);  // angle_of_repose
  EXPECT_EQ(measurements[2].value, 2.0);  // mass
}

TEST_F(StoreFinish, WithScoresIsOneTransaction) {
  const std::vector<CriterionScore> scores = {{"angle_of_repose", 31.5, true, 30.0, 33.0}};
  PointSummary summary{1, 1, 0.25, 1, 12.5};
  store.finish_trial_with_scores(complete_result(), scores, summary);
  EXPECT_EQ(store.ranking(1).at(0).point_id, point);

  // A second trial whose scores are invalid (more passed than total) leaves no trace.
  const std::int64_t second = store.ensure_trial(point, 1, 0, 43, "t2");
  TrialResult result = complete_result();
  result.trial_id = second;
  PointSummary broken{3, 1, 0.1, 2, 25.0};
  EXPECT_THROW(store.finish_trial_with_scores(result, scores, broken), DbError);
  EXPECT_EQ(store.trial(second)->status, TrialStatus::pending);
  EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM measurements WHERE trial_id = " +
                                  std::to_string(second)),
            0);
  EXPECT_EQ(store.ranking(1).at(0).replicates, 1);
}

TEST_F(StoreFinish, ScoresAreRecomputedInPlace) {
  store.write_point_scores(point, {{"angle_of_repose", 29.0, false, 30.0, 33.0}},
                           {0, 1, 1.0, 1, 10.0});
  store.write_point_scores(point, {{"angle_of_repose", 31.0, true, 30.0, 33.0}},
                           {1, 1, 0.2, 2, 20.0});
  const PointDetail detail = store.show_point(point);
  ASSERT_EQ(detail.scores.size(), 1u);
  EXPECT_TRUE(detail.scores[0].passed);
  EXPECT_EQ(detail.scores[0].value, 31.0);
  ASSERT_TRUE(detail.summary);
  EXPECT_EQ(detail.summary->replicates, 2);
  EXPECT_EQ(detail.summary->objective, 0.2);
}

}  // namespace
}  // namespace demcal::db
