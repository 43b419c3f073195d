// Parallel bonds: a bonded pair pulled apart breaks when the tensile stress reaches the strength, and a
// bonded-particle cantilever under its own weight deflects as an Euler-Bernoulli beam.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/kernel/kernel_test_support.hpp"
#include "kernel/contact/models.hpp"

namespace demcal {
namespace {

constexpr double kPi = std::numbers::pi;
const Material kClod{"clod", 2600.0, 3e7, 0.3};

Interaction bond_interaction() {
  Interaction in = testing::bonded_clod_interaction();
  in.set(contact::param::restitution, 0.5);
  return in;
}

TEST(Bonds, PairPulledApartBreaksAtTheTensileStrength) {
  const Interaction in = bond_interaction();
  System s = testing::one_material_system(kClod, in, contact::combination<contact::normal::Hertz,
                                                                          contact::tangential::Mindlin,
                                                                          contact::adhesion::Bonded>());
  const double r = 0.005, speed = 2e-3;
  // The anchor is free but a million times heavier; the other sphere is fixed, i.e. moves at its
  // prescribed velocity: a quasi-static, displacement-controlled pull.
  s.particles.add_sphere(Vec3(0, 0, 0), Vec3::Zero(), Vec3::Zero(), r, 2600.0, 0, false);
  s.particles.mass[0] *= 1e6;
  s.particles.inv_mass[0] /= 1e6;
  s.particles.inertia[0] *= 1e6;
  s.particles.inv_inertia[0] /= 1e6;
  s.particles.add_sphere(Vec3(2 * r, 0, 0), Vec3(speed, 0, 0), Vec3::Zero(), r, 2600.0, 0, true);
  testing::set_step(s, 0.1);
  Simulation sim(std::move(s));
  sim.keep_pair_forces(true);  // read after each step
  auto& sys = sim.system();
  const double area = kPi * std::pow(0.5 * r, 2);
  double peak_tension = 0.0;
  for (int k = 0; k < 400000 && sys.broken_bonds == 0; ++k) {
    ASSERT_TRUE(sim.step()) << sim.status().reason;
    if (sys.broken_bonds == 0) peak_tension = std::max(peak_tension, -sys.pairs.normal_force[0] / area);
  }
  ASSERT_EQ(sys.broken_bonds, 1);
  // The last intact step's stress is within one step's increment (S_n v dt) of the strength.
  EXPECT_NEAR(peak_tension / in[contact::param::bond_normal_strength], 1.0, 0.01);
  for (int k = 0; k < 1000; ++k) sim.step();
  EXPECT_EQ(sys.broken_bonds, 1);  // broken for good, no re-forming
  EXPECT_EQ(sys.pairs.normal_force[0], 0.0);
}

TEST(Bonds, CantileverDeflectsLikeEulerBernoulli) {
  // Ten touching spheres along x, the first fixed (the clamp), bent by their own weight. Point loads
  // P = m g at x_k = 2 r k: tip deflection sum P x_k^2 (3 L - x_k) / (6 E I), with the chain's bending
  // stiffness E I = S_n (J/2) x 2 r. No damping in the bonds: the tip oscillates about the static
  // deflection, so its mean over many periods is compared (10 %).
  Interaction in = bond_interaction();
  in.set(contact::param::bond_normal_strength, 1e12);
  in.set(contact::param::bond_normal_stiffness, 2e11);  // stiff enough that the tip deflects ~4 % of a radius: small loads
  in.set(contact::param::bond_shear_stiffness, 2e11);
  System s = testing::one_material_system(kClod, in, contact::combination<contact::normal::Hertz,
                                                                          contact::tangential::Mindlin,
                                                                          contact::adhesion::Bonded>(),
                                          Vec3(0, 0, -9.81));
  const double r = 0.005;
  const int n = 10;
  for (int k = 0; k < n; ++k) s.particles.add_sphere(Vec3(2 * r * k, 0, 0), Vec3::Zero(), Vec3::Zero(), r, 2600.0, 0, k == 0);
  testing::set_step(s, 0.1);
  const double m = s.particles.mass[1];
  Simulation sim(std::move(s));
  const double r_b = 0.5 * r, polar = 0.5 * kPi * std::pow(r_b, 4);
  const double ei = in[contact::param::bond_normal_stiffness] * 0.5 * polar * 2 * r;
  const double length = 2 * r * (n - 1);
  double expected = 0.0;
  for (int k = 1; k < n; ++k) {
    const double x = 2 * r * k;
    expected += m * 9.81 * x * x * (3 * length - x) / (6 * ei);
  }
  const int tip = sim.index_of(n - 1);
  double sum = 0.0;
  int samples = 0;
  const int steps = 200000;
  for (int k = 0; k < steps; ++k) {
    ASSERT_TRUE(sim.step()) << sim.status().reason;
    if (k > steps / 10) {
      sum += -sim.system().particles.position(2, tip);
      ++samples;
    }
  }
  EXPECT_EQ(sim.system().broken_bonds, 0);
  EXPECT_NEAR(sum / samples / expected, 1.0, 0.10) << "expected tip deflection " << expected << " m";
}

}  // namespace
}  // namespace demcal
