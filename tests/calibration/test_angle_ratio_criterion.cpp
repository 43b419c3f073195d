// Seed 001's criterion from its measured plow-body forces, and pass/fail at the range edges.
#include <gtest/gtest.h>

#include <cmath>

#include "calibration/scoring/angle_ratio_criterion.hpp"

namespace demcal::calibration {
namespace {

TEST(AngleRatioCriterion, SeedOnePublishedAnglesAndRatios) {
  // Rx = 612.71 N, Ry = 182.075 N, Rz = 125.78 N: seed 001 prints 16.56, 11.61, 34.65 deg, m 0.21, n 0.30.
  // The exact arctangents are 16.550, 11.601 and 34.637 deg: the paper's angles sit about 0.01 deg
  // higher (its rounding of intermediate values), so the tolerance is 0.015 deg.
  const AngleRatios a = angle_ratios({612.71, 182.075, 125.78});
  EXPECT_NEAR(a.upsilon_deg, 16.56, 0.015);
  EXPECT_NEAR(a.psi_deg, 11.61, 0.015);
  EXPECT_NEAR(a.xi_deg, 34.65, 0.015);
  EXPECT_NEAR(a.upsilon_deg, 16.5500, 1e-4);
  EXPECT_NEAR(a.xi_deg, 34.6373, 1e-4);
  EXPECT_NEAR(a.m, 0.21, 0.005);
  EXPECT_NEAR(a.n, 0.30, 0.005);
}

TEST(AngleRatioCriterion, PassesInsideAndOnEdgesFailsOutside) {
  const AngleRatios a = angle_ratios({612.71, 182.075, 125.78});
  const auto inside = score_angle_ratios(a, {{"upsilon_deg", 10, 28}, {"psi_deg", -12, 12}, {"xi_deg", -45, 45}});
  for (const auto& v : inside) EXPECT_TRUE(v.passed) << v.name;
  EXPECT_TRUE(score_angle_ratios(a, {{"m", a.m, 1.0}})[0].passed);   // low edge is inclusive
  EXPECT_TRUE(score_angle_ratios(a, {{"n", 0.0, a.n}})[0].passed);   // high edge is inclusive
  EXPECT_FALSE(score_angle_ratios(a, {{"psi_deg", -12, 11.6}})[0].passed);
  EXPECT_FALSE(score_angle_ratios(a, {{"xi_deg", 45, 55}})[0].passed);
}

TEST(AngleRatioCriterion, UndefinedRatiosFailAndUnknownNamesThrow) {
  const AngleRatios a = angle_ratios({0.0, 0.0, 10.0});
  EXPECT_TRUE(std::isnan(a.m));
  EXPECT_FALSE(score_angle_ratios(a, {{"m", -1e9, 1e9}})[0].passed);
  EXPECT_THROW(score_angle_ratios(a, {{"zeta", 0, 1}}), std::invalid_argument);
}

}  // namespace
}  // namespace demcal::calibration
