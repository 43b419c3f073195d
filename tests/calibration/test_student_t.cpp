// Student's t against its closed forms: one degree of freedom is the Cauchy distribution, two has an
// algebraic quantile, and many tend to the normal.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "calibration/analysis/student_t.hpp"

namespace demcal::calibration {
namespace {

TEST(StudentT, OneDegreeOfFreedomIsCauchy) {
  for (double p : {0.6, 0.9, 0.975, 0.995})
    EXPECT_NEAR(student_t_quantile(p, 1.0), std::tan(std::numbers::pi * (p - 0.5)), 1e-9 * std::tan(std::numbers::pi * (p - 0.5)));
  EXPECT_NEAR(student_t_cdf(1.0, 1.0), 0.75, 1e-14);  // 1/2 + atan(1)/pi
}

TEST(StudentT, TwoDegreesOfFreedomHaveAnAlgebraicQuantile) {
  // t = (2p - 1) / sqrt(2 p (1 - p)).
  for (double p : {0.55, 0.8, 0.975, 0.999})
    EXPECT_NEAR(student_t_quantile(p, 2.0), (2 * p - 1) / std::sqrt(2 * p * (1 - p)), 1e-10);
}

TEST(StudentT, ManyDegreesOfFreedomAreNormal) {
  // The normal quantile of 0.975 is 1.959963985; at 1e7 degrees of freedom t differs by ~1e-7.
  EXPECT_NEAR(student_t_quantile(0.975, 1e7), 1.959963985, 1e-6);
  EXPECT_NEAR(student_t_cdf(0.0, 3.5), 0.5, 1e-15);
  EXPECT_NEAR(student_t_cdf(-2.0, 4.0) + student_t_cdf(2.0, 4.0), 1.0, 1e-14);
  EXPECT_NEAR(student_t_quantile(0.025, 7.0), -student_t_quantile(0.975, 7.0), 1e-12);
  EXPECT_THROW(student_t_quantile(1.0, 3.0), std::invalid_argument);
  EXPECT_THROW(student_t_cdf(1.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace demcal::calibration
