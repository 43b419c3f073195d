// Measured restitution equals the requested one within 1 % for both normal models: the linear
// dashpot's damping ratio is exact for the linear oscillator; the Hertz dashpot's coefficient is
// solved from the dimensionless damped Hertz equation. Velocity Verlet evaluates the dashpot with the
// half-step velocity (as LAMMPS/LIGGGHTS do), an error of order zeta * omega * dt: at e = 0.1
// (zeta = 0.59) a step of 2 % of critical misses by 1.6 %, so the test uses 0.5 % (error ~0.4 %).
#include <gtest/gtest.h>

#include "kernel/contact/normal/hertz_damping.hpp"
#include "tests/kernel/kernel_test_support.hpp"
#include "kernel/contact/models.hpp"

namespace demcal {
namespace {

double measured_restitution(contact::NormalChoice normal, double e, double impact_speed) {
  Interaction in;
  in.set(contact::param::restitution, e);
  in.set(contact::param::friction, 0.3);
  System s = testing::one_material_system(testing::kGlass, in, {normal, normal == contact::choice_of<contact::normal::Hertz>() ? contact::choice_of<contact::tangential::Mindlin>() : contact::choice_of<contact::tangential::LinearSpringCoulomb>()});
  const double r = 0.005;
  s.particles.add_sphere(Vec3(-r - 1e-6, 0, 0), Vec3(impact_speed / 2, 0, 0), Vec3::Zero(), r, 2500.0, 0, false);
  s.particles.add_sphere(Vec3(r + 1e-6, 0, 0), Vec3(-impact_speed / 2, 0, 0), Vec3::Zero(), r, 2500.0, 0, false);
  testing::set_step(s, 0.005);
  Simulation sim(std::move(s));
  bool touched = false;
  for (int k = 0; k < 1'000'000; ++k) {
    sim.step();
    const auto& P = sim.system().particles;
    const double gap = (P.position.col(0) - P.position.col(1)).norm() - 2 * r;
    if (gap < 0) touched = true;
    if (touched && gap > 1e-7) break;
  }
  const auto& P = sim.system().particles;
  const int a = P.id[0] == 0 ? 0 : 1, b = 1 - a;
  return (P.velocity(0, b) - P.velocity(0, a)) / impact_speed;
}

class Restitution : public ::testing::TestWithParam<std::tuple<contact::NormalChoice, double>> {};

TEST_P(Restitution, MeasuredMatchesRequested) {
  const auto [normal, e] = GetParam();
  for (double speed : {0.1, 1.0}) EXPECT_NEAR(measured_restitution(normal, e, speed) / e, 1.0, 0.01) << "speed " << speed;
}

INSTANTIATE_TEST_SUITE_P(BothNormalModels, Restitution,
                         ::testing::Combine(::testing::Values(contact::choice_of<contact::normal::Hertz>(),
                                                              contact::choice_of<contact::normal::LinearSpringDashpot>()),
                                            ::testing::Values(0.1, 0.5, 0.9)));

TEST(HertzDamping, RoundTripsRestitution) {
  for (double e : {0.05, 0.3, 0.7, 0.99}) {
    const double c = contact::normal::hertz_damping_coefficient(e);
    EXPECT_NEAR(contact::normal::hertz_restitution(c), e, 1e-9);
  }
  EXPECT_EQ(contact::normal::hertz_damping_coefficient(1.0), 0.0);
  EXPECT_THROW(contact::normal::hertz_damping_coefficient(0.0), std::invalid_argument);
}

}  // namespace
}  // namespace demcal
