// JKR and bonds at the edge of pull-off and breakage. 2025 pairs, each a fixed sphere (r = 1 mm) with
// a free one hanging under it, loaded by its own weight; gravity ramps from 0 to 9.81 m/s^2 over
// 40 ms (hundreds of contact periods, so the load is quasi-static) and then holds for 10 ms. The
// densities are chosen so that the final weight W spans 0.8 to 1.2 x the edge load F_edge:
//   jkr:    F_edge = the pull-off force 1.5 pi gamma R* (force control), R* = r / 2;
//   bonded: F_edge = sigma_max A, A = pi R_B^2 (pure tension: the sphere hangs straight down).
// Expected: stable, no NaN, every sphere with W <= 0.97 F_edge still held and every one with
// W >= 1.03 F_edge released (fallen away), i.e. the edge sits where the theory puts it.
// The JKR spheres start at the unloaded equilibrium overlap delta_0 = a_0^2 / (3 R*),
// a_0^3 = 9 pi gamma R*^2 / (2 E*): started at delta = 0 they would be pulled in by 8/9 of the
// pull-off force, and the rebound of that jump-in throws them past the separation gap.
#include <cmath>
#include <numbers>

#include "bench/stress_cases.hpp"
#include "bench/stress_support.hpp"
#include "kernel/contact/models.hpp"

namespace demcal::bench {

namespace {

constexpr int kPairsPerSide = 45;
constexpr double kRadius = 0.001;          // [m]
constexpr double kGravity = 9.81;          // [m/s^2], reached at the end of the ramp
constexpr double kSettle = 0.002, kRamp = 0.040, kHold = 0.010;  // [s]

double ratio_of_pair(int k) { return 0.8 + 0.4 * k / double(kPairsPerSide * kPairsPerSide - 1); }

// initial_gap: surface gap of each hanging sphere at the start, negative for an overlap [m].
StressResult run_hanging_pairs(const contact::ModelChoice& model, const Interaction& in, double edge_force,
                               double initial_gap, const std::string& what) {
  const Material soil{"soil", 2600.0, 30e6, 0.3};
  System s = one_material(soil, in, model, Vec3::Zero());
  const double volume = 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3);
  const double pitch = 4.0 * kRadius;
  const int pairs = kPairsPerSide * kPairsPerSide;
  for (int k = 0; k < pairs; ++k) {
    const Vec3 top(pitch * (k % kPairsPerSide), pitch * (k / kPairsPerSide), 0.0);
    const double density = ratio_of_pair(k) * edge_force / (kGravity * volume);
    s.particles.add_sphere(top, Vec3::Zero(), Vec3::Zero(), kRadius, 2600.0, 0, true);  // id 2k
    s.particles.add_sphere(top - Vec3(0, 0, 2.0 * kRadius + initial_gap), Vec3::Zero(), Vec3::Zero(), kRadius, density,
                           0, false);  // id 2k + 1
  }
  set_step_factor(s, 0.2);
  s.settings.watchdog.max_speed = 5.0;  // gravity starts at 0, so the automatic limit would be 1 m/s
  Simulation sim(std::move(s));
  const double dt = sim.system().settings.time_step;
  const std::int64_t steps = std::llround((kSettle + kRamp + kHold) / dt);
  std::int64_t done = 0;
  bool finite = true;
  for (; done < steps; ++done) {
    const double t = sim.system().time;
    sim.system().settings.gravity = Vec3(0, 0, -kGravity * std::clamp((t - kSettle) / kRamp, 0.0, 1.0));
    if (!sim.step()) break;
    if (done % 100 == 0) finite = finite && state_finite(sim.system());
  }
  finite = finite && state_finite(sim.system());
  const ParticleStore& P = sim.system().particles;
  std::vector<int> index_of_id(P.size());
  for (int i = 0; i < P.size(); ++i) index_of_id[P.id[i]] = i;
  double held_max = 0.0, released_min = 2.0, held_speed = 0.0;
  bool ordered = true;
  for (int k = 0; k < pairs; ++k) {
    const int top = index_of_id[2 * k], hung = index_of_id[2 * k + 1];
    const double drop = P.position(2, top) - 2.0 * kRadius - initial_gap - P.position(2, hung);
    const bool released = drop > 0.05 * kRadius;
    const double ratio = ratio_of_pair(k);
    if (released) released_min = std::min(released_min, ratio);
    else {
      held_max = std::max(held_max, ratio);
      held_speed = std::max(held_speed, P.velocity.col(hung).norm());
    }
    if ((ratio <= 0.97 && released) || (ratio >= 1.03 && !released)) ordered = false;
  }
  StressResult out;
  record_run(sim, done, out);
  out.energy_figure = released_min;
  out.energy_measure = "W / F_edge of the lightest released sphere (theory: 1)";
  out.detail = what + ": heaviest held W/F = " + format_number(held_max, 4) + ", lightest released W/F = " +
               format_number(released_min, 4) + ", fastest held sphere " + format_number(held_speed) + " m/s";
  if (model.adhesion == contact::choice_of<contact::adhesion::Bonded>())
    out.detail += ", " + std::to_string(sim.system().broken_bonds) + " bonds broken";
  out.pass = sim.status().stable && finite && ordered;
  return out;
}

}  // namespace

StressResult stress_jkr_pull_off(const StressOptions&) {
  Interaction in;
  in.set(contact::param::restitution, 0.5);
  in.set(contact::param::friction, 0.3);
  in.set(contact::param::surface_energy, 0.05);  // [J/m^2]: pull-off 0.12 mN, about the weight of a 1 mm sphere of soil
  const double r_eff = 0.5 * kRadius;
  const Material soil{"soil", 2600.0, 30e6, 0.3};
  const double e_star = soil.young / (2.0 * (1.0 - soil.poisson * soil.poisson));
  const double a_0 = std::cbrt(9.0 * std::numbers::pi * in[contact::param::surface_energy] * r_eff * r_eff / (2.0 * e_star));
  const double delta_0 = a_0 * a_0 / (3.0 * r_eff);
  return run_hanging_pairs({contact::choice_of<contact::normal::Hertz>(), contact::choice_of<contact::tangential::Mindlin>(), contact::choice_of<contact::adhesion::Jkr>(),
                            contact::choice_of<contact::rolling::None>()},
                           in, 1.5 * std::numbers::pi * in[contact::param::surface_energy] * r_eff, -delta_0, "jkr");
}

StressResult stress_bond_breakage(const StressOptions&) {
  Interaction in;
  in.set(contact::param::restitution, 0.5);
  in.set(contact::param::friction, 0.3);
  in.set(contact::param::bond_radius_ratio, 0.5);
  in.set(contact::param::bond_normal_stiffness, 30e6 / (2.0 * kRadius));  // E / (bond length) [N/m^3]
  in.set(contact::param::bond_shear_stiffness, in[contact::param::bond_normal_stiffness] / 2.6);
  in.set(contact::param::bond_normal_strength, 150.0);  // [Pa]: a weak, moist-soil-like bond that a 1 mm sphere's weight can break
  in.set(contact::param::bond_shear_strength, 1e9);     // shear is not what this case tests
  in.set(contact::param::bond_gap, 1e-5);
  in.set(contact::param::bond_time, 0.0);
  const double r_b = in[contact::param::bond_radius_ratio] * kRadius;
  return run_hanging_pairs({contact::choice_of<contact::normal::Hertz>(), contact::choice_of<contact::tangential::Mindlin>(), contact::choice_of<contact::adhesion::Bonded>(),
                            contact::choice_of<contact::rolling::None>()},
                           in, in[contact::param::bond_normal_strength] * std::numbers::pi * r_b * r_b, 1e-7, "bonded");
}

}  // namespace demcal::bench
