// JKR and bonds at the edge of pull-off and breakage (hard_cases.hpp).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "bench/hard_cases/energy.hpp"
#include "bench/hard_cases/hard_cases.hpp"
#include "bench/hard_cases/systems.hpp"
#include "kernel/contact/models.hpp"

namespace demcal::hard_cases {

namespace {

constexpr double kRadius = 0.001;  // [m]
constexpr double kGravity = 9.81;  // [m/s^2], reached at the end of the ramp
const Material kSoil{"soil", 2600.0, 30e6, 0.3};

// The ratios, layout and schedule of `size` (hard_cases.hpp).
HangingPairs sized(Size size) {
  HangingPairs c;
  if (size == Size::test) {
    c.ratios = {0.9, 0.97, 1.03, 1.1};
    c.columns = int(c.ratios.size());
    c.ramp = 0.020;
    c.hold = 0.010;
  } else {
    constexpr int kPerSide = 45;
    for (int k = 0; k < kPerSide * kPerSide; ++k) c.ratios.push_back(0.8 + 0.4 * k / double(kPerSide * kPerSide - 1));
    c.columns = kPerSide;
    c.settle = 0.002;
    c.ramp = 0.040;
    c.hold = 0.010;
  }
  return c;
}

}  // namespace

HangingPairs jkr_pairs(Size size) {
  HangingPairs c = sized(size);
  c.model = contact::combination<contact::normal::Hertz, contact::tangential::Mindlin, contact::adhesion::Jkr,
                                 contact::rolling::None>();
  c.interaction.set(contact::param::restitution, 0.5);
  c.interaction.set(contact::param::friction, 0.3);
  c.interaction.set(contact::param::surface_energy, 0.05);  // [J/m^2]
  const double gamma = c.interaction[contact::param::surface_energy];
  const double r_eff = 0.5 * kRadius;
  const double e_star = kSoil.young / (2.0 * (1.0 - kSoil.poisson * kSoil.poisson));
  const double a_0 = std::cbrt(9.0 * std::numbers::pi * gamma * r_eff * r_eff / (2.0 * e_star));
  c.edge_force = 1.5 * std::numbers::pi * gamma * r_eff;
  c.initial_gap = -a_0 * a_0 / (3.0 * r_eff);
  return c;
}

HangingPairs bond_pairs(Size size) {
  HangingPairs c = sized(size);
  c.model = contact::combination<contact::normal::Hertz, contact::tangential::Mindlin, contact::adhesion::Bonded,
                                 contact::rolling::None>();
  Interaction& in = c.interaction;
  in.set(contact::param::restitution, 0.5);
  in.set(contact::param::friction, 0.3);
  in.set(contact::param::bond_radius_ratio, 0.5);
  in.set(contact::param::bond_normal_stiffness, kSoil.young / (2.0 * kRadius));  // [N/m^3]
  in.set(contact::param::bond_shear_stiffness, in[contact::param::bond_normal_stiffness] / 2.6);
  in.set(contact::param::bond_normal_strength, 150.0);  // [Pa]
  in.set(contact::param::bond_shear_strength, 1e9);     // [Pa]
  in.set(contact::param::bond_gap, 1e-5);
  in.set(contact::param::bond_time, 0.0);
  const double r_b = in[contact::param::bond_radius_ratio] * kRadius;
  c.edge_force = in[contact::param::bond_normal_strength] * std::numbers::pi * r_b * r_b;
  c.initial_gap = 1e-7;
  return c;
}

HangingRun run_hanging_pairs(const HangingPairs& c) {
  System s = one_material(kSoil, c.interaction, c.model, Vec3::Zero());
  const double volume = 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3);
  const double pitch = 4.0 * kRadius;
  const int pairs = int(c.ratios.size());
  for (int k = 0; k < pairs; ++k) {
    const Vec3 top(pitch * (k % c.columns), pitch * (k / c.columns), 0.0);
    const double density = c.ratios[k] * c.edge_force / (kGravity * volume);
    s.particles.add_sphere(top, Vec3::Zero(), Vec3::Zero(), kRadius, kSoil.density, 0, true);  // id 2k
    s.particles.add_sphere(top - Vec3(0, 0, 2.0 * kRadius + c.initial_gap), Vec3::Zero(), Vec3::Zero(), kRadius,
                           density, 0, false);  // id 2k + 1
  }
  set_step_factor(s, 0.2);
  s.settings.watchdog.max_speed = 5.0;
  Simulation sim(std::move(s));
  const double dt = sim.system().settings.time_step;
  const std::int64_t steps = std::llround((c.settle + c.ramp + c.hold) / dt);
  HangingRun out;
  for (; out.steps < steps; ++out.steps) {
    const double t = sim.system().time;
    sim.system().settings.gravity = Vec3(0, 0, -kGravity * std::clamp((t - c.settle) / c.ramp, 0.0, 1.0));
    if (!sim.step()) break;
    if (out.steps % 100 == 0) out.finite = out.finite && state_finite(sim.system());
  }
  out.finite = out.finite && state_finite(sim.system());
  out.status = sim.status();
  const ParticleStore& P = sim.system().particles;
  std::vector<int> index_of_id(P.size());
  for (int i = 0; i < P.size(); ++i) index_of_id[P.id[i]] = i;
  for (int k = 0; k < pairs; ++k) {
    const int top = index_of_id[2 * k], hung = index_of_id[2 * k + 1];
    const double drop = P.position(2, top) - 2.0 * kRadius - c.initial_gap - P.position(2, hung);
    out.released.push_back(drop > 0.05 * kRadius);
    out.speed.push_back(P.velocity.col(hung).norm());
  }
  out.particles = P.size();
  out.broken_bonds = sim.system().broken_bonds;
  return out;
}

}  // namespace demcal::hard_cases
