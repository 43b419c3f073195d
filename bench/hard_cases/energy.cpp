#include "bench/hard_cases/energy.hpp"

#include <algorithm>
#include <cmath>

#include "kernel/sim/energy_balance.hpp"

namespace demcal::hard_cases {

double elastic_energy(const System& s) { return normal_spring_energy(s); }

double potential_energy(const System& s) {
  const ParticleStore& P = s.particles;
  double e = 0.0;
  for (int i = 0; i < P.size(); ++i)
    if (!P.fixed[i] && P.body[i] < 0) e -= P.mass[i] * s.settings.gravity.dot(P.position.col(i));
  const ClumpStore& C = s.clumps;
  for (int c = 0; c < C.size(); ++c) e -= C.mass[c] * s.settings.gravity.dot(C.position[c]);
  return e;
}

double mechanical_energy(const Simulation& sim) { return sim.kinetic_energy() + potential_energy(sim.system()); }

double total_energy(const Simulation& sim) {
  return sim.kinetic_energy() + potential_energy(sim.system()) + elastic_energy(sim.system());
}

void EnergyTrack::sample(double e) {
  if (!started) {
    start = peak = end = e;
    started = true;
  }
  peak = std::max(peak, e);
  end = e;
  max_deviation = std::max(max_deviation, std::abs(e - start));
}

double EnergyTrack::relative_rise() const { return (peak - start) / std::max(std::abs(start), 1e-300); }
double EnergyTrack::relative_drift() const { return (end - start) / std::max(std::abs(start), 1e-300); }

bool state_finite(const System& s) {
  const ParticleStore& P = s.particles;
  return P.position.allFinite() && P.velocity.allFinite() && P.angular_velocity.allFinite() && P.force.allFinite() &&
         P.torque.allFinite();
}

std::int64_t run_tracking_energy(Simulation& sim, std::int64_t steps, std::int64_t every, EnergyTrack& track,
                                 bool& finite, EnergyOf energy,
                                 const std::function<void(const Simulation&)>& after_chunk) {
  track.sample(energy(sim));
  finite = true;
  std::int64_t done = 0;
  while (done < steps && sim.status().stable) {
    done += sim.run(std::min(every, steps - done));
    finite = finite && state_finite(sim.system());
    track.sample(energy(sim));
    if (after_chunk) after_chunk(sim);
  }
  return done;
}

}  // namespace demcal::hard_cases
