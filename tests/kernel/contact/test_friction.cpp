// A sphere launched sliding (v0, no spin) on a plane: Coulomb friction decelerates it at mu g until
// it rolls at 5/7 v0 (solid sphere, no rolling resistance). With constant_torque the rolling decays
// at 5/7 mu_r g and the sphere stops at the distance predicted from both phases.
// Tolerance 1 %: the sphere starts at its static overlap, the tangential spring's elastic stage
// lasts ~1e-3 of the sliding phase, and the step is 10 % of Rayleigh.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/kernel/kernel_test_support.hpp"
#include "kernel/contact/models.hpp"

namespace demcal {
namespace {

const Material kSoft{"soft", 2500.0, 1e8, 0.3};
constexpr double kG = 9.81, kR = 0.01, kV0 = 1.0, kMu = 0.3;

Simulation launched_sphere(double rolling_friction, contact::RollingChoice rolling, contact::TangentialChoice tangential) {
  Interaction in;
  in.set(contact::param::restitution, 0.3);
  in.set(contact::param::friction, kMu);
  in.set(contact::param::rolling_friction, rolling_friction);
  System s = testing::one_material_system(kSoft, in, {contact::choice_of<contact::normal::Hertz>(), tangential, contact::choice_of<contact::adhesion::None>(), rolling},
                                          Vec3(0, 0, -kG));
  testing::add_plane(s, Vec3::Zero(), Vec3::UnitZ());
  const double m = 2500.0 * 4.0 / 3.0 * M_PI * kR * kR * kR;
  // Static Hertz overlap against a wall: m g = 4/3 E* sqrt(R) delta^1.5, E* = E / (2 (1 - nu^2)).
  const double e_star = kSoft.young / (2.0 * (1.0 - kSoft.poisson * kSoft.poisson));
  const double delta = std::pow(m * kG / (4.0 / 3.0 * e_star * std::sqrt(kR)), 2.0 / 3.0);
  s.particles.add_sphere(Vec3(0, 0, kR - delta), Vec3(kV0, 0, 0), Vec3::Zero(), kR, 2500.0, 0, false);
  testing::set_step(s, 0.1);
  return Simulation(std::move(s));
}

class SlidingSphere : public ::testing::TestWithParam<contact::TangentialChoice> {};

TEST_P(SlidingSphere, DeceleratesAtMuGThenRollsAtFiveSevenths) {
  Simulation sim = launched_sphere(0.0, contact::choice_of<contact::rolling::None>(), GetParam());
  const double t_roll = 2.0 * kV0 / (7.0 * kMu * kG);  // end of sliding
  while (sim.system().time < 0.5 * t_roll) sim.step();
  const double v_half = sim.system().particles.velocity(0, 0);
  EXPECT_NEAR((kV0 - v_half) / sim.system().time / (kMu * kG), 1.0, 0.01);
  while (sim.system().time < 3.0 * t_roll) ASSERT_TRUE(sim.step()) << sim.status().reason;
  const auto& P = sim.system().particles;
  EXPECT_NEAR(P.velocity(0, 0) / (5.0 / 7.0 * kV0), 1.0, 0.01);
  EXPECT_NEAR(P.angular_velocity(1, 0) * kR / P.velocity(0, 0), 1.0, 0.01);  // rolling without slip
}

INSTANTIATE_TEST_SUITE_P(BothTangentialModels, SlidingSphere,
                         ::testing::Values(contact::choice_of<contact::tangential::Mindlin>(), contact::choice_of<contact::tangential::LinearSpringCoulomb>()));

TEST(ConstantTorque, SphereStopsAtPredictedDistance) {
  const double mu_r = 0.05;
  Simulation sim = launched_sphere(mu_r, contact::choice_of<contact::rolling::ConstantTorque>(), contact::choice_of<contact::tangential::Mindlin>());
  // Sliding: v = v0 - mu g t, w R = 5/2 (mu - mu_r) g t (rolling torque acts as soon as it spins),
  // until v = w R. Then rolling with deceleration 5/7 mu_r g.
  const double t1 = kV0 / (kG * (kMu + 2.5 * (kMu - mu_r)));
  const double v1 = kV0 - kMu * kG * t1;
  const double expected = kV0 * t1 - 0.5 * kMu * kG * t1 * t1 + v1 * v1 / (2.0 * 5.0 / 7.0 * mu_r * kG);
  const double x0 = sim.system().particles.position(0, 0);
  double stop_time = -1.0;
  while (sim.system().time < 10.0) {
    ASSERT_TRUE(sim.step()) << sim.status().reason;
    if (sim.system().particles.velocity(0, 0) <= 1e-4) {
      stop_time = sim.system().time;
      break;
    }
  }
  ASSERT_GT(stop_time, 0.0);
  EXPECT_NEAR((sim.system().particles.position(0, 0) - x0) / expected, 1.0, 0.01);
  // And it stays stopped: no creep once the rolling torque has brought it to rest.
  const double x_stop = sim.system().particles.position(0, 0);
  for (int k = 0; k < 20000; ++k) sim.step();
  EXPECT_LT(std::abs(sim.system().particles.position(0, 0) - x_stop), 1e-4 * kR);
}

}  // namespace
}  // namespace demcal
