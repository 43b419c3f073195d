// Hard cases a calibration campaign will meet: each must either stay stable with bounded
// energy, or end `unstable` with a reason; never NaN and never a crash. The cases are the hard-case
// library's (bench/hard_cases/hard_cases.hpp) at test size: stiff particles with the automatic step, a
// tool at seed 000's top speed through 1 mm particles, a 1:5 polydisperse bed, a heavy surcharge, steps
// below and above the critical one, JKR and bonds at the edge of pull-off and breakage, and the energy
// drift of an elastic box of spheres. The same builders at full size: `demcal bench --stress`
// (bench/stress_*.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "bench/hard_cases/energy.hpp"
#include "bench/hard_cases/hard_cases.hpp"

namespace demcal {
namespace {

using hard_cases::Size;

struct EnergyRun {
  RunStatus status;
  bool finite = true;
  hard_cases::EnergyTrack energy;  // kinetic + gravitational (mechanical_energy) [J]
};

// Runs the case for its steps, sampling KE + PE: contact elastic energy is left out (small at rest and
// never negative), so in a dissipative system KE + PE may not rise above its start.
EnergyRun run_watching_energy(hard_cases::TimedCase c) {
  Simulation sim(std::move(c.system));
  EnergyRun out;
  hard_cases::run_tracking_energy(sim, c.steps, c.sample_every, out.energy, out.finite, hard_cases::mechanical_energy);
  out.status = sim.status();
  return out;
}

TEST(HardCases, StiffSpheresWithTheAutomaticStepStayBounded) {
  // E = 70 GPa (aluminium, quartz): a step of about 0.4 us. 64 spheres thrown at the floor at 1 m/s.
  const EnergyRun e = run_watching_energy(hard_cases::stiff_spheres(Size::test));
  ASSERT_TRUE(e.status.stable) << e.status.reason;
  EXPECT_TRUE(e.finite);
  // Dissipative contacts: KE + PE never rises. 1 % covers the elastic energy stored in contacts.
  EXPECT_LE(e.energy.peak, 1.01 * e.energy.start);
  EXPECT_LT(e.energy.end, e.energy.start);
}

TEST(HardCases, LinearStepBelowCriticalIsStableAndWellAboveIsStoppedWithAReason) {
  const EnergyRun below = run_watching_energy(hard_cases::linear_pile(0.9));
  ASSERT_TRUE(below.status.stable) << below.status.reason;
  EXPECT_TRUE(below.finite);
  EXPECT_LE(below.energy.peak, 1.01 * below.energy.start);

  // 1.5 x critical: either outcome is allowed, but only one of the two, and never NaN.
  const EnergyRun above = run_watching_energy(hard_cases::linear_pile(1.5));
  EXPECT_TRUE(above.finite);
  if (above.status.stable) EXPECT_LE(above.energy.peak, 1.01 * above.energy.start);
  else EXPECT_FALSE(above.status.reason.empty());

  // 3 x critical: omega dt = 3 > 2, past the Verlet stability limit of every contact: must be stopped.
  const EnergyRun far = run_watching_energy(hard_cases::linear_pile(3.0));
  EXPECT_FALSE(far.status.stable);
  EXPECT_FALSE(far.status.reason.empty());
  EXPECT_TRUE(far.finite);
}

TEST(HardCases, ToolAtTwoAndAHalfMetresPerSecondThroughMillimetreSpheres) {
  // Seed 000's top tool speed through seed 000's 1 mm spheres: the automatic step (20 % of Rayleigh,
  // 5 us) lets the tool move 13 um = 2.5 % of a radius per step, and impacts at 2.5 m/s overlap ~8 %.
  // The tool (a 4 mm cube, bottom 1 mm above the floor) stands in the box while the bed is poured
  // around it, about 3 mm deep, then moves 20 mm at 2.5 m/s.
  hard_cases::ToolCase c = hard_cases::tool_through_bed(Size::test);
  ASSERT_TRUE(c.bed.status.stable) << c.bed.status.reason;
  Simulation sim(std::move(c.bed.system));
  const hard_cases::ToolRun run = hard_cases::drive_tool(sim, c);
  ASSERT_TRUE(sim.status().stable) << sim.status().reason;
  EXPECT_TRUE(run.finite);
  EXPECT_TRUE(hard_cases::state_finite(sim.system()));
  EXPECT_GT(run.mean_draft, 0.0);  // the soil resists the tool on average
}

TEST(HardCases, OneToFivePolydisperseBedSettlesWithoutSmallSpheresEscaping) {
  // r = 1 mm and 5 mm, 25 % / 75 % of the mass (about 42 small spheres per large one). The step
  // follows the small spheres; the cell grid and the skin must cope with the large ones.
  const hard_cases::BoxedBed c = hard_cases::polydisperse_bed(Size::test);
  const Bed& bed = c.bed;
  ASSERT_TRUE(bed.status.stable) << bed.status.reason;
  EXPECT_TRUE(bed.settled);
  const ParticleStore& P = bed.system.particles;
  EXPECT_TRUE(hard_cases::state_finite(bed.system));
  int large = 0;
  for (int i = 0; i < P.size(); ++i) {
    large += P.radius[i] > 0.003;
    // Inside the box, allowing the wall overlap of a resting sphere (a few % of its radius).
    for (int a = 0; a < 2; ++a) {
      EXPECT_GT(P.position(a, i), 0.9 * P.radius[i]);
      EXPECT_LT(P.position(a, i), c.side - 0.9 * P.radius[i]);
    }
    EXPECT_GT(P.position(2, i), 0.9 * P.radius[i]);
  }
  EXPECT_GE(large, 2);
}

TEST(HardCases, HeavySurchargeOfSeed002IsCarriedStably) {
  // Seed 002 loads 1250 N over a 0.45 m x 0.143 m strip: 19.4 kPa. Here a lid presses a bed of 4 mm
  // spheres (E = 30 MPa) to that pressure; Hertz overlaps at ~0.3 N per contact are ~6 % of a radius.
  const hard_cases::SurchargeCase c = hard_cases::surcharge_lid_bed();
  ASSERT_TRUE(c.bed.status.stable) << c.bed.status.reason;
  EXPECT_GE(c.bed.compaction.lid_pressure, c.pressure);
  EXPECT_FALSE(c.bed.compaction.target_reached);
  EXPECT_TRUE(hard_cases::state_finite(c.bed.system));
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
  Simulation sim(hard_cases::elastic_box(Size::test, 0.2));
  const double e0 = hard_cases::total_energy(sim);
  double worst = 0.0;
  for (int block = 0; block < 500 && sim.status().stable; ++block) {
    sim.run(100);
    worst = std::max(worst, std::abs(hard_cases::total_energy(sim) - e0) / e0);
  }
  ASSERT_TRUE(sim.status().stable) << sim.status().reason;
  EXPECT_TRUE(hard_cases::state_finite(sim.system()));
  EXPECT_LT(worst, 5e-3);
  EXPECT_GT(sim.system().rebuilds, 10);  // the spheres did move about (history carried over rebuilds)
}

// The hanging pairs of `c` at W / F_edge = 0.9, 0.97, 1.03, 1.1: held, held, released, released.
void expect_edge_where_theory_puts_it(const hard_cases::HangingPairs& c) {
  ASSERT_EQ(c.ratios, (std::vector<double>{0.9, 0.97, 1.03, 1.1}));
  const hard_cases::HangingRun run = hard_cases::run_hanging_pairs(c);
  EXPECT_TRUE(run.status.stable) << run.status.reason;
  EXPECT_TRUE(run.finite);
  EXPECT_EQ(run.released, (std::vector<bool>{false, false, true, true}));
}

TEST(HardCases, JkrSphereHoldsJustBelowPullOffAndFallsJustAbove) {
  // Pull-off under force control is 1.5 pi gamma R* (R* = r/2). The spheres start at the unloaded JKR
  // equilibrium delta_0 = a_0^2 / (3 R*), a_0^3 = 9 pi gamma R*^2 / (2 E*).
  expect_edge_where_theory_puts_it(hard_cases::jkr_pairs(Size::test));
}

TEST(HardCases, BondHoldsJustBelowItsStrengthAndBreaksJustAbove) {
  // Pure tension: the bond breaks when W / A exceeds sigma_max, A = pi R_B^2.
  expect_edge_where_theory_puts_it(hard_cases::bond_pairs(Size::test));
}

}  // namespace
}  // namespace demcal
