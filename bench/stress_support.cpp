#include "bench/stress_support.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "kernel/scenes/scene_parts.hpp"
#include "kernel/sim/time_step.hpp"
#include "kernel/contact/models.hpp"

namespace demcal::bench {

double elastic_energy(const System& s) {
  const double share = s.model.normal == contact::choice_of<contact::normal::Hertz>() ? 0.4 : 0.5;
  double e = 0.0;
  const PairList& L = s.pairs;
  for (int k = 0; k < L.pairs(); ++k)
    if (L.touching[k] && L.overlap[k] > 0.0) e += share * std::max(L.normal_force[k], 0.0) * L.overlap[k];
  for (const WallState& w : s.walls) {
    const WallCandidates& C = w.candidates;
    for (size_t c = 0; c < C.particle.size(); ++c)
      for (int q = 0; q < C.active[c]; ++q) {
        const size_t slot = c * C.slots + q;
        e += share * std::max(C.normal_force[slot], 0.0) * std::max(C.overlap[slot], 0.0);
      }
  }
  return e;
}

double potential_energy(const System& s) {
  const ParticleStore& P = s.particles;
  double e = 0.0;
  for (int i = 0; i < P.size(); ++i)
    if (!P.fixed[i] && P.body[i] < 0) e -= P.mass[i] * s.settings.gravity.dot(P.position.col(i));
  const ClumpStore& C = s.clumps;
  for (int c = 0; c < C.size(); ++c) e -= C.mass[c] * s.settings.gravity.dot(C.position[c]);
  return e;
}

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

std::int64_t run_tracking_energy(Simulation& sim, std::int64_t steps, std::int64_t every, EnergyTrack& track,
                                 bool& finite, const std::function<void(const Simulation&)>& after_chunk) {
  track.sample(total_energy(sim));
  finite = true;
  std::int64_t done = 0;
  while (done < steps && sim.status().stable) {
    done += sim.run(std::min(every, steps - done));
    finite = finite && state_finite(sim.system());
    track.sample(total_energy(sim));
    if (after_chunk) after_chunk(sim);
  }
  return done;
}

System soil_system() {
  const Material soil{"soil", 2600.0, 30e6, 0.3};
  Interaction in;
  in.set(contact::param::restitution, 0.3);
  in.set(contact::param::friction, 0.5);
  in.set(contact::param::rolling_friction, 0.1);
  return one_material(soil, in, {contact::choice_of<contact::normal::Hertz>(), contact::choice_of<contact::tangential::Mindlin>(),
                                 contact::choice_of<contact::adhesion::None>(), contact::choice_of<contact::rolling::ConstantTorque>()},
                      Vec3(0, 0, -9.81));
}

double EnergyTrack::relative_rise() const { return (peak - start) / std::max(std::abs(start), 1e-300); }
double EnergyTrack::relative_drift() const { return (end - start) / std::max(std::abs(start), 1e-300); }

bool state_finite(const System& s) {
  const ParticleStore& P = s.particles;
  return P.position.allFinite() && P.velocity.allFinite() && P.angular_velocity.allFinite() && P.force.allFinite() &&
         P.torque.allFinite();
}

void add_box_walls(System& s, double side_x, double side_y) {
  s.walls.push_back(plane_wall("floor", Vec3::Zero(), Vec3::UnitZ(), 0));
  s.walls.push_back(plane_wall("x_low", Vec3::Zero(), Vec3::UnitX(), 0));
  s.walls.push_back(plane_wall("x_high", Vec3(side_x, 0, 0), -Vec3::UnitX(), 0));
  s.walls.push_back(plane_wall("y_low", Vec3::Zero(), Vec3::UnitY(), 0));
  s.walls.push_back(plane_wall("y_high", Vec3(0, side_y, 0), -Vec3::UnitY(), 0));
}

System one_material(const Material& m, const Interaction& in, const contact::ModelChoice& model, const Vec3& gravity) {
  System s;
  const int k = s.materials.add_material(m);
  s.materials.set_interaction(k, k, in);
  s.model = model;
  s.settings.gravity = gravity;
  return s;
}

Bed stress_bed(const System& base, BedSpec spec, const StressOptions& options) {
  spec.cache_dir = (std::filesystem::path(options.cache_dir) / "stress").string();
  Bed bed = prepare_bed(base, spec);
  if (!bed.status.stable) throw std::runtime_error("bed preparation went unstable: " + bed.status.reason);
  return bed;
}

void record_run(const Simulation& sim, std::int64_t steps, StressResult& r) {
  r.status = sim.status().stable ? "complete" : "unstable";
  r.reason = sim.status().reason;
  r.steps = steps;
  r.particles = sim.system().particles.size();
}

std::string format_number(double v, int digits) {
  std::ostringstream o;
  o.precision(digits);
  o << v;
  return o.str();
}

}  // namespace demcal::bench

namespace demcal::bench {
void add_lattice(System& s, int nx, int ny, int nz, double pitch, double r, const Vec3& first, const Vec3& v,
                 double density) {
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        s.particles.add_sphere(first + pitch * Vec3(i, j, k), v, Vec3::Zero(), r, density, 0, false);
}
void set_step_factor(System& s, double factor) { s.settings.time_step = factor * critical_time_step(s).seconds; }
}  // namespace demcal::bench
