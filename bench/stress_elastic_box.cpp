// 10^7 steps of an elastic box of particles, with the drift of the total energy reported: the hard
// case elastic_box at full size (bench/hard_cases/hard_cases.hpp: 64 spheres, r = 5 mm, E = 30 MPa, in
// a closed box of six planes of 100 mm, thrown in random directions at 0.5 m/s under gravity; a granular
// gas with some thousand collisions per second that dissipates nothing). Total energy = kinetic +
// gravitational (zero at the floor) + Hertz elastic (2/5 F delta).
// Velocity Verlet is symplectic and has no secular drift on a smooth potential, but the Hertz force
// switches on between two steps, so each collision (about 15 steps at 0.2 x Rayleigh and 0.5 m/s)
// misses its pair's energy by a little, with either sign, and the total error random-walks
// (tests/kernel/sim/test_hard_cases.cpp: +-1.7e-3 of E_0 over 5e4 steps of 27 spheres; a random walk
// over 200 times as many collisions reaches ~sqrt(200) times that). At 0.4 x Rayleigh the error has
// a sign: the energy grows (2.7-fold over 5 x 10^6 steps with the energy test off), and the
// watchdog's energy balance (kernel/sim/energy_balance.hpp) must stop the run. The case runs 10^7
// steps at 0.2 x Rayleigh and up to 5 x 10^6 at 0.4 x (the same simulated time), and reports the
// relative drift and largest deviation at 0.2 x, and the step at which 0.4 x was stopped with the
// energy gained by then. Pass: 0.2 x stable, no NaN, largest deviation < 5 %; 0.4 x stopped by the
// energy test.
#include <algorithm>
#include <string>

#include "bench/hard_cases/energy.hpp"
#include "bench/hard_cases/hard_cases.hpp"
#include "bench/stress_cases.hpp"
#include "bench/stress_support.hpp"

namespace demcal::bench {

namespace {

struct DriftRun {
  RunStatus status;
  bool finite = true;
  hard_cases::EnergyTrack energy;
  std::int64_t steps = 0;
  double time_step = 0.0;
  // The energy balance's gain over the watchdog's scale, largest at the samples (energy_balance.hpp).
  double largest_gain = 0.0;
};

DriftRun run_box(double factor, std::int64_t steps) {
  Simulation sim(hard_cases::elastic_box(hard_cases::Size::full, factor));
  DriftRun out;
  out.time_step = sim.system().settings.time_step;
  out.energy.sample(hard_cases::total_energy(sim));
  constexpr std::int64_t kEvery = 10000;
  while (out.steps < steps && sim.status().stable) {
    out.steps += sim.run(std::min(kEvery, steps - out.steps));
    out.finite = out.finite && hard_cases::state_finite(sim.system());
    out.energy.sample(hard_cases::total_energy(sim));
    const EnergyFigures& f = sim.energy_balance().figures();
    if (f.scale > 0.0) out.largest_gain = std::max(out.largest_gain, f.created() / f.scale);
  }
  out.status = sim.status();
  return out;
}

}  // namespace

StressResult stress_elastic_box(const StressOptions& options) {
  const std::int64_t steps = options.elastic_box_steps;
  const DriftRun fine = run_box(0.2, steps), coarse = run_box(0.4, steps / 2);
  const bool tripped = !coarse.status.stable && coarse.status.reason.rfind("energy created", 0) == 0;
  StressResult out;
  out.status = fine.status.stable ? "complete" : "unstable";
  out.reason = fine.status.stable ? coarse.status.reason : fine.status.reason;
  out.steps = fine.steps + coarse.steps;
  out.particles = 64;
  out.energy_figure = fine.energy.relative_drift();
  out.energy_measure = "(E_end - E_0) / E_0 over " + std::to_string(steps) + " steps at 0.2 x Rayleigh";
  const double dev_fine = fine.energy.max_deviation / fine.energy.start;
  out.detail = "dt " + format_number(fine.time_step) + " s x " + std::to_string(fine.steps) + ": drift " +
               format_number(fine.energy.relative_drift()) + ", max |dE|/E0 " + format_number(dev_fine) +
               ", energy balance's largest gain " + format_number(100.0 * fine.largest_gain) +
               " % of its scale (limit " + format_number(100.0 * WatchdogLimits{}.max_energy_gain) + " %); dt " +
               format_number(coarse.time_step) + " s: " +
               (tripped ? "stopped by the energy watchdog at step " : "not stopped by the energy watchdog after ") +
               std::to_string(coarse.steps) + ", E/E0 " + format_number(coarse.energy.end / coarse.energy.start) +
               " by then";
  out.pass = fine.status.stable && fine.finite && coarse.finite && dev_fine < 0.05 && tripped;
  return out;
}

}  // namespace demcal::bench
