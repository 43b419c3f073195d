// The read side analysis uses: point detail, counts, measurement values and means.
#include <gtest/gtest.h>

#include <cmath>

#include "db/store.hpp"
#include "test_support.hpp"

namespace demcal::db {
namespace {

using testing::StoreFixture;

struct StoreQueries : StoreFixture {
  std::int64_t p1 = add_point("p1", 1e7);
  std::int64_t p2 = add_point("p2", 2e7);

  std::int64_t finished(std::int64_t point, int replicate, TrialStatus status, double angle) {
    const std::int64_t id = store.ensure_trial(point, replicate, 0, replicate,
                                               std::to_string(point) + "/" +
                                                   std::to_string(replicate));
    TrialResult result;
    result.trial_id = id;
    result.status = status;
    result.measurements = {{"angle_of_repose", angle}};
    store.finish_trial(result);
    return id;
  }
};

TEST_F(StoreQueries, CountsByStatus) {
  finished(p1, 0, TrialStatus::complete, 30);
  finished(p1, 1, TrialStatus::failed, 0);
  finished(p1, 2, TrialStatus::unstable, 0);
  store.ensure_trial(p2, 0, 0, 0, "q0");
  store.ensure_trial(p2, 1, 0, 1, "q1");
  store.ensure_trial(p2, 2, 0, 2, "q2");
  store.claim_next_trial("w", 60, 0);  // takes q0, the lowest pending id
  const TrialCounts counts = store.trial_counts();
  EXPECT_EQ(counts.complete, 1);
  EXPECT_EQ(counts.failed, 1);
  EXPECT_EQ(counts.unstable, 1);
  EXPECT_EQ(counts.running, 1);
  EXPECT_EQ(counts.pending, 2);
  EXPECT_EQ(counts.total(), 6);
}

TEST_F(StoreQueries, MeasurementValuesAndMeansUseCompleteFiniteValuesOnly) {
  finished(p1, 0, TrialStatus::complete, 30);
  finished(p1, 1, TrialStatus::complete, 32);
  finished(p1, 2, TrialStatus::complete, std::nan(""));
  finished(p1, 3, TrialStatus::failed, 90);
  finished(p2, 0, TrialStatus::complete, 40);

  EXPECT_EQ(store.measurements_of("angle_of_repose"), (std::vector<double>{30, 32, 40}));
  EXPECT_TRUE(store.measurements_of("no_such").empty());

  const auto means = store.point_measurement_means();
  ASSERT_EQ(means.size(), 2u);
  EXPECT_EQ(means[0].point_id, p1);
  EXPECT_EQ(means[0].complete_trials, 3);
  EXPECT_DOUBLE_EQ(means[0].means.at("angle_of_repose"), 31.0);
  EXPECT_EQ(means[0].counts.at("angle_of_repose"), 2);
  EXPECT_EQ(means[0].parameters["youngs_modulus"], 1e7);
  EXPECT_DOUBLE_EQ(means[1].means.at("angle_of_repose"), 40.0);
  // The sample standard deviation of 30 and 32 (the NaN and the failed trial's 90 left out); one
  // value has none.
  EXPECT_NEAR(means[0].standard_deviations.at("angle_of_repose"), std::sqrt(2.0), 1e-12);
  EXPECT_FALSE(means[1].standard_deviations.count("angle_of_repose"));
  EXPECT_GT(means[0].study_id, 0);
  EXPECT_FALSE(means[0].normal.empty());
}

TEST_F(StoreQueries, ShowPointGathersTrialsMeasurementsAndScores) {
  const std::int64_t a = finished(p1, 0, TrialStatus::complete, 30);
  const std::int64_t b = finished(p1, 1, TrialStatus::complete, 32);
  finished(p2, 0, TrialStatus::complete, 40);
  store.write_point_scores(p1, {{"angle_of_repose", 31.0, true, 30.0, 33.0}},
                           {1, 1, 0.1, 2, 3.0});

  const PointDetail detail = store.show_point(p1);
  EXPECT_EQ(detail.point.id, p1);
  EXPECT_EQ(detail.point.study_id, study);
  EXPECT_EQ(detail.point.record.hash, "p1");
  EXPECT_EQ(detail.point.record.rolling, "constant_torque");
  ASSERT_EQ(detail.trials.size(), 2u);
  EXPECT_EQ(detail.trials[0].trial.id, a);
  EXPECT_EQ(detail.trials[1].trial.id, b);
  ASSERT_EQ(detail.trials[1].measurements.size(), 1u);
  EXPECT_EQ(detail.trials[1].measurements[0].value, 32.0);
  ASSERT_EQ(detail.scores.size(), 1u);
  EXPECT_EQ(detail.scores[0].low, 30.0);
  ASSERT_TRUE(detail.summary);
  EXPECT_EQ(detail.summary->criteria_passed, 1);

  EXPECT_FALSE(store.show_point(p2).summary);
  EXPECT_THROW(store.show_point(999), DbError);
}

}  // namespace
}  // namespace demcal::db
