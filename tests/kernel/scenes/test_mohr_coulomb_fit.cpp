// The Mohr-Coulomb line from (normal stress, shear stress) pairs: exact data gives c and phi back to
// rounding, noisy data within what its noise allows, one pair a line through the origin.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kernel/scenes/mohr_coulomb_fit.hpp"

namespace demcal {
namespace {

TEST(MohrCoulombFit, RecoversCohesionAndFrictionFromExactPeaks) {
  const double c = 4.2e3, phi = 37.6;  // [Pa], [degrees]
  std::vector<StressPoint> pts;
  for (double s : {10e3, 25e3, 50e3}) pts.push_back({s, c + s * std::tan(phi * M_PI / 180.0)});
  const MohrCoulombLine line = fit_mohr_coulomb(pts);
  ASSERT_TRUE(line.valid);
  EXPECT_EQ(line.points, 3);
  // Exact data: only rounding separates the fit from the line (stresses of 1e4 Pa, doubles).
  EXPECT_NEAR(line.cohesion, c, 1e-8);
  EXPECT_NEAR(line.phi_deg, phi, 1e-10);
  EXPECT_NEAR(line.r_squared, 1.0, 1e-12);
}

TEST(MohrCoulombFit, NoisyPeaksWithinTheirScatter) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 300.0);  // [Pa], about 1 % of the stresses
  const double c = 2e3, phi = 14.0;
  std::vector<StressPoint> pts;
  for (int rep = 0; rep < 4; ++rep)
    for (double s : {10e3, 25e3, 50e3, 100e3}) pts.push_back({s, c + s * std::tan(phi * M_PI / 180.0) + noise(rng)});
  const MohrCoulombLine line = fit_mohr_coulomb(pts);
  ASSERT_TRUE(line.valid);
  // Standard errors of this design (16 points, sqrt(sum (sigma - mean)^2) = 137 kPa): slope 300 / 137e3 = 2.2e-3
  // (0.12 degrees at 14), intercept about 130 Pa; the bounds are four of them.
  EXPECT_NEAR(line.phi_deg, phi, 0.5);
  EXPECT_NEAR(line.cohesion, c, 520.0);
  EXPECT_GT(line.r_squared, 0.99);
  EXPECT_LT(line.r_squared, 1.0);
}

TEST(MohrCoulombFit, OnePairGoesThroughTheOrigin) {
  const MohrCoulombLine line = fit_mohr_coulomb({{20e3, 20e3 * std::tan(30.0 * M_PI / 180.0)}});
  ASSERT_TRUE(line.valid);
  EXPECT_EQ(line.cohesion, 0.0);
  EXPECT_NEAR(line.phi_deg, 30.0, 1e-12);
}

TEST(MohrCoulombFit, EqualNormalStressesHaveNoLine) {
  EXPECT_FALSE(fit_mohr_coulomb({{20e3, 10e3}, {20e3, 11e3}}).valid);
  EXPECT_FALSE(fit_mohr_coulomb({}).valid);
}

}  // namespace
}  // namespace demcal
