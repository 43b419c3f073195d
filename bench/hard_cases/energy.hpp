#pragma once
// Energy bookkeeping and finiteness checks of the hard cases (hard_cases.hpp).
#include <cstdint>
#include <functional>

#include "kernel/sim/simulation.hpp"

namespace demcal::hard_cases {

// Elastic energy stored in the normal springs of the touching pairs and wall contacts [J]: the
// watchdog's estimate (normal_spring_energy, kernel/sim/energy_balance.hpp), exact without damping, an
// estimate with it (a few % of a small number for a bed at rest).
double elastic_energy(const System& s);
// Gravitational potential energy of the mobile particles, zero at the origin: -sum m g . x [J].
double potential_energy(const System& s);
// Kinetic (translation and rotation) + potential [J]. Leaves out the elastic energy, which is small at
// rest and never negative: in a dissipative system this may not rise above its start either.
double mechanical_energy(const Simulation& sim);
// Kinetic + potential + elastic [J].
double total_energy(const Simulation& sim);

// Watches one energy series: its first, largest, last and farthest-from-the-first values.
struct EnergyTrack {
  double start = 0.0, peak = 0.0, end = 0.0, max_deviation = 0.0;
  bool started = false;
  void sample(double e);
  double relative_rise() const;   // (peak - start) / |start|
  double relative_drift() const;  // (end - start) / |start|
};

// No NaN or infinity in positions, velocities, spins or forces.
bool state_finite(const System& s);

using EnergyOf = double (*)(const Simulation&);

// Runs up to `steps` steps in chunks of `every` while the run is stable, sampling `energy` into `track`
// (once before the first chunk, then after each) and whether the state stayed finite; `after_chunk`
// (optional) sees the simulation after each chunk. Returns the steps taken.
std::int64_t run_tracking_energy(Simulation& sim, std::int64_t steps, std::int64_t every, EnergyTrack& track,
                                 bool& finite, EnergyOf energy = total_energy,
                                 const std::function<void(const Simulation&)>& after_chunk = {});

}  // namespace demcal::hard_cases
