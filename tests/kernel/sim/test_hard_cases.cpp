// Hard cases a calibration campaign will meet: each must either stay stable with bounded
// energy, or end `unstable` with a reason; never NaN and never a crash. Small versions of the bench
// stress suite: stiff particles with the automatic step, a tool at seed 000's top speed through 1 mm
// particles, a 1:5 polydisperse bed, a heavy surcharge, steps below and above the critical one, JKR and
// bonds at the edge of pull-off and breakage, and the energy drift of an elastic box of spheres.
// The full-size versions: `demcal bench --stress` (bench/stress_*.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include "tests/kernel/geometry/geometry_test_shapes.hpp"
#include "kernel/geometry/triangle_grid.hpp"
#include "kernel/scenes/bed.hpp"
#include "kernel/scenes/scene_parts.hpp"
#include "tests/kernel/kernel_test_support.hpp"
#include "kernel/contact/models.hpp"

namespace demcal {
namespace {

using contact::AdhesionChoice;
using contact::ModelChoice;
using contact::NormalChoice;
using contact::RollingChoice;
using contact::TangentialChoice;

constexpr double kG = 9.81;

bool all_finite(const System& s) {
  return s.particles.position.allFinite() && s.particles.velocity.allFinite() && s.particles.angular_velocity.allFinite();
}

// Kinetic plus gravitational potential energy above z = 0 [J]. Contact elastic energy is left out: it is
// small at rest and never negative, so KE + PE may not rise above its start in a dissipative system.
double mechanical_energy(const Simulation& sim) {
  const ParticleStore& P = sim.system().particles;
  double pe = 0.0;
  for (int i = 0; i < P.size(); ++i)
    if (!P.fixed[i]) pe += P.mass[i] * kG * P.position(2, i);
  return sim.kinetic_energy() + pe;
}

// Box of side `side` (floor and four planes) of one material.
System box(const Material& m, const Interaction& in, ModelChoice model, double side) {
  System s = testing::one_material_system(m, in, model, Vec3(0, 0, -kG));
  s.walls.push_back(plane_wall("floor", Vec3::Zero(), Vec3::UnitZ(), 0));
  s.walls.push_back(plane_wall("x_low", Vec3::Zero(), Vec3::UnitX(), 0));
  s.walls.push_back(plane_wall("x_high", Vec3(side, 0, 0), -Vec3::UnitX(), 0));
  s.walls.push_back(plane_wall("y_low", Vec3::Zero(), Vec3::UnitY(), 0));
  s.walls.push_back(plane_wall("y_high", Vec3(0, side, 0), -Vec3::UnitY(), 0));
  return s;
}

// n^3 spheres of radius r on a lattice of pitch 2.2 r starting one radius above the floor.
void add_lattice(System& s, int n, double r, const Vec3& velocity) {
  const double density = s.materials.material(0).density;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        s.particles.add_sphere(Vec3((1.2 + 2.2 * i) * r, (1.2 + 2.2 * j) * r, (1.2 + 2.2 * k) * r), velocity,
                               Vec3::Zero(), r * (1.0 - 0.02 * ((i + j + k) % 3)), density, 0, false);
}

struct EnergyRun {
  RunStatus status;
  bool finite = true;
  double start = 0.0, peak = 0.0, end = 0.0;  // mechanical energy [J]
};

EnergyRun run_watching_energy(System s, std::int64_t steps, int every = 100) {
  Simulation sim(std::move(s));
  EnergyRun out;
  out.start = out.peak = mechanical_energy(sim);
  for (std::int64_t done = 0; done < steps && sim.status().stable; done += every) {
    sim.run(every);
    out.finite = out.finite && all_finite(sim.system());
    const double e = mechanical_energy(sim);
    out.peak = std::max(out.peak, e);
    out.end = e;
  }
  out.status = sim.status();
  return out;
}

TEST(HardCases, StiffSpheresWithTheAutomaticStepStayBounded) {
  // E = 70 GPa (aluminium, quartz): a 3 us step. 64 spheres thrown at the floor at 1 m/s.
  const Material rock{"rock", 2700.0, 70e9, 0.25};
  Interaction in;
  in.set(contact::param::restitution, 0.5);
  in.set(contact::param::friction, 0.5);
  const double r = 0.002;
  System s = box(rock, in, {contact::choice_of<contact::normal::Hertz>(), contact::choice_of<contact::tangential::Mindlin>(), contact::choice_of<contact::adhesion::None>(), contact::choice_of<contact::rolling::None>()}, 10.0 * r);
  add_lattice(s, 4, r, Vec3(0, 0, -1.0));
  testing::set_step(s, 0.2);
  const EnergyRun e = run_watching_energy(std::move(s), 6000);
  ASSERT_TRUE(e.status.stable) << e.status.reason;
  EXPECT_TRUE(e.finite);
  // Dissipative contacts: KE + PE never rises. 1 % covers the elastic energy stored in contacts.
  EXPECT_LE(e.peak, 1.01 * e.start);
  EXPECT_LT(e.end, e.start);
}

TEST(HardCases, LinearStepBelowCriticalIsStableAndWellAboveIsStoppedWithAReason) {
  Interaction in;
  in.set(contact::param::restitution, 0.5);
  in.set(contact::param::friction, 0.5);
  const ModelChoice linear{contact::choice_of<contact::normal::LinearSpringDashpot>(), contact::choice_of<contact::tangential::LinearSpringCoulomb>(), contact::choice_of<contact::adhesion::None>(),
                           contact::choice_of<contact::rolling::None>()};
  const double r = 0.002;
  auto pile = [&](double factor) {
    System s = box(testing::kGlass, in, linear, 10.0 * r);
    add_lattice(s, 4, r, Vec3(0, 0, -0.5));
    testing::set_step(s, factor);
    return s;
  };
  const EnergyRun below = run_watching_energy(pile(0.9), 4000);
  ASSERT_TRUE(below.status.stable) << below.status.reason;
  EXPECT_TRUE(below.finite);
  EXPECT_LE(below.peak, 1.01 * below.start);

  // 1.5 x critical: either outcome is allowed, but only one of the two, and never NaN.
  const EnergyRun above = run_watching_energy(pile(1.5), 4000);
  EXPECT_TRUE(above.finite);
  if (above.status.stable) EXPECT_LE(above.peak, 1.01 * above.start);
  else EXPECT_FALSE(above.status.reason.empty());

  // 3 x critical: omega dt = 3 > 2, past the Verlet stability limit of every contact: must be stopped.
  const EnergyRun far = run_watching_energy(pile(3.0), 4000);
  EXPECT_FALSE(far.status.stable);
  EXPECT_FALSE(far.status.reason.empty());
  EXPECT_TRUE(far.finite);
}

// A settled bed of spheres in a box (seed 000's soil: E = 30 MPa, rho = 2600), poured around any extra
// walls given (a tool standing in the soil).
Bed soil_bed(const std::vector<SizeFraction>& sizes, int count, double side_x, double side_y,
             const std::vector<WallState>& extra_walls = {}) {
  const Material soil{"soil", 2600.0, 30e6, 0.3};
  Interaction in;
  in.set(contact::param::restitution, 0.3);
  in.set(contact::param::friction, 0.5);
  in.set(contact::param::rolling_friction, 0.1);
  System s = testing::one_material_system(
      soil, in, {contact::choice_of<contact::normal::Hertz>(), contact::choice_of<contact::tangential::Mindlin>(), contact::choice_of<contact::adhesion::None>(), contact::choice_of<contact::rolling::ConstantTorque>()},
      Vec3(0, 0, -kG));
  s.walls.push_back(plane_wall("floor", Vec3::Zero(), Vec3::UnitZ(), 0));
  s.walls.push_back(plane_wall("x_low", Vec3::Zero(), Vec3::UnitX(), 0));
  s.walls.push_back(plane_wall("x_high", Vec3(side_x, 0, 0), -Vec3::UnitX(), 0));
  s.walls.push_back(plane_wall("y_low", Vec3::Zero(), Vec3::UnitY(), 0));
  s.walls.push_back(plane_wall("y_high", Vec3(0, side_y, 0), -Vec3::UnitY(), 0));
  for (const WallState& w : extra_walls) s.walls.push_back(w);
  BedSpec spec;
  spec.particles.sizes = sizes;
  spec.particles.r_lo = sizes.front().r_lo;
  spec.particles.r_hi = sizes.front().r_hi;
  for (const SizeFraction& f : sizes) {
    spec.particles.r_lo = std::min(spec.particles.r_lo, f.r_lo);
    spec.particles.r_hi = std::max(spec.particles.r_hi, f.r_hi);
  }
  spec.particles.count = count;
  spec.region.hi = Vec3(side_x, side_y, 1.0);
  spec.cache_dir.clear();
  resolve_bed_time_step("hard.json", TimeStepSpec{}, spec, s);
  return prepare_bed(s, spec);
}

TEST(HardCases, ToolAtTwoAndAHalfMetresPerSecondThroughMillimetreSpheres) {
  // Seed 000's top tool speed through seed 000's 1 mm spheres: the automatic step (20 % of Rayleigh,
  // 5 us) lets the tool move 13 um = 2.5 % of a radius per step, and impacts at 2.5 m/s overlap ~8 %.
  // The tool (a 4 mm cube, bottom 1 mm above the floor) stands in the box while the bed is poured
  // around it, about 3 mm deep, then moves off at 2.5 m/s.
  auto mesh = std::make_shared<geometry::TriangleMesh>(
      geometry::TriangleMesh::from_triangles(geometry::test_shapes::cube_soup(2, Vec3(0.001, 0.004, 0.001), 0.004)));
  Bed bed = soil_bed({{0.0005, 0.0005, 1.0}}, 1400, 0.03, 0.012, {mesh_wall("tool", mesh, 0)});
  ASSERT_TRUE(bed.status.stable) << bed.status.reason;
  bed.system.walls.back().wall.motion.velocity = Vec3(2.5, 0.0, 0.0);
  Simulation sim(std::move(bed.system));
  double draft_sum = 0.0;
  const std::int64_t steps = std::llround(0.02 / 2.5 / sim.system().settings.time_step);  // 20 mm of travel
  for (std::int64_t k = 0; k < steps && sim.step(); ++k) draft_sum -= sim.system().walls.back().force.x();
  ASSERT_TRUE(sim.status().stable) << sim.status().reason;
  EXPECT_TRUE(all_finite(sim.system()));
  EXPECT_GT(draft_sum / double(steps), 0.0);  // the soil resists the tool on average
}

TEST(HardCases, OneToFivePolydisperseBedSettlesWithoutSmallSpheresEscaping) {
  // r = 1 mm and 5 mm, 25 % / 75 % of the mass (about 42 small spheres per large one). The step
  // follows the small spheres; the cell grid and the skin must cope with the large ones.
  const double side = 0.035;
  const Bed bed = soil_bed({{0.001, 0.001, 0.25}, {0.005, 0.005, 0.75}}, 130, side, side);
  ASSERT_TRUE(bed.status.stable) << bed.status.reason;
  EXPECT_TRUE(bed.settled);
  const ParticleStore& P = bed.system.particles;
  EXPECT_TRUE(all_finite(bed.system));
  int large = 0;
  for (int i = 0; i < P.size(); ++i) {
    large += P.radius[i] > 0.003;
    // Inside the box, allowing the wall overlap of a resting sphere (a few % of its radius).
    for (int a = 0; a < 2; ++a) {
      EXPECT_GT(P.position(a, i), 0.9 * P.radius[i]);
      EXPECT_LT(P.position(a, i), side - 0.9 * P.radius[i]);
    }
    EXPECT_GT(P.position(2, i), 0.9 * P.radius[i]);
  }
  EXPECT_GE(large, 2);
}

TEST(HardCases, HeavySurchargeOfSeed002IsCarriedStably) {
  // Seed 002 loads 1250 N over a 0.45 m x 0.143 m strip: 19.4 kPa. Here a lid presses a bed of 4 mm
  // spheres (E = 30 MPa) to that pressure; Hertz overlaps at ~0.3 N per contact are ~6 % of a radius.
  const double p = 1250.0 / (0.45 * 0.143);
  const Material soil{"soil", 2600.0, 30e6, 0.3};
  Interaction in;
  in.set(contact::param::restitution, 0.3);
  in.set(contact::param::friction, 0.5);
  System s = box(soil, in, {contact::choice_of<contact::normal::Hertz>(), contact::choice_of<contact::tangential::Mindlin>(), contact::choice_of<contact::adhesion::None>(), contact::choice_of<contact::rolling::None>()}, 0.04);
  BedSpec spec;
  spec.particles.r_lo = spec.particles.r_hi = 0.002;
  spec.particles.count = 300;
  spec.region.hi = Vec3(0.04, 0.04, 1.0);
  spec.cache_dir.clear();
  spec.compaction.bulk_density = 2600.0;  // unreachable: the lid stops at the pressure
  spec.compaction.max_pressure = p;
  spec.compaction.speed = 0.02;
  resolve_bed_time_step("hard.json", TimeStepSpec{}, spec, s);
  const Bed bed = prepare_bed(s, spec);
  ASSERT_TRUE(bed.status.stable) << bed.status.reason;
  EXPECT_GE(bed.compaction.lid_pressure, p);
  EXPECT_FALSE(bed.compaction.target_reached);
  EXPECT_TRUE(all_finite(bed.system));
}

// Kinetic + gravitational (zero at z = 0) + Hertz elastic energy (2/5 F delta per contact) [J]. Exact
// when nothing is damped.
double total_energy_hertz(const Simulation& sim) {
  const System& s = sim.system();
  double e = mechanical_energy(sim);
  for (int k = 0; k < s.pairs.pairs(); ++k)
    if (s.pairs.touching[k]) e += 0.4 * s.pairs.normal_force[k] * s.pairs.overlap[k];
  for (const WallState& w : s.walls)
    for (size_t c = 0; c < w.candidates.particle.size(); ++c)
      for (int q = 0; q < w.candidates.active[c]; ++q) {
        const size_t slot = c * w.candidates.slots + q;
        e += 0.4 * w.candidates.normal_force[slot] * w.candidates.overlap[slot];
      }
  return e;
}

TEST(HardCases, ElasticBoxKeepsItsTotalEnergyOverFiftyThousandSteps) {
  // 27 spheres in a closed box, restitution 1 (no dashpot) and no friction, thrown about at 0.5 m/s
  // under gravity: nothing dissipates, so kinetic + potential + elastic energy is conserved by the
  // physics. Velocity Verlet has no secular drift on a smooth potential, but the Hertz force switches
  // on between two steps, so each collision (about 15 steps at 0.2 x Rayleigh and 0.5 m/s) misses
  // its pair's energy by a little, with either sign: the total error random-walks (measured: within
  // +-1.7e-3 of E_0 over these 5e4 steps, some thousand collisions). 5e-3 fails on what a bug does:
  // a dashpot left on (e = 1 must give none), a half kick with the wrong force, or energy created at
  // walls or at list rebuilds all grow the error linearly in time, well past it within 5e4 steps.
  const Material soil{"soil", 2600.0, 30e6, 0.3};
  Interaction in;
  in.set(contact::param::restitution, 1.0);
  in.set(contact::param::friction, 0.0);
  const double r = 0.005, side = 0.06;
  System s = box(soil, in, {contact::choice_of<contact::normal::Hertz>(), contact::choice_of<contact::tangential::Mindlin>(), contact::choice_of<contact::adhesion::None>(), contact::choice_of<contact::rolling::None>()}, side);
  s.walls.push_back(plane_wall("ceiling", Vec3(0, 0, side), -Vec3::UnitZ(), 0));
  std::mt19937_64 rng(3);
  std::normal_distribution<double> gauss;
  for (int k = 0; k < 27; ++k) {
    const Vec3 x = Vec3(0.5 + k % 3, 0.5 + (k / 3) % 3, 0.5 + k / 9) * (side / 3.0);
    const Vec3 v = 0.5 * Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    s.particles.add_sphere(x, v, Vec3::Zero(), r, soil.density, 0, false);
  }
  testing::set_step(s, 0.2);
  Simulation sim(std::move(s));
  const double e0 = total_energy_hertz(sim);
  double worst = 0.0;
  for (int block = 0; block < 500 && sim.status().stable; ++block) {
    sim.run(100);
    worst = std::max(worst, std::abs(total_energy_hertz(sim) - e0) / e0);
  }
  ASSERT_TRUE(sim.status().stable) << sim.status().reason;
  EXPECT_TRUE(all_finite(sim.system()));
  EXPECT_LT(worst, 5e-3);
  EXPECT_GT(sim.system().rebuilds, 10);  // the spheres did move about (history carried over rebuilds)
}

// Pairs of a fixed sphere (r = 1 mm) with a free one hanging under it, whose weight at full gravity is
// `ratio` x `edge_force`; gravity ramps from 0 over 20 ms (quasi-static) and holds for 10 ms.
// Returns, per pair, whether the hanging sphere was released (fell away).
std::vector<bool> hanging_pairs_released(ModelChoice model, const Interaction& in, double edge_force,
                                         double initial_gap, const std::vector<double>& ratios) {
  const Material soil{"soil", 2600.0, 30e6, 0.3};
  const double r = 0.001, g = 9.81;
  System s = testing::one_material_system(soil, in, model);
  const double volume = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  for (size_t k = 0; k < ratios.size(); ++k) {
    const Vec3 top(4.0 * r * k, 0, 0);
    s.particles.add_sphere(top, Vec3::Zero(), Vec3::Zero(), r, 2600.0, 0, true);
    s.particles.add_sphere(top - Vec3(0, 0, 2.0 * r + initial_gap), Vec3::Zero(), Vec3::Zero(), r,
                           ratios[k] * edge_force / (g * volume), 0, false);
  }
  testing::set_step(s, 0.2);
  s.settings.watchdog.max_speed = 5.0;
  Simulation sim(std::move(s));
  const double ramp = 0.02;
  while (sim.system().time < ramp + 0.01 && sim.status().stable) {
    sim.system().settings.gravity = Vec3(0, 0, -g * std::min(sim.system().time / ramp, 1.0));
    sim.step();
  }
  EXPECT_TRUE(sim.status().stable) << sim.status().reason;
  EXPECT_TRUE(all_finite(sim.system()));
  std::vector<bool> released;
  for (size_t k = 0; k < ratios.size(); ++k) {
    const int top = sim.index_of(int(2 * k)), hung = sim.index_of(int(2 * k + 1));
    const double drop = sim.system().particles.position(2, top) - 2.0 * r - initial_gap -
                        sim.system().particles.position(2, hung);
    released.push_back(drop > 0.05 * r);
  }
  return released;
}

TEST(HardCases, JkrSphereHoldsJustBelowPullOffAndFallsJustAbove) {
  // Pull-off under force control is 1.5 pi gamma R* (R* = r/2). The spheres start at the unloaded JKR
  // equilibrium delta_0 = a_0^2 / (3 R*), a_0^3 = 9 pi gamma R*^2 / (2 E*).
  Interaction in;
  in.set(contact::param::restitution, 0.5);
  in.set(contact::param::friction, 0.3);
  in.set(contact::param::surface_energy, 0.05);
  const double r_eff = 0.0005, e_star = 30e6 / (2.0 * (1.0 - 0.09));
  const double a_0 = std::cbrt(9.0 * std::numbers::pi * in[contact::param::surface_energy] * r_eff * r_eff / (2.0 * e_star));
  const auto released = hanging_pairs_released(
      {contact::choice_of<contact::normal::Hertz>(), contact::choice_of<contact::tangential::Mindlin>(), contact::choice_of<contact::adhesion::Jkr>(), contact::choice_of<contact::rolling::None>()}, in,
      1.5 * std::numbers::pi * in[contact::param::surface_energy] * r_eff, -a_0 * a_0 / (3.0 * r_eff), {0.9, 0.97, 1.03, 1.1});
  EXPECT_EQ(released, (std::vector<bool>{false, false, true, true}));
}

TEST(HardCases, BondHoldsJustBelowItsStrengthAndBreaksJustAbove) {
  // Pure tension: the bond breaks when W / A exceeds sigma_max, A = pi R_B^2.
  Interaction in;
  in.set(contact::param::restitution, 0.5);
  in.set(contact::param::friction, 0.3);
  in.set(contact::param::bond_radius_ratio, 0.5);
  in.set(contact::param::bond_normal_stiffness, 1.5e10);
  in.set(contact::param::bond_shear_stiffness, 5e9);
  in.set(contact::param::bond_normal_strength, 150.0);
  in.set(contact::param::bond_shear_strength, 1e9);
  in.set(contact::param::bond_gap, 1e-5);
  const double r_b = 0.0005;
  const auto released = hanging_pairs_released(
      {contact::choice_of<contact::normal::Hertz>(), contact::choice_of<contact::tangential::Mindlin>(), contact::choice_of<contact::adhesion::Bonded>(), contact::choice_of<contact::rolling::None>()}, in,
      in[contact::param::bond_normal_strength] * std::numbers::pi * r_b * r_b, 1e-7, {0.9, 0.97, 1.03, 1.1});
  EXPECT_EQ(released, (std::vector<bool>{false, false, true, true}));
}

}  // namespace
}  // namespace demcal
