#pragma once
// Pieces the stress cases share: energy bookkeeping, finiteness checks, a box of planes, settled beds.
#include <cstdint>
#include <functional>
#include <string>

#include "bench/stress_case.hpp"
#include "kernel/scenes/bed.hpp"
#include "kernel/sim/simulation.hpp"

namespace demcal::bench {

// Elastic energy stored in the normal springs of the touching pairs and wall contacts [J]:
// 2/5 F delta for the Hertz spring (the integral of F = k delta^{3/2}), 1/2 F delta for the linear ones.
// Uses the last recorded normal force, which includes the dashpot: exact without damping, an estimate
// with it (a few % of a small number for a bed at rest).
double elastic_energy(const System& s);
// Gravitational potential energy of the mobile particles, zero at the origin: -sum m g . x [J].
double potential_energy(const System& s);
// Kinetic (translation and rotation) + potential + elastic [J].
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

// Runs up to `steps` steps in chunks of `every` while the run is stable, sampling the total energy
// into `track` (once before the first chunk, then after each) and whether the state stayed finite;
// `after_chunk` (optional) sees the simulation after each chunk. Returns the steps taken.
std::int64_t run_tracking_energy(Simulation& sim, std::int64_t steps, std::int64_t every, EnergyTrack& track,
                                 bool& finite, const std::function<void(const Simulation&)>& after_chunk = {});

// The bed-based cases' soil: 2600 kg/m^3, E 30 MPa, nu 0.3, e 0.3, mu 0.5, mu_r 0.1, Hertz-Mindlin
// with constant-torque rolling, gravity -z.
System soil_system();

// Plane floor at z = 0 and four side planes bounding [0, side_x] x [0, side_y], of material 0.
void add_box_walls(System& s, double side_x, double side_y);

// One material, one interaction with itself, the given model and gravity.
System one_material(const Material& m, const Interaction& in, const contact::ModelChoice& model, const Vec3& gravity);

// prepare_bed with the cache under `options.cache_dir`/stress; throws when settling went unstable.
Bed stress_bed(const System& base, BedSpec spec, const StressOptions& options);

// status, reason, particles and steps of a finished run into `r`.
void record_run(const Simulation& sim, std::int64_t steps, StressResult& r);

std::string format_number(double v, int digits = 3);

}  // namespace demcal::bench

namespace demcal::bench {
// nx x ny x nz spheres of radius r on a lattice of pitch `pitch` from `first` (the first centre), all
// with velocity v, of material 0 and the given density [kg/m^3].
void add_lattice(System& s, int nx, int ny, int nz, double pitch, double r, const Vec3& first, const Vec3& v,
                 double density);
// The time step `factor` x the kernel's critical step (time_step.hpp) of `s`.
void set_step_factor(System& s, double factor);
}  // namespace demcal::bench
