// 2D parallel bonds (plane strain, unit thickness: A = 2 R_B, I = (2 R_B)^3 / 12): a bonded disc pair
// pulled apart breaks at the tensile strength, a bonded disc cantilever deflects as an Euler-Bernoulli
// beam with the 2D I, and seed 002's bonded HDPE ring under two opposite point loads deflects as a thin
// elastic ring.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "kernel/scenes/custom_scene.hpp"
#include "kernel/scenes/lining_ring.hpp"
#include "tests/kernel/kernel_test_support.hpp"
#include "tests/kernel/pinched_ring.hpp"
#include "kernel/contact/models.hpp"

namespace demcal {
namespace {

const Material kClod{"clod", 2600.0, 3e7, 0.3};
const contact::ModelChoice kLinearBonded = contact::combination<contact::normal::LinearSpringDashpot,
                                                                contact::tangential::LinearSpringCoulomb,
                                                                contact::adhesion::Bonded>();

Interaction bond_interaction() {
  Interaction in = testing::bonded_clod_interaction();
  in.set(contact::param::damping_ratio, 0.5);
  return in;
}

TEST(Bonds2D, DiscPairPulledApartBreaksAtTheTensileStrength) {
  const Interaction in = bond_interaction();
  System s = testing::one_material_system(kClod, in, kLinearBonded);
  s.settings.dimension = 2;
  const double r = 0.005, speed = 2e-3;
  // A free anchor a million times heavier, and a disc moving at its prescribed velocity: a quasi-static,
  // displacement-controlled pull.
  s.particles.add_disc(Vec3(0, 0, 0), Vec3::Zero(), Vec3::Zero(), r, 2600.0, 0, false);
  s.particles.mass[0] *= 1e6;
  s.particles.inv_mass[0] /= 1e6;
  s.particles.inertia[0] *= 1e6;
  s.particles.inv_inertia[0] /= 1e6;
  s.particles.add_disc(Vec3(2 * r, 0, 0), Vec3(speed, 0, 0), Vec3::Zero(), r, 2600.0, 0, true);
  testing::set_step(s, 0.1);
  Simulation sim(std::move(s));
  sim.keep_pair_forces(true);  // read after each step
  auto& sys = sim.system();
  const double area = 2.0 * 0.5 * r;  // 2 R_B x 1 m
  double peak_tension = 0.0;
  for (int k = 0; k < 400000 && sys.broken_bonds == 0; ++k) {
    ASSERT_TRUE(sim.step()) << sim.status().reason;
    if (sys.broken_bonds == 0) peak_tension = std::max(peak_tension, -sys.pairs.normal_force[0] / area);
  }
  ASSERT_EQ(sys.broken_bonds, 1);
  // The last intact step's stress is within one step's increment (S_n v dt, 0.2 % here) of the strength.
  EXPECT_NEAR(peak_tension / in[contact::param::bond_normal_strength], 1.0, 0.01);
  for (int k = 0; k < 1000; ++k) sim.step();
  EXPECT_EQ(sys.broken_bonds, 1);  // broken for good
}

TEST(Bonds2D, DiscCantileverDeflectsLikeEulerBernoulliWithThe2DSecondMoment) {
  // Ten touching discs along x, the first fixed (the clamp), bent by their own weight (gravity -y). Point
  // loads P = m g at x_k = 2 r k: tip deflection sum P x_k^2 (3 L - x_k) / (6 E I), with the chain's
  // bending stiffness E I = S_n (2 R_B)^3 / 12 x 2 r. Bonds are undamped: the tip oscillates about the
  // static deflection and its mean over many periods is compared (10 %: the mean of a few hundred
  // periods of the undamped modes, and the discrete chain, differ from the continuous beam by a few %).
  Interaction in = bond_interaction();
  in.set(contact::param::bond_normal_strength, 1e12);
  in.set(contact::param::bond_normal_stiffness, 2e11);
  in.set(contact::param::bond_shear_stiffness, 2e11);
  System s = testing::one_material_system(kClod, in, kLinearBonded, Vec3(0, -9.81, 0));
  s.settings.dimension = 2;
  const double r = 0.005;
  const int n = 10;
  for (int k = 0; k < n; ++k) s.particles.add_disc(Vec3(2 * r * k, 0, 0), Vec3::Zero(), Vec3::Zero(), r, 2600.0, 0, k == 0);
  testing::set_step(s, 0.1);
  const double m = s.particles.mass[1];
  Simulation sim(std::move(s));
  const double r_b = 0.5 * r;
  const double ei = in[contact::param::bond_normal_stiffness] * std::pow(2 * r_b, 3) / 12.0 * 2 * r;
  const double length = 2 * r * (n - 1);
  double expected = 0.0;
  for (int k = 1; k < n; ++k) {
    const double x = 2 * r * k;
    expected += m * 9.81 * x * x * (3 * length - x) / (6 * ei);
  }
  ASSERT_LT(expected, 0.1 * r);  // small deflection: linear beam theory applies
  double sum = 0.0;
  int samples = 0;
  const int steps = 200000;
  for (int k = 0; k < steps; ++k) {
    ASSERT_TRUE(sim.step()) << sim.status().reason;
    if (k > steps / 10) {
      sum += -sim.system().particles.position(1, sim.index_of(n - 1));
      ++samples;
    }
  }
  EXPECT_EQ(sim.system().broken_bonds, 0);
  EXPECT_NEAR(sum / samples / expected, 1.0, 0.10) << "expected tip deflection " << expected << " m";
}

TEST(Bonds2D, BondedRingUnderOppositePointLoadsDeflectsAsAThinElasticRing) {
  // Seed 002's HDPE lining as bonded discs of ~6 mm (pinched_ring.hpp). Thin-ring theory (Roark, ring
  // under two opposite point loads): the loaded diameter shortens by 0.1488 F R^3 / EI and the
  // perpendicular one lengthens by 0.1366 F R^3 / EI. Tolerance 10 % (what a calibration of a lining needs): the 48-segment
  // polygon, the hoop and shear compliance of the bonds and the residual oscillation each account for ~1 %.
  double scale = 0.0;  // F R^3 / EI [m]
  const Vec3 change = testing::pinched_ring(1, scale);
  const double dv = change.x(), dh = change.y();
  std::printf("ring: loaded diameter %.4f, perpendicular %.4f of thin-ring theory\n", -dv / (0.1488 * scale),
              dh / (0.1366 * scale));
  EXPECT_NEAR(-dv / (0.1488 * scale), 1.0, 0.10) << "loaded diameter change " << dv << " m";
  EXPECT_NEAR(dh / (0.1366 * scale), 1.0, 0.10) << "perpendicular diameter change " << dh << " m";
}

// The full-size lining scene's ring (studies/scenes/lining_seed002_full.json: discs of at most 2 mm,
// 144 of them) is an equivalent of the 0.75 mm HDPE wall: its bending stiffness EI (the pinched ring
// against thin-ring theory) and its hoop stiffness EA (uniform pressure) within 2 % of the wall's.
TEST(Bonds2D, FullSceneRingHasTheWallsBendingStiffness) {
  double scale = 0.0;  // F R^3 / EI [m]
  const Vec3 change = testing::pinched_ring(1, scale, 0.002);
  std::printf("2 mm ring: loaded diameter %.4f, perpendicular %.4f of thin-ring theory\n", -change.x() / (0.1488 * scale),
              change.y() / (0.1366 * scale));
  EXPECT_NEAR(-change.x() / (0.1488 * scale), 1.0, 0.02) << "loaded diameter change " << change.x() << " m";
  EXPECT_NEAR(change.y() / (0.1366 * scale), 1.0, 0.02) << "perpendicular diameter change " << change.y() << " m";
}

// Uniform external pressure p on a thin ring: the hoop force p R shortens the wall by p R / (E t), so
// the mean radius falls by p R^2 / (E t); bending takes no part. The 144-segment polygon adds
// (pi/N) / sin(pi/N) - 1 = 8e-5. The pressure ramps over five periods of the breathing mode
// (2 pi R sqrt(rho / E)) and is held for twelve; the undamped bonds' oscillation is averaged out.
TEST(Bonds2D, FullSceneRingUnderUniformPressureHasTheWallsHoopStiffness) {
  RingSpec spec;
  spec.disc_diameter = 0.002;
  spec.density_scale = 1.0;
  const RingLayout ring = ring_layout(spec);
  Interaction in;
  in.set(contact::param::damping_ratio, 0.5);
  in.set(contact::param::friction, 0.3);
  in.set(contact::param::tangential_stiffness_ratio, 0.45);
  const Material hdpe{"hdpe", ring.disc_density, spec.young, 0.45};
  System s = testing::one_material_system(hdpe, ring_bond_interaction(ring, in, 0.0), testing::kRingModel);
  s.settings.dimension = 2;
  const std::vector<int> ids = add_ring(s, spec, ring, 0, false);
  testing::set_step(s, 0.5);
  const double p = 1e4, R = ring.mean_radius, t = spec.wall_thickness;  // [Pa], [m], [m]
  const double expected = p * R * R / (spec.young * t);                 // [m]
  const double force = p * R * 2.0 * std::numbers::pi / ring.discs;     // per disc [N/m]
  const double period = 2.0 * std::numbers::pi * R * std::sqrt(spec.density / spec.young);
  Simulation sim(std::move(s));
  const double dt = sim.system().settings.time_step;
  const auto ramp = std::int64_t(5 * period / dt), hold = std::int64_t(12 * period / dt);
  auto& P = sim.system().particles;
  double shrink = 0.0;
  for (std::int64_t k = 0; k < ramp + hold; ++k) {
    ASSERT_TRUE(sim.step()) << sim.status().reason;
    const double f = force * std::min(1.0, double(k) / double(ramp));
    double mean = 0.0;
    for (int id : ids) {
      const int i = sim.index_of(id);
      const Vec3 out = P.position.col(i).normalized();
      P.velocity.col(i) -= (f * dt * P.inv_mass[i]) * out;
      mean += P.position.col(i).norm();
    }
    if (k >= ramp) shrink += R - mean / double(ids.size());
  }
  EXPECT_EQ(sim.system().broken_bonds, 0);
  std::printf("2 mm ring under pressure: radius change %.4f of p R^2 / (E t)\n", shrink / double(hold) / expected);
  EXPECT_NEAR(shrink / double(hold) / expected, 1.0, 0.02) << "expected " << expected << " m";
}

TEST(Bonds2D, BondedIsAccepted2DAndAZeroRadiusRatioNeverBonds) {
  nlohmann::json scene = {
      {"test", "custom"}, {"duration", 0.001}, {"dimension", 2}, {"gravity", {0, 0, 0}},
      {"materials", {{"clod", {{"density", 2600}, {"young", 3e7}, {"poisson", 0.3}}}}},
      {"interactions", nlohmann::json::array({{{"between", {"clod", "clod"}}, {"bond_radius_ratio", 0}}})},
      {"model", {{"normal", "linear_spring_dashpot"}, {"tangential", "linear_spring_coulomb"}, {"adhesion", "bonded"}}},
      {"particles", nlohmann::json::array({{{"radius", 0.001}, {"position", {0, 0, 0}}},
                                           {{"radius", 0.001}, {"position", {0.002, 0, 0}}, {"velocity", {0.01, 0, 0}}}})}};
  CustomScene cs = read_custom_scene(scene, "bonds2d.json");
  Simulation sim(std::move(cs.system));
  sim.run(200);
  // Touching at the formation time, but never bonded: the pair separates freely and no bond breaks.
  EXPECT_EQ(sim.system().broken_bonds, 0);
  const auto& P = sim.system().particles;
  EXPECT_GT((P.position.col(0) - P.position.col(1)).norm(), 0.002);
}

}  // namespace
}  // namespace demcal
