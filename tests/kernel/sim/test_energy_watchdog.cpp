// The watchdog's energy balance (kernel/sim/energy_balance.hpp): a run whose integration creates
// energy is stopped with the reason, a run that conserves or dissipates it is not, and the work that
// walls and moving fixed particles put in is counted, so a pushed system is not mistaken for one
// that creates energy.
#include <gtest/gtest.h>

#include <cmath>

#include "bench/hard_cases/hard_cases.hpp"
#include "tests/kernel/kernel_test_support.hpp"

namespace demcal {
namespace {

using hard_cases::Size;


TEST(EnergyWatchdog, StopsAnElasticBoxWhoseStepIsTooLong) {
  // The elastic box (27 spheres, e = 1, no friction) at 0.8 x Rayleigh: each collision lasts a few
  // steps and misses its energy by much, on average as a gain: with the energy test off the box gains
  // 56 % of its energy over 2e4 steps while no sphere is fast or deeply overlapped. The test stops it
  // after about 4600 steps, at 5 % (of the total, 10 % of the kinetic + elastic energy).
  System s = hard_cases::elastic_box(Size::test, 0.8);
  Simulation sim(std::move(s));
  const std::int64_t taken = sim.run(20000);
  ASSERT_FALSE(sim.status().stable) << "ran " << taken << " steps";
  EXPECT_EQ(sim.status().reason.rfind("energy created: at step ", 0), 0u) << sim.status().reason;
  EXPECT_NE(sim.status().reason.find("watchdog.max_energy_gain"), std::string::npos);
  const EnergyFigures& f = sim.energy_balance().figures();
  EXPECT_GT(f.created(), 0.1 * f.scale);
  // The same run with the test off goes on: the speed and overlap limits alone do not see it.
  System off = hard_cases::elastic_box(Size::test, 0.8);
  off.settings.watchdog.max_energy_gain = 0.0;
  Simulation unwatched(std::move(off));
  EXPECT_EQ(unwatched.run(taken + 1), taken + 1) << unwatched.status().reason;
}

TEST(EnergyWatchdog, LeavesAnElasticBoxAtTheUsualStepAlone) {
  // 0.2 x Rayleigh: the energy error random-walks by ~1e-3 of the energy (test_hard_cases.cpp).
  Simulation sim(hard_cases::elastic_box(Size::test, 0.2));
  EXPECT_EQ(sim.run(20000), 20000) << sim.status().reason;
  const EnergyFigures& f = sim.energy_balance().figures();
  EXPECT_LT(f.created(), 0.02 * f.scale);
}

// A frictionless, perfectly elastic glass sphere at rest, hit along x by something moving at V = 0.1
// m/s that cannot be pushed back (a plane wall, or a fixed sphere moving at its held velocity), no
// gravity. It leaves at 2V: the work put in is 1/2 m (2V)^2, and the balance counts it.
struct Pushed {
  double work_in;   // counted by the balance [J]
  double kinetic;   // of the free sphere at the end [J]
  double expected;  // 2 m V^2 [J]
  EnergyFigures figures;
};

Pushed push_a_sphere(bool by_wall) {
  Interaction in;
  in.set(contact::param::friction, 0.0);
  in.set(contact::param::restitution, 1.0);
  System s = testing::one_material_system(testing::kGlass, in, {});
  const double V = 0.1, r = 0.005;
  if (by_wall) {
    testing::add_plane(s, Vec3::Zero(), Vec3::UnitX(), "pusher");
    s.walls[0].wall.motion.velocity = Vec3(V, 0, 0);
  } else {
    s.particles.add_sphere(Vec3(-r, 0, 0), Vec3(V, 0, 0), Vec3::Zero(), r, 2500.0, 0, true);
  }
  s.particles.add_sphere(Vec3(r + 1e-5, 0, 0), Vec3::Zero(), Vec3::Zero(), r, 2500.0, 0, false);
  testing::set_step(s, 0.2);
  Simulation sim(std::move(s));
  // 0.2 ms to meet, well under 0.1 ms in contact: 1 ms leaves it flying free.
  const std::int64_t steps = 50 * std::llround(1e-3 / sim.system().settings.time_step / 50);
  EXPECT_EQ(sim.run(steps), steps) << sim.status().reason;
  const ParticleStore& P = sim.system().particles;
  const int free = P.fixed[0] ? 1 : 0;
  Pushed out;
  out.figures = sim.energy_balance().figures();
  out.work_in = out.figures.work_in;
  out.kinetic = 0.5 * P.mass[free] * P.velocity.col(free).squaredNorm();
  out.expected = 2.0 * P.mass[free] * V * V;
  if (by_wall) {
    EXPECT_EQ(sim.system().walls[0].work, out.work_in);
  }
  return out;
}

TEST(EnergyWatchdog, CountsTheWorkOfAMovingWallAndOfAMovingFixedParticle) {
  for (const bool by_wall : {true, false}) {
    const Pushed p = push_a_sphere(by_wall);
    SCOPED_TRACE(by_wall ? "wall" : "fixed particle");
    // Velocity Verlet misses a collision's energy by ~(dt / t_c)^2 of it, and the trapezoid rule the
    // work by as much: 1e-3 of the closed form.
    EXPECT_NEAR(p.kinetic, p.expected, 1e-3 * p.expected);
    EXPECT_NEAR(p.work_in, p.kinetic, 1e-3 * p.expected);
    // All of the sphere's energy came from outside: the balance did not move.
    EXPECT_LT(std::abs(p.figures.created()), 1e-3 * p.expected);
  }
}

TEST(EnergyWatchdog, LeavesAPistonCompressingSpheresAlone) {
  // A lid coming down at 0.2 m/s onto a 3 x 3 x 3 lattice of soil spheres (r = 5 mm, pitch 2.1 r) in a
  // box, under gravity. The lattice drops into columns whose tops are at 30 mm; the lid, from 36 mm,
  // presses them 0.3 mm in the last steps. Nearly all the kinetic and elastic energy the spheres ever
  // have is the lid's work: without it in the balance the run would be stopped.
  System s = hard_cases::one_material(Material{"soil", 2600.0, 30e6, 0.3}, Interaction{},
                                      contact::combination<contact::normal::Hertz, contact::tangential::Mindlin,
                                                           contact::adhesion::None, contact::rolling::None>(),
                                      Vec3(0, 0, -9.81));
  const double r = 0.005, side = 0.033;
  hard_cases::add_box_walls(s, side, side);
  hard_cases::add_lattice(s, 3, 3, 3, 2.1 * r, r, Vec3(1.2 * r, 1.2 * r, 1.2 * r), Vec3::Zero(), 2600.0);
  testing::add_plane(s, Vec3(0, 0, 0.036), -Vec3::UnitZ(), "lid");
  s.walls.back().wall.motion.velocity = Vec3(0, 0, -0.2);
  testing::set_step(s, 0.2);
  Simulation sim(std::move(s));
  const std::int64_t steps = std::llround(0.0063 / 0.2 / sim.system().settings.time_step);
  EXPECT_EQ(sim.run(steps), steps) << sim.status().reason;
  const EnergyFigures& f = sim.energy_balance().figures();
  EXPECT_GT(sim.system().walls.back().work, 0.5 * f.scale);
  EXPECT_LT(f.created(), 0.1 * f.scale);
}

}  // namespace
}  // namespace demcal
