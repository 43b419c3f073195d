// The thread governor: results do not depend on the team it picks, and it picks the faster team from
// the step times it is given (synthetic times here: tests never time the machine).
#include <gtest/gtest.h>

#include <omp.h>

#include "bench/hard_cases/systems.hpp"
#include "kernel/common/parallel.hpp"
#include "kernel/sim/simulation.hpp"
#include "kernel/sim/thread_governor.hpp"

namespace demcal {
namespace {

// Two layers of 48 x 48 soil spheres falling onto a floor in a box, jostled by a lattice-varying
// radius: both the pair loop (4608 spheres) and the floor's candidates (the lower layer, 2304) are
// big enough to be split into two parts.
System two_layers() {
  System s = hard_cases::soil_system();
  const double r = 0.005, pitch = 2.05 * r, side = 48 * pitch;
  hard_cases::add_box_walls(s, side, side);
  hard_cases::add_lattice(s, 48, 48, 2, pitch, r, Vec3(pitch / 2, pitch / 2, 1.02 * r), Vec3(0.0, 0.0, -0.3), 2600.0, 0.1);
  s.settings.govern_threads = false;
  hard_cases::set_step_factor(s, 0.2);
  return s;
}

// Runs `steps` steps with `configured` threads (so as many parts), of which `team` run the loops.
System run_with_team(int team, int steps, int configured = 2) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(configured);
  Simulation sim(two_layers());
  governed_team_limit = team < configured ? team : 0;
  EXPECT_EQ(sim.run(steps), steps) << sim.status().reason;
  governed_team_limit = 0;
  omp_set_num_threads(saved);
  return sim.system();
}

TEST(ThreadGovernor, TheTeamDoesNotChangeASingleBit) {
  ASSERT_GT(partitions_for(4608), 0);
  const System one = run_with_team(1, 100), two = run_with_team(2, 100);
  ASSERT_EQ(one.particles.size(), two.particles.size());
  // The sphere order, positions, spins, forces and the floor's load, bit for bit.
  EXPECT_EQ(one.particles.id, two.particles.id);
  EXPECT_TRUE((one.particles.position.array() == two.particles.position.array()).all());
  EXPECT_TRUE((one.particles.angular_velocity.array() == two.particles.angular_velocity.array()).all());
  EXPECT_TRUE((one.particles.force.array() == two.particles.force.array()).all());
  ASSERT_EQ(one.walls.size(), two.walls.size());
  EXPECT_TRUE(one.walls[0].force == two.walls[0].force);
  // The run did something: the layers hit the floor.
  EXPECT_GT(one.walls[0].force.norm(), 0.0);
}

TEST(ThreadGovernor, FourPartsGiveTheSameBitsOnOneTwoOrFourThreads) {
  // Four parts (4608 spheres, 2304 floor candidates: both split four ways) run by teams of 1, 2
  // and 4: part p goes to thread p % team, so each team size orders the work differently.
  const System one = run_with_team(1, 60, 4), two = run_with_team(2, 60, 4), four = run_with_team(4, 60, 4);
  for (const System* other : {&two, &four}) {
    EXPECT_TRUE((one.particles.position.array() == other->particles.position.array()).all());
    EXPECT_TRUE((one.particles.force.array() == other->particles.force.array()).all());
    EXPECT_TRUE(one.walls[0].force == other->walls[0].force);
  }
}

// Sums (the energy balance's kinetic, potential and elastic energy) keep their parts when the
// governor lets one thread run them, so their bits depend on the configured threads only.
TEST(ThreadGovernor, ASumKeepsItsBitsWhateverTheTeam) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(2);
  const int n = 5000;
  auto term = [](int i) { return 1.0 / (i + 1.0) + 1e8 * (i % 7 == 0); };  // rounding depends on the order
  const std::vector<int> cuts{0, 1700, n};
  double whole[2], cut[2];
  for (int team : {1, 2}) {
    governed_team_limit = team < 2 ? team : 0;
    whole[team - 1] = parallel_sum(n, 0.0, term);
    cut[team - 1] = parallel_sum(n, 0.0, term, &cuts);
  }
  governed_team_limit = 0;
  omp_set_num_threads(saved);
  EXPECT_EQ(whole[0], whole[1]);
  EXPECT_EQ(cut[0], cut[1]);
  // The order matters for these terms: one range, or other parts, give other bits.
  double serial = 0.0;
  for (int i = 0; i < n; ++i) serial += term(i);
  EXPECT_NE(serial, whole[0]);
  EXPECT_NE(cut[0], whole[0]);
}

// Steps of 1 ms with the whole team and `one_thread` ms with one, for `windows` of the governor's
// windows; returns the share of steps it ran on one thread.
double share_on_one_thread(ThreadGovernor& g, double one_thread_ms, int windows) {
  const int per_window = int(ThreadGovernor::kWindowSeconds / 1e-3) + 1;
  double on_one = 0.0, all = 0.0;
  for (int k = 0; k < windows * per_window; ++k) {
    const bool one = g.team() == 1;
    g.after_step(one ? one_thread_ms * 1e-3 : 1e-3, true);
    on_one += one;
    all += 1;
  }
  return on_one / all;
}

TEST(ThreadGovernor, MovesToOneThreadWhenThatIsFasterAndBackWhenItIsNot) {
  ThreadGovernor g(2, true);  // on two threads, or on one where an earlier run left that choice
  // Another process holds a core: one thread is twice as fast. After the first probe the run stays
  // there, apart from probes of two threads that back off to one window in 64.
  EXPECT_GT(share_on_one_thread(g, 0.5, 400), 0.95);
  EXPECT_EQ(g.team(), 1);
  // The other process ended: two threads are 1.6 times as fast again.
  EXPECT_LT(share_on_one_thread(g, 1.6, 400), 0.1);
  EXPECT_EQ(g.team(), 2);
  // A loop too small to split is left alone.
  ThreadGovernor small(2, true);
  for (int k = 0; k < 10000; ++k) small.after_step(1e-3, false);
  EXPECT_EQ(small.switches(), 0);
  // Remembered on this thread for the next simulation; a disabled governor keeps the whole team.
  EXPECT_EQ(ThreadGovernor(2, true).team(), g.team());
  EXPECT_EQ(ThreadGovernor(2, false).team(), 2);
  EXPECT_EQ(governed_team_limit, 0);
}

// 900 spheres resting on a floor: too few to split the particle loops, but the floor's 900
// candidates are split in two. Such a step must still reach the governor, or two of these runs side
// by side (two tests, two studies) spin at the wall loop's barriers, 5-14 times slower than on one
// thread each (measured on the repose test's 1588 spheres).
TEST(ThreadGovernor, AStepThatSplitsOnlyItsWallLoopIsTimed) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(2);
  System s = hard_cases::soil_system();
  const double r = 0.005, pitch = 2.05 * r, side = 30 * pitch;
  hard_cases::add_box_walls(s, side, side);
  hard_cases::add_lattice(s, 30, 30, 1, pitch, r, Vec3(pitch / 2, pitch / 2, 1.02 * r), Vec3(0.0, 0.0, -0.3), 2600.0, 0.1);
  hard_cases::set_step_factor(s, 0.2);
  Simulation sim(std::move(s));
  ASSERT_EQ(partitions_for(sim.system().particles.size()), 1);
  ASSERT_TRUE(sim.step()) << sim.status().reason;
  EXPECT_TRUE(split_a_loop);
  omp_set_num_threads(1);
  Simulation alone(sim.system());
  ASSERT_TRUE(alone.step()) << alone.status().reason;
  EXPECT_FALSE(split_a_loop);  // one configured thread: nothing to govern
  omp_set_num_threads(saved);
  governed_team_limit = 0;
}

TEST(ThreadGovernor, NearlyEqualTeamsDoNotFlipBackAndForth) {
  // Two threads 3 % faster than one: under the 5 % needed to switch, so it stays on two and probes
  // ever more rarely.
  ThreadGovernor g(2, true);
  EXPECT_LT(share_on_one_thread(g, 1.03, 800), 0.05);
  EXPECT_EQ(g.switches(), 0);
  governed_team_limit = 0;
}

}  // namespace
}  // namespace demcal
