// Scoring a point from its trials: replicate means, pass/fail exactly at the band edges, the
// objective as a sum of squared relative errors, and failed trials left out.
#include <gtest/gtest.h>

#include <cmath>

#include "calibration/scoring/scoring.hpp"
#include "study_fixture.hpp"

namespace demcal::calibration {
namespace {

Target value_target(double value, double tolerance) {
  Target t;
  t.name = t.measurement = "a";
  t.value = value;
  t.tolerance = tolerance;
  return t;
}

Target range_target(double low, double high) {
  Target t;
  t.name = t.measurement = "b";
  t.low = low;
  t.high = high;
  return t;
}

TEST(Scoring, ValueTargetPassesAtTheToleranceEdge) {
  const Target t = value_target(1.0, 0.25);
  EXPECT_TRUE(target_passed(t, 1.25));
  EXPECT_TRUE(target_passed(t, 0.75));
  EXPECT_FALSE(target_passed(t, std::nextafter(1.25, 2.0)));
  EXPECT_FALSE(target_passed(t, NAN));
  EXPECT_DOUBLE_EQ(relative_error(t, 1.5), 0.5);
  EXPECT_DOUBLE_EQ(relative_error(value_target(0.0, 0.5), 0.25), 0.5);
}

TEST(Scoring, RangeTargetPassesOnItsEdges) {
  const Target t = range_target(2.0, 4.0);
  EXPECT_TRUE(target_passed(t, 2.0));
  EXPECT_TRUE(target_passed(t, 4.0));
  EXPECT_FALSE(target_passed(t, std::nextafter(4.0, 5.0)));
  EXPECT_FALSE(target_passed(t, std::nextafter(2.0, 1.0)));
  EXPECT_DOUBLE_EQ(relative_error(t, 3.0), 0.0);
  EXPECT_DOUBLE_EQ(relative_error(t, 4.5), 0.125);
  EXPECT_DOUBLE_EQ(relative_error(t, 1.0), -0.5);
}

Study two_target_study() {
  Study s;
  s.targets = {value_target(1.0, 0.1), range_target(2.0, 4.0)};
  return s;
}

TEST(Scoring, ObjectiveOverReplicateMeans) {
  const Study s = two_target_study();
  // Means a = 1.2, b = 5; the failed trial's wild values must not count.
  const std::vector<TrialMeasurements> trials{
      {db::TrialStatus::complete, 1.0, {{"a", 1.1}, {"b", 4.0}}},
      {db::TrialStatus::complete, 2.0, {{"a", 1.3}, {"b", 6.0}}},
      {db::TrialStatus::failed, 0.5, {{"a", 100.0}, {"b", 100.0}}},
  };
  const PointScores p = score_point(s, trials);
  ASSERT_EQ(p.scores.size(), 2u);
  EXPECT_EQ(p.scores[0].name, "target.a");
  EXPECT_NEAR(*p.scores[0].value, 1.2, 1e-12);
  EXPECT_FALSE(p.scores[0].passed);
  EXPECT_NEAR(*p.scores[0].low, 0.9, 1e-12);
  EXPECT_NEAR(*p.scores[0].high, 1.1, 1e-12);
  EXPECT_DOUBLE_EQ(*p.scores[1].value, 5.0);
  EXPECT_FALSE(p.scores[1].passed);
  EXPECT_NEAR(*p.summary.objective, 0.2 * 0.2 + 0.25 * 0.25, 1e-12);
  EXPECT_EQ(p.summary.criteria_passed, 0);
  EXPECT_EQ(p.summary.criteria_total, 2);
  EXPECT_EQ(p.summary.replicates, 2);
  EXPECT_DOUBLE_EQ(p.summary.wall_seconds, 3.5);
}

TEST(Scoring, NoCompleteTrialLeavesTheObjectiveEmpty) {
  const PointScores p = score_point(two_target_study(), {{db::TrialStatus::unstable, 1.0, {{"a", 1.0}}}});
  EXPECT_FALSE(p.summary.objective);
  EXPECT_FALSE(p.scores[0].value);
  EXPECT_FALSE(p.scores[0].passed);
  EXPECT_EQ(p.summary.replicates, 0);
}

TEST(Scoring, CriterionFromSignedForceMeans) {
  Study s;
  CriterionSpec c;
  c.forces = {"fx", "fy", "fz"};
  c.signs = {-1, 1, 1};
  c.ranges = {{"m", 0.4, 0.5}, {"upsilon_deg", 40.0, 50.0}};
  s.criterion = c;
  // Rx = 2, Ry = 2, Rz = 1: m = 0.5 (on the edge), upsilon = 45 degrees.
  const PointScores p = score_point(s, {{db::TrialStatus::complete, 1.0, {{"fx", -2.0}, {"fy", 2.0}, {"fz", 1.0}}}});
  ASSERT_EQ(p.scores.size(), 2u);
  EXPECT_EQ(p.scores[0].name, "criterion.m");
  EXPECT_DOUBLE_EQ(*p.scores[0].value, 0.5);
  EXPECT_TRUE(p.scores[0].passed);
  EXPECT_NEAR(*p.scores[1].value, 45.0, 1e-12);
  EXPECT_EQ(p.summary.criteria_passed, 2);
  EXPECT_FALSE(p.summary.objective);  // no targets: nothing to minimise
}

}  // namespace
}  // namespace demcal::calibration
