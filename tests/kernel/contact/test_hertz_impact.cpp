// Head-on Hertz impacts against closed-form theory (Johnson, Contact Mechanics, sec. 11.4):
//   delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5),  F_max = 4/3 E* sqrt(R*) delta_max^(3/2),
//   t_c = 2.94328 delta_max / v.
// Tolerance 1 %: the step is 1 % of the Rayleigh time (~600 steps per contact) and the start and
// end of contact are found by interpolating the overlap between steps, so the discretisation error
// is ~0.1 %.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/kernel/kernel_test_support.hpp"
#include "kernel/contact/models.hpp"

namespace demcal {
namespace {

using testing::kGlass;

struct ImpactRecord {
  double duration = 0.0, max_overlap = 0.0, max_force = 0.0;
  double energy_before = 0.0, energy_after = 0.0, worst_energy_error = 0.0;
};

// Energy stored in a Hertz contact: 2/5 * 4/3 E* sqrt(R*) delta^(5/2).
double hertz_energy(double e_star, double r_eff, double delta) {
  return delta > 0 ? 0.4 * (4.0 / 3.0) * e_star * std::sqrt(r_eff) * std::pow(delta, 2.5) : 0.0;
}

ImpactRecord run_impact(Simulation& sim, double e_star, double r_eff, const std::function<double()>& overlap,
                        const std::function<double()>& normal_force) {
  ImpactRecord rec;
  rec.energy_before = sim.kinetic_energy();
  double prev = overlap(), prev_t = sim.system().time;
  double t_start = -1.0;
  for (int k = 0; k < 200000; ++k) {
    EXPECT_TRUE(sim.step()) << sim.status().reason;
    const double d = overlap(), t = sim.system().time;
    if (prev <= 0.0 && d > 0.0) t_start = prev_t + (t - prev_t) * (-prev) / (d - prev);
    if (d > 0.0) {
      rec.max_overlap = std::max(rec.max_overlap, d);
      rec.max_force = std::max(rec.max_force, normal_force());
      const double total = sim.kinetic_energy() + hertz_energy(e_star, r_eff, d);
      rec.worst_energy_error = std::max(rec.worst_energy_error, std::abs(total / rec.energy_before - 1.0));
    }
    if (prev > 0.0 && d <= 0.0 && t_start >= 0.0) {
      rec.duration = prev_t + (t - prev_t) * prev / (prev - d) - t_start;
      for (int extra = 0; extra < 5; ++extra) sim.step();
      break;
    }
    prev = d;
    prev_t = t;
  }
  rec.energy_after = sim.kinetic_energy();
  return rec;
}

Interaction elastic() {
  Interaction in;
  in.set(contact::param::restitution, 1.0);
  in.set(contact::param::friction, 0.3);
  return in;
}

void expect_hertz(const ImpactRecord& rec, double m_eff, double r_eff, double e_star, double v) {
  const double d_max = std::pow(15.0 * m_eff * v * v / (16.0 * e_star * std::sqrt(r_eff)), 0.4);
  const double f_max = 4.0 / 3.0 * e_star * std::sqrt(r_eff) * std::pow(d_max, 1.5);
  const double t_c = 2.94328 * d_max / v;
  EXPECT_NEAR(rec.max_overlap / d_max, 1.0, 0.01);
  EXPECT_NEAR(rec.max_force / f_max, 1.0, 0.01);
  EXPECT_NEAR(rec.duration / t_c, 1.0, 0.01);
  // Velocity Verlet is symplectic: after the contact the kinetic energy returns to its initial value
  // up to the error of the force law's non-smooth start (delta^1.5), well below 1e-6.
  EXPECT_LT(std::abs(rec.energy_after / rec.energy_before - 1.0), 1e-6);
  // During the contact, kinetic + elastic energy stays within the O(dt^2) shadow-energy band.
  EXPECT_LT(rec.worst_energy_error, 1e-4);
}

TEST(HertzImpact, TwoSpheresHeadOnMatchTheory) {
  System s = testing::one_material_system(kGlass, elastic(), {});
  const double r = 0.005, v = 0.5;  // each sphere at v/2 towards the other
  s.particles.add_sphere(Vec3(-r - 1e-5, 0, 0), Vec3(v / 2, 0, 0), Vec3::Zero(), r, kGlass.density, 0, false);
  s.particles.add_sphere(Vec3(r + 1e-5, 0, 0), Vec3(-v / 2, 0, 0), Vec3::Zero(), r, kGlass.density, 0, false);
  testing::set_step(s, 0.01);
  const double m = s.particles.mass[0];
  const double e_star = kGlass.young / (2.0 * (1.0 - kGlass.poisson * kGlass.poisson));
  Simulation sim(std::move(s));
  sim.keep_pair_forces(true);  // read after each step
  auto overlap = [&] {
    const auto& P = sim.system().particles;
    return P.radius[0] + P.radius[1] - (P.position.col(0) - P.position.col(1)).norm();
  };
  auto force = [&] { return sim.system().pairs.normal_force.empty() ? 0.0 : sim.system().pairs.normal_force[0]; };
  const ImpactRecord rec = run_impact(sim, e_star, r / 2, overlap, force);
  expect_hertz(rec, m / 2, r / 2, e_star, v);
}

TEST(HertzImpact, SphereOnWallMatchesTheory) {
  System s = testing::one_material_system(kGlass, elastic(), {});
  testing::add_plane(s, Vec3::Zero(), Vec3::UnitZ());
  const double r = 0.004, v = 0.8;
  s.particles.add_sphere(Vec3(0, 0, r + 1e-5), Vec3(0, 0, -v), Vec3::Zero(), r, kGlass.density, 0, false);
  testing::set_step(s, 0.01);
  const double m = s.particles.mass[0];
  // Sphere against a flat wall of the same material: R* = r, m* = m, E* = E / (2 (1 - nu^2)).
  const double e_star = kGlass.young / (2.0 * (1.0 - kGlass.poisson * kGlass.poisson));
  Simulation sim(std::move(s));
  auto overlap = [&] { return sim.system().particles.radius[0] - sim.system().particles.position(2, 0); };
  auto force = [&] { return -sim.system().walls[0].force.z(); };
  const ImpactRecord rec = run_impact(sim, e_star, r, overlap, force);
  expect_hertz(rec, m, r, e_star, v);
}

}  // namespace
}  // namespace demcal
