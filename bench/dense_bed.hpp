#pragma once
// The kernel benchmark: a dense, settled bed of N spheres (d = 10 mm, rho = 2600 kg/m^3, E = 30 MPa,
// nu = 0.3, e = 0.3, mu = 0.5, mu_r = 0.1) in a box of planes, hertz + mindlin + constant_torque,
// time step 20 % of the Rayleigh time. The bed is built once on a jittered lattice, settled under
// gravity until the mean speed is below 1 mm/s, and cached on disk for later runs.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "kernel/sim/system.hpp"

namespace demcal::bench {

struct BedSpec {
  int n = 10000;
  double diameter = 0.010;  // [m]
  double density = 2600.0;  // [kg/m^3]
  double young = 30e6;      // [Pa]
  double poisson = 0.3;
  double restitution = 0.3;
  double friction = 0.5;
  double rolling_friction = 0.1;
  double step_factor = 0.2;  // of the Rayleigh time
  std::uint64_t seed = 1;
};

struct BenchResult {
  int n = 0, threads = 0;
  std::int64_t steps = 0;
  double wall_seconds = 0.0;
  double particle_steps_per_second = 0.0;
  // Process CPU time over the timed steps (all threads) and particle-steps per CPU second: on a machine
  // shared with other jobs the wall figure drops with the load, the CPU figure much less.
  double cpu_seconds = 0.0;
  double particle_steps_per_cpu_second = 0.0;
  double neighbor_seconds = 0.0, force_seconds = 0.0, integration_seconds = 0.0;
  double energy_balance_seconds = 0.0;  // the watchdog's energy balance, part of integration_seconds
  std::int64_t peak_rss_bytes = 0;
  int rebuilds = 0;
  double contacts_per_particle = 0.0;
  // Pairs in the neighbour list per particle (each pair counted for both): the candidates the pair
  // loop tests each step, touching or not. Beds of different N differ in both, so cost per particle-step
  // across N is only comparable beside them.
  double pairs_per_particle = 0.0;
  int team = 0;          // threads the loops used at the end (the governor's last choice)
  int team_switches = 0;  // how often the governor changed the team

  nlohmann::json to_json() const;
};

// The bed's system (particles at rest, box walls), ready to simulate. Uses `cache_dir` when it holds
// the bed; otherwise settles it (minutes for 200k spheres) and stores it there.
System settled_bed(const BedSpec& spec, const std::string& cache_dir, bool verbose);

// The same benchmark with rigid clumps of a kernel template (`triangle3`, `chain4`, ...) of the same
// member diameter instead of spheres: about spec.n member spheres (spec.n / members clumps) poured and
// settled by the kernel's bed preparation (kernel/scenes/bed.hpp) in the same box, cached in
// `cache_dir`/beds.
System settled_clump_bed(const BedSpec& spec, const std::string& shape, const std::string& cache_dir);

// The bed with another contact model: adhesion and rolling parameters set to moderate soil-like values
// (constant 1 mN, cohesion 1 kJ/m^3, JKR gamma 0.01 J/m^2, epsd beta 50) and the step re-derived at the
// same 20 % of the model's critical step.
System with_model(const System& bed, const BedSpec& spec, const contact::ModelChoice& model);

// Times `steps` steps after a short warm-up, on `threads` OpenMP threads.
// `threads` configured; `governed`: the thread governor may run fewer of them (demcal's default for
// scenes), else the team is fixed at `threads` (scaling figures).
BenchResult run_bench(const System& bed, int threads, std::int64_t steps, bool governed = false);

// What the watchdog's energy balance (kernel/sim/energy_balance.hpp) costs on the bed: `rounds` pairs
// of run_bench with it on and off, interleaved (on, off, off, on, on, off, ...: neither always runs
// first), the best (least) CPU time of each, and the balance's own time in the best run with it on.
struct WatchdogCost {
  int n = 0, threads = 0, rounds = 0;
  std::int64_t steps = 0;
  double cpu_on = 0.0, cpu_off = 0.0;  // best CPU seconds over the steps [s]
  double own_seconds = 0.0;            // in the energy balance, best run with it on [s]
  double cost() const { return cpu_on / cpu_off - 1.0; }  // relative extra CPU time [-]
  nlohmann::json to_json() const;
};
WatchdogCost measure_watchdog_cost(const System& bed, int threads, std::int64_t steps, int rounds);

// Writes the bed as a LIGGGHTS data file and an input script for the same benchmark.
void write_liggghts_input(const System& bed, const BedSpec& spec, const std::string& dir, std::int64_t steps);

}  // namespace demcal::bench
