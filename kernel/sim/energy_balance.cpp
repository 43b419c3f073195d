#include "kernel/sim/energy_balance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "kernel/common/format.hpp"
#include "kernel/common/parallel.hpp"
#include "kernel/contact/models.hpp"

namespace demcal {

bool EnergyBalance::applies(const System& s) {
  return s.settings.watchdog.max_energy_gain > 0.0 && contact::uses<contact::adhesion::None>(s.model);
}

// Why the elastic estimate share x F x delta (F the recorded normal force, dashpot included) makes no
// gain while the force pushes, shown for the linear spring-dashpot F = k delta + c delta' of reduced
// mass m (the Hertz law behaves alike): the estimate exceeds the spring's energy by c delta' delta / 2,
// and with m delta'' = -F the estimated H changes at the rate
//   d/dt (1/2 m delta'^2 + 1/2 F delta) = c/2 (delta'' delta - delta'^2),
// which is <= 0 wherever F >= 0 (then delta'' <= 0). Where the dashpot makes F tensile the estimate
// counts nothing and the spring's last k delta^2 / 2 shows up as kinetic energy: the small gain the
// header bounds.
double normal_spring_energy(const System& s) {
  const double share = s.model.normal == contact::choice_of<contact::normal::Hertz>() ? 0.4 : 0.5;
  const PairList& L = s.pairs;
  const int pairs = L.pairs();
  // The pairs of the pair loop's parts, each summed by the thread that wrote them (parallel.hpp).
  std::vector<int> pair_cuts;
  if (const std::vector<int>* rows = particle_parts(s))
    for (int r : *rows) pair_cuts.push_back(L.offsets[r]);
  double e = parallel_sum(pairs, 0.0, [&](int k) {
    return L.touching[k] ? std::max(L.normal_force[k], 0.0) * std::max(L.overlap[k], 0.0) : 0.0;
  }, pair_cuts.empty() ? nullptr : &pair_cuts);
  for (const WallState& w : s.walls) {
    const WallCandidates& C = w.candidates;
    for (size_t c = 0; c < C.particle.size(); ++c)
      for (int q = 0; q < C.active[c]; ++q) {
        const size_t slot = c * C.slots + q;
        e += std::max(C.normal_force[slot], 0.0) * std::max(C.overlap[slot], 0.0);
      }
  }
  return share * e;
}

// Power put into the particles: a wall moving at v and spinning at w about its pivot, with the
// particles' force F and torque T on it, delivers -(v . F + w . T); so does a fixed particle moving and
// spinning at its held velocity, with its contact force (the recorded force less its weight).
double EnergyBalance::external_power(const System& s, std::vector<double>& wall_power) const {
  wall_power.resize(s.walls.size());
  for (size_t k = 0; k < s.walls.size(); ++k) {
    const WallState& w = s.walls[k];
    wall_power[k] = -(w.pose.velocity.dot(w.force) + w.pose.angular_velocity.dot(w.torque));
  }
  if (!fixed_movers_) return 0.0;
  const ParticleStore& P = s.particles;
  return -parallel_sum(P.size(), 0.0, [&](int i) {
    if (!P.fixed[i] || P.body[i] >= 0) return 0.0;
    const Vec3 contact_force = P.force.col(i) - P.mass[i] * s.settings.gravity;
    return contact_force.dot(P.velocity.col(i)) + P.torque.col(i).dot(P.angular_velocity.col(i));
  }, particle_parts(s));
}

Vec3 EnergyBalance::mass_moment(const System& s) const {
  const ParticleStore& P = s.particles;
  Vec3 m = parallel_sum(P.size(), Vec3(Vec3::Zero()), [&](int i) -> Vec3 {
    return !P.fixed[i] && P.body[i] < 0 ? Vec3(P.mass[i] * P.position.col(i)) : Vec3(Vec3::Zero());
  }, particle_parts(s));
  const ClumpStore& C = s.clumps;
  for (int c = 0; c < C.size(); ++c) m += C.mass[c] * C.position[c];
  return m;
}

void EnergyBalance::start(const System& s, double kinetic) {
  active_ = applies(s);
  every_ = std::max(1, s.settings.watchdog.energy_check_every);
  tolerance_ = s.settings.watchdog.max_energy_gain;
  const ParticleStore& P = s.particles;
  fixed_movers_ = false;
  for (int i = 0; i < P.size() && !fixed_movers_; ++i)
    fixed_movers_ = P.fixed[i] && P.body[i] < 0 &&
                    (P.velocity.col(i).squaredNorm() > 0.0 || P.angular_velocity.col(i).squaredNorm() > 0.0);
  fixed_power_ = external_power(s, wall_power_);
  work_in_ = 0.0;
  gravity_ = s.settings.gravity;
  moment_ = mass_moment(s);
  figures_ = EnergyFigures{};
  figures_.lowest = std::numeric_limits<double>::infinity();
  if (active_) check(s, kinetic);
}

void EnergyBalance::account_step(System& s, double dt) {
  wall_power_before_.swap(wall_power_);
  const double fixed_before = fixed_power_;
  fixed_power_ = external_power(s, wall_power_);
  wall_power_before_.resize(s.walls.size(), 0.0);  // a wall added since the last step had done nothing
  for (size_t k = 0; k < s.walls.size(); ++k) {
    const double work = 0.5 * dt * (wall_power_before_[k] + wall_power_[k]);
    s.walls[k].work += work;
    work_in_ += work;
  }
  work_in_ += 0.5 * dt * (fixed_before + fixed_power_);
}

std::string EnergyBalance::check(const System& s, double kinetic) {
  EnergyFigures& f = figures_;
  const Vec3 g = s.settings.gravity;
  const Vec3 moment = mass_moment(s);
  // A change of gravity changes the potential energy -g . sum m x at fixed positions: energy from
  // outside, taken at the mean of the moments at the two checks.
  if (g != gravity_) work_in_ -= (g - gravity_).dot(0.5 * (moment + moment_));
  gravity_ = g;
  moment_ = moment;
  f.kinetic = kinetic;
  f.potential = -g.dot(moment);
  f.elastic = normal_spring_energy(s);
  f.work_in = work_in_;
  f.balance = f.kinetic + f.potential + f.elastic - f.work_in;
  f.lowest = std::min(f.lowest, f.balance);
  f.scale = std::max(f.scale, f.kinetic + f.elastic);
  // Rounding of the potential and work sums, whose zero is arbitrary: far below any real gain.
  const double rounding = 1e-9 * (std::abs(f.potential) + std::abs(f.work_in));
  if (!active_ || f.created() <= tolerance_ * f.scale + rounding) return "";
  return "energy created: at step " + std::to_string(s.step) + " (t = " + format_g(s.time) +
         " s) kinetic + potential + elastic energy less the work put in is " + format_g(f.created()) +
         " J above its lowest value, " + format_g(100.0 * f.created() / f.scale) +
         " % of the largest kinetic + elastic energy seen (" + format_g(f.scale) + " J), above the watchdog limit " +
         format_g(100.0 * tolerance_) + " % (watchdog.max_energy_gain): the time step is too long for the contacts";
}

}  // namespace demcal
