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
  const bool hertz = normal == contact::choice_of<contact::normal::Hertz>();
  const contact::TangentialChoice tangential = hertz ? contact::choice_of<contact::tangential::Mindlin>()
                                                     : contact::choice_of<contact::tangential::LinearSpringCoulomb>();
  System s = testing::one_material_system(testing::kGlass, in, {normal, tangential});
  const double r = 0.005;
  s.particles.add_sphere(Vec3(-r - 1e-6, 0, 0), Vec3(impact_speed / 2, 0, 0), Vec3::Zero(), r, 2500.0, 0, false);
  s.particles.add_sphere(Vec3(r + 1e-6, 0, 0), Vec3(-impact_speed / 2, 0, 0), Vec3::Zero(), r, 2500.0, 0, false);
  testing::set_step(s, 0.005);
  Simulation sim(std::move(s));
  return testing::head_on_restitution(sim, impact_speed, 1e-7);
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

// What hertz.hpp says of the damping: if the damped force could pull, Tsuji's formula would give e
// (to 1e-5: the integration is accurate to ~1e-6), so no solve would be needed; the contact's force is
// clipped at zero, with which the formula gives too high a restitution, and the solved coefficient is
// larger than the formula's.
TEST(HertzDamping, TsujiFormulaIsExactOnlyWhenTheForceMayPull) {
  for (double e : {0.1, 0.3, 0.5, 0.8}) {
    const double tsuji = contact::normal::tsuji_damping_coefficient(e);
    EXPECT_NEAR(contact::normal::hertz_restitution(tsuji, /*force_may_pull=*/true), e, 1e-5) << "e " << e;
    EXPECT_GT(contact::normal::hertz_restitution(tsuji), e + 0.005) << "e " << e;
    EXPECT_GT(contact::normal::hertz_damping_coefficient(e), 1.01 * tsuji) << "e " << e;
  }
}

}  // namespace
}  // namespace demcal
