// Fitting a parameter's relation to a condition value (relation_fit.hpp): exact data give the
// coefficients back to rounding; noisy synthetic per-condition results give coefficients within their
// stated standard errors, and the 95 % band covers the true relation about 95 % of the time.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "calibration/analysis/relation_fit.hpp"

namespace demcal::calibration {
namespace {

const std::vector<double> kMoisture{0.18, 0.21, 0.235, 0.25, 0.27};

TEST(RelationFit, ExactDataGiveTheCoefficientsBack) {
  std::vector<double> lin, quad, pow_;
  for (double x : kMoisture) {
    lin.push_back(-1.0 + 10.0 * x);
    quad.push_back(0.5 - 2.0 * x + 30.0 * x * x);
    pow_.push_back(4.0 * std::pow(x, 1.7));
  }
  const RelationFit l = fit_relation("linear", kMoisture, lin);
  ASSERT_TRUE(l.fitted) << l.note;
  EXPECT_NEAR(l.coefficients[0], -1.0, 1e-10);
  EXPECT_NEAR(l.coefficients[1], 10.0, 1e-9);
  EXPECT_LT(l.band_95(0.2), 1e-9);
  const RelationFit q = fit_relation("quadratic", kMoisture, quad);
  ASSERT_TRUE(q.fitted) << q.note;
  EXPECT_NEAR(q.coefficients[2], 30.0, 1e-6);
  const RelationFit p = fit_relation("power", kMoisture, pow_);
  ASSERT_TRUE(p.fitted) << p.note;
  EXPECT_NEAR(p.coefficients[0], 4.0, 1e-9);
  EXPECT_NEAR(p.coefficients[1], 1.7, 1e-9);
  EXPECT_EQ(relation_text(l, "w"), "-1 + 10 w");
  EXPECT_EQ(relation_text(p, "w"), "4 w^1.7");
}

TEST(RelationFit, NoisyConditionsGiveCoefficientsWithinTheirErrorsAndABandThatCovers) {
  // 400 synthetic campaigns: the calibrated value at each of 5 moistures carries noise of sd 0.05.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  int covered_mid = 0, within_2se = 0;
  const int runs = 400;
  for (int k = 0; k < runs; ++k) {
    std::vector<double> y;
    for (double x : kMoisture) y.push_back(-1.0 + 10.0 * x + noise(rng));
    const RelationFit f = fit_relation("linear", kMoisture, y);
    ASSERT_TRUE(f.fitted);
    ASSERT_EQ(f.dof, 3);
    covered_mid += std::abs(f.value(0.22) - (-1.0 + 10.0 * 0.22)) <= f.band_95(0.22);
    within_2se += std::abs(f.coefficients[1] - 10.0) <= 2.0 * f.standard_errors[1];
  }
  // 95 % nominal; 400 runs give a binomial sd of 1.1 %: 91-99 % is a 3.5-sigma window.
  EXPECT_GT(covered_mid, int(0.91 * runs));
  EXPECT_LT(covered_mid, int(0.99 * runs));
  // Two t-standard errors over 3 dof cover 86 %.
  EXPECT_GT(within_2se, int(0.80 * runs));
}

TEST(RelationFit, WeightsFavourThePreciseConditions) {
  // A wild value at 0.27 with a large standard error barely moves the line through the others.
  std::vector<double> y, se;
  for (double x : kMoisture) {
    y.push_back(-1.0 + 10.0 * x);
    se.push_back(0.01);
  }
  y.back() += 1.0;
  se.back() = 100.0;
  const RelationFit f = fit_relation("linear", kMoisture, y, se);
  ASSERT_TRUE(f.fitted);
  EXPECT_NEAR(f.coefficients[1], 10.0, 1e-3);
}

TEST(RelationFit, TooFewConditionsOrBadValuesSaySo) {
  EXPECT_FALSE(fit_relation("quadratic", {0.2, 0.3}, {1.0, 2.0}).fitted);
  EXPECT_EQ(fit_relation("quadratic", {0.2, 0.3}, {1.0, 2.0}).note, "a quadratic relation needs at least 3 conditions, got 2");
  const RelationFit exact = fit_relation("linear", {0.2, 0.3}, {1.0, 2.0});
  EXPECT_TRUE(exact.fitted);
  EXPECT_TRUE(std::isnan(exact.band_95(0.25)));
  EXPECT_NE(exact.note.find("no band"), std::string::npos);
  EXPECT_FALSE(fit_relation("power", {0.2, 0.3, 0.4}, {1.0, -2.0, 3.0}).fitted);
}

}  // namespace
}  // namespace demcal::calibration
