#pragma once
// The hard cases a calibration campaign meets, built in one place for two users: the kernel tests build
// them small (Size::test, tests/kernel/sim/test_hard_cases.cpp, asserting with every ctest) and the
// stress suite at full size (Size::full, bench/stress_*.cpp, `demcal bench --stress`, figures with
// PASS/FAIL). A builder returns the case ready to run and how far to run it; what is checked stays with
// its user. Stiff spheres with the automatic step, a tool at seed 000's top speed through 1 mm spheres,
// a 1:5 polydisperse bed, JKR and bonds at the edge of pull-off and breakage, an elastic box whose
// energy must not drift; and, for the tests only, steps near the critical one on a small pile and a
// lid pressing a bed to seed 002's surcharge.
//
// Where the two sizes of a case differ in more than their counts and lengths, the builder's comment
// says so: those are the choices the test and the stress suite made before they shared a builder, kept
// so that neither the tests' physics nor the stress suite's figures changed.
#include <cstdint>
#include <string>
#include <vector>

#include "kernel/scenes/bed.hpp"
#include "kernel/sim/simulation.hpp"

namespace demcal::hard_cases {

enum class Size {
  test,  // seconds, with every ctest
  full,  // the stress suite's size, minutes
};

// A system to run for `steps` steps, sampling every `sample_every`.
struct TimedCase {
  System system;
  std::int64_t steps = 0;
  std::int64_t sample_every = 0;
};

// Stiff spheres (E = 70 GPa, quartz or aluminium: rho 2700 kg/m^3, nu 0.25; e 0.5, mu 0.5, Hertz-Mindlin)
// of r = 2 mm, n^3 on a lattice of pitch 2.2 r (first centre 1.2 r from the floor and the low walls) in
// a box of planes, thrown at the floor at 1 m/s under gravity with the automatic step (20 % of
// Rayleigh, 0.4 us; a step chosen for soil would be 50 times too long). Dissipative: the energy may
// never rise.
//   test: 4^3 in a 10 r box, radii r, 0.98 r, 0.96 r by (i + j + k) mod 3, 6000 steps sampled every 100;
//   full: 16^3 in a (2.2 n + 0.2) r box, all of radius r, 20000 steps sampled every 200.
TimedCase stiff_spheres(Size size);

// Glass spheres (2500 kg/m^3, E 48 GPa, nu 0.2; e 0.5, mu 0.5) with linear springs, the stiff case's
// test lattice (4^3, r = 2 mm, radii r to 0.96 r, 10 r box) thrown at the floor at 0.5 m/s with the
// step `step_factor` x sqrt(m*/k): 4000 steps sampled every 100. Tests only: the stress suite's step
// cases run the settled bench bed instead (bench/stress_critical_step.cpp).
TimedCase linear_pile(double step_factor);

// A tool at 2.5 m/s (seed 000's top speed) through seed 000's soil (soil_system(), 1 mm spheres) in a
// bin of planes: the tool, a box-shaped mesh wall and the system's last wall, stands in the bin while
// the bed is poured and settled around it, then moves along x. The automatic step (20 % of Rayleigh,
// 5 us) lets it advance 13 um = 2.5 % of a radius per step.
//   test: 1400 spheres in 30 x 12 mm (about 3 mm deep) around a 4 mm cube 1 mm above the floor, its
//         faces split 2 x 2; 20 mm of travel;
//   full: 6000 spheres in 36 x 18 mm (about 8 mm deep) around a blade 2 mm thick (x), 8 mm wide and
//         29 mm tall; 15 mm of travel, stopping 15 mm short of the end wall (at 25 mm the pushed soil
//         jams against it and the watchdog stops the run on overlap: a bin too short, not a kernel
//         failure).
struct ToolCase {
  Bed bed;              // settled; bed.status says whether preparation stayed stable
  double speed = 2.5;   // [m/s] of the tool, already set on its wall
  double travel = 0.0;  // [m] to drive it
};
// `cache_dir`: where prepare_bed caches the bed; empty for none.
ToolCase tool_through_bed(Size size, const std::string& cache_dir = "");

// What driving the tool showed.
struct ToolRun {
  std::int64_t steps = 0;      // taken (round(travel / speed / dt) unless the run went unstable)
  double mean_draft = 0.0;     // [N] -F_x on the tool, averaged over the steps taken
  double max_speed = 0.0;      // [m/s] fastest sphere, sampled every 50 steps
  double peak_kinetic = 0.0;   // [J] sampled every 50 steps
  bool finite = true;          // sampled every 50 steps
};
ToolRun drive_tool(Simulation& sim, const ToolCase& c);

// A 1:5 polydisperse bed of seed 000's soil: spheres of 1 mm and 5 mm radius, 25 % / 75 % of the mass
// (about 42 small spheres per large one), poured and settled in a square box of planes. The step
// follows the small spheres, the cell grid the large ones.
//   test: 130 spheres in a 35 mm box; full: 4000 spheres in a 60 mm box.
struct BoxedBed {
  Bed bed;
  double side = 0.0;  // [m] of the box
};
BoxedBed polydisperse_bed(Size size, const std::string& cache_dir = "");

// Seed 002's surcharge, 1250 N on a 0.45 m x 0.143 m strip (19.4 kPa), as a lid pressing 300 soil
// spheres of r = 2 mm (E 30 MPa, e 0.3, mu 0.5, no rolling resistance) in a 40 mm box to that
// pressure: the target density (2600 kg/m^3) is unreachable, so the pressure stops the lid. Hertz
// overlaps at ~0.3 N per contact are ~6 % of a radius. Tests only: the stress suite runs seed 002's
// committed lining scene itself (bench/stress_surcharge.cpp).
struct SurchargeCase {
  Bed bed;
  double pressure = 0.0;  // [Pa] the lid was asked to reach
};
SurchargeCase surcharge_lid_bed();

// An elastic box: a granular gas that dissipates nothing. Soil spheres (r = 5 mm, 2600 kg/m^3, E 30 MPa,
// nu 0.3) with restitution 1 (no Hertz dashpot) and no friction (no tangential force, so no friction
// work and no spin; friction with e = 1 would still dissipate in sliding) in a closed box of six planes, started on a lattice and thrown in random directions
// at 0.5 m/s under gravity; the step `step_factor` x Rayleigh. Kinetic + potential + elastic energy
// (total_energy) is conserved by the physics.
//   test: 27 spheres (3 per side) in a 60 mm box, directions drawn from seed 3, the default skin;
//   full: 64 spheres (4 per side) in a 100 mm box, seed 6, a skin of 2.5 mm (half a radius: in a
//         dilute gas the list holds few pairs anyway, and rebuilding it every ~50 steps instead of ~20
//         keeps 10^7 steps cheap).
System elastic_box(Size size, double step_factor);

// Pairs of a fixed sphere (r = 1 mm, seed 000's soil: 2600 kg/m^3, E 30 MPa, nu 0.3) with a free one
// hanging under it, held by adhesion and loaded by its own weight W: gravity is 0 for `settle`, ramps
// linearly to 9.81 m/s^2 over `ramp` (hundreds of contact periods: quasi-static) and holds for `hold`.
// Each hanging sphere's density makes its final W = ratio x edge_force. The step is 20 % of the
// critical one; the watchdog's speed limit is 5 m/s (gravity starts at 0, so the automatic one would
// be 1 m/s).
//   test: W / F_edge = 0.9, 0.97, 1.03, 1.1 in a row; no settling, a 20 ms ramp, 10 ms hold;
//   full: 2025 pairs on a 45 x 45 grid, W / F_edge from 0.8 to 1.2; 2 ms settling, a 40 ms ramp,
//         10 ms hold.
struct HangingPairs {
  contact::ModelChoice model;
  Interaction interaction;
  double edge_force = 0.0;     // [N]: W at which theory puts the release
  double initial_gap = 0.0;    // [m] surface gap of each hanging sphere at the start, < 0 for an overlap
  std::vector<double> ratios;  // W / edge_force, one per pair
  int columns = 1;             // pairs per row of the grid (pitch 4 r)
  double settle = 0.0, ramp = 0.0, hold = 0.0;  // [s]
};
// JKR (gamma 0.05 J/m^2: a pull-off of 0.12 mN, about the weight of a 1 mm sphere of soil; e 0.5,
// mu 0.3), the edge the pull-off 1.5 pi gamma R* under force control (R* = r / 2). The spheres start
// at the unloaded equilibrium overlap delta_0 = a_0^2 / (3 R*), a_0^3 = 9 pi gamma R*^2 / (2 E*):
// started at delta = 0 they would be pulled in by 8/9 of the pull-off force, and the rebound of that
// jump-in throws them past the separation gap.
HangingPairs jkr_pairs(Size size);
// Parallel bonds formed at t = 0 between spheres 0.1 um apart (R_B = r / 2, k_n = E / (bond length
// 2 r), k_t = k_n / 2.6; sigma_max 150 Pa: a weak, moist-soil-like bond that a 1 mm sphere's weight
// can break; tau_max 1e9 Pa: shear is not what this tests), the edge sigma_max pi R_B^2 (pure tension:
// the sphere hangs straight down). e 0.5, mu 0.3.
HangingPairs bond_pairs(Size size);

// What the hanging pairs did.
struct HangingRun {
  RunStatus status;
  std::int64_t steps = 0;       // taken of round((settle + ramp + hold) / dt)
  bool finite = true;           // sampled every 100 steps and at the end
  std::vector<bool> released;   // per pair: the hanging sphere fell away (dropped by more than r / 20)
  std::vector<double> speed;    // per pair: the hanging sphere's speed at the end [m/s]
  int particles = 0;
  std::int64_t broken_bonds = 0;
};
HangingRun run_hanging_pairs(const HangingPairs& c);

}  // namespace demcal::hard_cases
