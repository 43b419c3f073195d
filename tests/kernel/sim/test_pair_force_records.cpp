// Each pair's normal force and overlap are stored in the pair list only on the steps that read them
// (System::record_pair_forces): leaving them out elsewhere changes no motion, the energy balance
// still sees them on its steps, and the overlap watchdog names the deepest pair with its force either
// way.
#include <gtest/gtest.h>

#include <string>

#include "bench/hard_cases/hard_cases.hpp"
#include "kernel/common/format.hpp"
#include "tests/kernel/kernel_test_support.hpp"

namespace demcal {
namespace {

bool same_bits(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  return a.cols() == b.cols() && (a.array() == b.array()).all();
}

TEST(PairForceRecords, LeavingThemOutChangesNeitherTheMotionNorTheEnergyBalance) {
  // The elastic box at 0.8 x Rayleigh, which the energy balance stops after a few thousand steps
  // (test_energy_watchdog.cpp): the balance reads the pairs' forces on its own steps only.
  Simulation every(hard_cases::elastic_box(hard_cases::Size::test, 0.8));
  every.keep_pair_forces(true);
  Simulation some(hard_cases::elastic_box(hard_cases::Size::test, 0.8));
  // A step that is no energy check (those come every 50 steps by default), with spheres touching:
  // there the pairs' forces are left as they were at the last check.
  bool found_stale = false;
  for (int step = 1; step < 5000 && !found_stale; ++step) {
    ASSERT_TRUE(every.step() && some.step()) << every.status().reason;
    if (step % 50 == 0) continue;
    const PairList &L_every = every.system().pairs, &L_some = some.system().pairs;
    for (int k = 0; k < L_every.pairs(); ++k)
      found_stale = found_stale || (L_every.touching[k] && L_every.normal_force[k] != L_some.normal_force[k]);
  }
  EXPECT_TRUE(found_stale) << "every step recorded the pairs' forces";

  const std::int64_t taken = every.run(20000);
  EXPECT_EQ(some.run(20000), taken);
  ASSERT_FALSE(every.status().stable);
  EXPECT_EQ(some.status().reason, every.status().reason);
  EXPECT_TRUE(same_bits(some.system().particles.position, every.system().particles.position));
  EXPECT_TRUE(same_bits(some.system().particles.velocity, every.system().particles.velocity));
  EXPECT_TRUE(same_bits(some.system().particles.angular_velocity, every.system().particles.angular_velocity));
}

// Two glass spheres of 5 mm flying at each other at 300 m/s each, which drives them past the 25 %
// overlap limit a few steps after they touch. No energy balance, so no step records the pair's force
// after the first.
Simulation head_on(bool keep_pair_forces) {
  const double r = 0.005;
  System s = testing::glass_pair(Vec3(0.0, 0.0, 0.0), Vec3(2.0 * r + 0.002, 0.0, 0.0), r);
  s.particles.velocity.col(0) = Vec3(300.0, 0.0, 0.0);
  s.particles.velocity.col(1) = Vec3(-300.0, 0.0, 0.0);
  s.settings.watchdog.max_speed = 1000.0;
  s.settings.watchdog.max_energy_gain = 0.0;
  testing::set_step(s, 0.2);
  Simulation sim(std::move(s));
  sim.keep_pair_forces(keep_pair_forces);
  return sim;
}

TEST(PairForceRecords, TheOverlapWatchdogNamesTheDeepestPairAndItsForceEitherWay) {
  Simulation every = head_on(true), some = head_on(false);
  const std::int64_t taken = every.run(1000);
  ASSERT_FALSE(every.status().stable);
  ASSERT_GT(taken, 2) << "the pair should fly a few steps before it touches";
  EXPECT_EQ(some.run(1000), taken);
  EXPECT_EQ(some.status().reason, every.status().reason);
  // The force and the overlap the message gives are those of the step that tripped it.
  const PairList& L = every.system().pairs;
  ASSERT_EQ(L.pairs(), 1);
  ASSERT_TRUE(L.touching[0]);
  const std::string& why = some.status().reason;
  const std::string force = "normal force " + format_g(L.normal_force[0]) + " N";
  const std::string overlap = "overlap by " + format_g(100.0 * L.overlap[0] / 0.005) + " %";
  EXPECT_NE(why.find("excessive overlap: particles 0 and 1"), std::string::npos) << why;
  EXPECT_NE(why.find(force), std::string::npos) << why << " (expected " << force << ")";
  EXPECT_NE(why.find(overlap), std::string::npos) << why << " (expected " << overlap << ")";
}

}  // namespace
}  // namespace demcal
