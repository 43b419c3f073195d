// The McKyes (1985) wide-blade equation against the worked example: alpha 45, phi 30, delta 20 degrees,
// d 0.15 m, w 1 m, gamma 16 kN/m^3, c 10 kPa, q = c_a = 0.
#include <gtest/gtest.h>

#include <cmath>

#include "kernel/scenes/wide_blade_theory.hpp"

namespace demcal {
namespace {

WideBladeInput worked_example() {
  WideBladeInput in;
  in.rake_deg = 45.0;
  in.phi_deg = 30.0;
  in.delta_deg = 20.0;
  in.depth = 0.15;
  in.width = 1.0;
  in.unit_weight = 16e3;
  in.cohesion = 10e3;
  return in;
}

// The example's figures are given to 4-5 digits: 1e-4 relative is their last digit.
void expect_relative(double got, double want, const char* what) {
  EXPECT_NEAR(got, want, 1e-4 * std::abs(want)) << what;
}

// The example's factors were evaluated at beta rounded to 33.79 degrees; the exact minimum of N_gamma
// is at 33.7933 (N_gamma is stationary there, N_ca is not: 0.58454 against 0.58441), so the factors are
// checked at the stated beta and the search separately.
TEST(WideBladeTheory, WorkedExampleFactorsAtTheStatedRuptureAngle) {
  const WideBladeForce f = wide_blade_at(worked_example(), 33.79);
  expect_relative(f.N_gamma, 1.4356, "N_gamma");
  expect_relative(f.N_c, 1.9978, "N_c");
  expect_relative(f.N_q, 2.8711, "N_q");
  expect_relative(f.N_ca, 0.5844, "N_ca");
  expect_relative(f.P, 3513.5, "P");
  expect_relative(f.H, 3184.3, "H");
}

TEST(WideBladeTheory, WorkedExampleAtTheMinimisingRuptureAngle) {
  const WideBladeForce f = wide_blade_force(worked_example());
  // The stated 33.79 is rounded to 0.01 degrees.
  EXPECT_NEAR(f.beta_deg, 33.79, 0.005);
  // P and H hardly depend on the last digits of beta (3513.38 N at the exact minimum).
  expect_relative(f.N_gamma, 1.4356, "N_gamma");
  expect_relative(f.P, 3513.5, "P");
  expect_relative(f.H, 3184.3, "H");
}

TEST(WideBladeTheory, RuptureAngleMinimisesNGamma) {
  const WideBladeInput in = worked_example();
  const WideBladeForce f = wide_blade_force(in);
  for (double step : {-1.0, -0.1, 0.1, 1.0}) EXPECT_GT(wide_blade_at(in, f.beta_deg + step).N_gamma, f.N_gamma) << step;
}

TEST(WideBladeTheory, VerticalFrictionlessBladeIsRankinePassive) {
  // alpha = 90, delta = 0, c = 0: the Rankine passive force 0.5 gamma d^2 Kp, Kp = tan^2(45 + phi/2),
  // on the failure plane beta = 45 - phi/2.
  WideBladeInput in = worked_example();
  in.rake_deg = 90.0;
  in.delta_deg = 0.0;
  in.cohesion = 0.0;
  const WideBladeForce f = wide_blade_force(in);
  const double kp = std::pow(std::tan((45.0 + 15.0) * M_PI / 180.0), 2);
  EXPECT_NEAR(f.beta_deg, 30.0, 1e-6);
  EXPECT_NEAR(f.H, 0.5 * 16e3 * 0.15 * 0.15 * kp, 1e-9 * f.H);
  EXPECT_NEAR(f.V, 0.0, 1e-9 * f.H);
}

}  // namespace
}  // namespace demcal
