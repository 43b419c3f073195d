// Multi-rate integration (r-RESPA, SimulationSettings::substeps): the stiff material's own pairs are
// integrated in inner steps, everything else at the outer step.
//  - A soft disc hitting a stiffly bonded dimer head on rebounds as from a rigid body of the dimer's
//    mass (closed form), with the outer step set by the soft contact alone, and matches the single-rate
//    run at the bond's step.
//  - Seed 002's bonded HDPE ring, pinched by point loads applied at the outer step, deflects as a thin
//    elastic ring and as the single-rate ring does.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kernel/scenes/lining_ring.hpp"
#include "tests/kernel/kernel_test_support.hpp"
#include "tests/kernel/pinched_ring.hpp"
#include "kernel/contact/models.hpp"

namespace demcal {
namespace {

const contact::ModelChoice kLinearBonded = contact::combination<contact::normal::LinearSpringDashpot,
                                                                contact::tangential::LinearSpringCoulomb,
                                                                contact::adhesion::Bonded>();

struct Rebound {
  double soft, dimer;  // final x velocities [m/s]
  double momentum_error;  // |p_after - p_before| / p_before
  std::int64_t outer_steps;
};

// Discs of radius 5 mm, one density. The soft disc (E 1 MPa, contact k ~ 7.9e3 N/m) meets a dimer bonded
// with k_b = S_n A ~ 8e7 N/m: 10^4 times stiffer, so the collision (~13 ms) sees the dimer as rigid
// (its internal period is ~100 times shorter). Elastic: restitution 1, no friction.
Rebound dimer_collision(int substeps) {
  const double r = 0.005, rho = 2550.0, v0 = 1.0;
  System s;
  s.model = kLinearBonded;
  s.settings.gravity = Vec3::Zero();
  s.settings.dimension = 2;
  s.settings.sort_every = 1;  // re-sort on every rebuild: the substepped forces must follow their discs
  const int soft = s.materials.add_material({"soft", rho, 1e6, 0.3});
  const int stiff = s.materials.add_material({"stiff", rho, 1e10, 0.3});
  Interaction contact;
  contact.set(contact::param::restitution, 1.0);
  contact.set(contact::param::friction, 0.0);
  s.materials.set_interaction(soft, soft, contact);
  s.materials.set_interaction(soft, stiff, contact);
  Interaction bond = contact;
  bond.set(contact::param::bond_radius_ratio, 0.5);
  bond.set(contact::param::bond_normal_stiffness, 1.6e10);
  bond.set(contact::param::bond_shear_stiffness, 1.6e10);
  bond.set(contact::param::bond_normal_strength, 1e15);
  bond.set(contact::param::bond_shear_strength, 1e15);
  bond.set(contact::param::bond_gap, 1e-6);
  s.materials.set_interaction(stiff, stiff, bond);
  s.particles.add_disc(Vec3(0.0, 0, 0), Vec3::Zero(), Vec3::Zero(), r, rho, stiff, false);
  s.particles.add_disc(Vec3(2 * r, 0, 0), Vec3::Zero(), Vec3::Zero(), r, rho, stiff, false);
  s.particles.add_disc(Vec3(-6 * r, 0, 0), Vec3(v0, 0, 0), Vec3::Zero(), r, rho, soft, false);
  s.settings.substep_material = stiff;  // its own contacts count as inner (CriticalStep::bonds)
  const CriticalStep crit = critical_time_step(s);
  EXPECT_LT(crit.bonds, 0.05 * crit.contacts) << "the bond must be the stiff part";
  if (substeps > 1) {
    s.settings.substeps = substeps;
    s.settings.time_step = 0.05 * crit.contacts;
  } else {
    s.settings.time_step = 0.05 * crit.seconds;
  }
  const double m = s.particles.mass[0];
  Simulation sim(std::move(s));
  const double duration = 0.06;  // 20 mm of approach at 1 m/s, ~13 ms of contact, then apart
  const auto steps = std::int64_t(duration / sim.system().settings.time_step);
  EXPECT_EQ(sim.run(steps), steps) << sim.status().reason;
  EXPECT_EQ(sim.system().broken_bonds, 0);
  const ParticleStore& P = sim.system().particles;
  Rebound out{0, 0, 0, steps};
  double p = 0.0;
  for (int i = 0; i < P.size(); ++i) {
    p += P.mass[i] * P.velocity(0, i);
    if (P.material[i] == soft) out.soft = P.velocity(0, i);
    else out.dimer += 0.5 * P.velocity(0, i);
  }
  out.momentum_error = std::abs(p - m * v0) / (m * v0);
  return out;
}

TEST(MultiRate, SoftDiscReboundsFromAStiffBondedDimerAsFromARigidBody) {
  // Rigid dimer of mass 2m: v_soft = (m - 2m) / 3m v0 = -v0 / 3, v_dimer = 2m / 3m v0 = 2 v0 / 3.
  // Tolerance 1 %: the dimer's internal vibration takes ~(T_bond / T_contact)^2 ~ 1e-4 of the energy;
  // the 5 % outer step resolves the contact to ~0.1 %.
  const Rebound single = dimer_collision(1);
  const int substeps = 50;  // inner step = outer / 50, below 0.05 x the bond's critical step
  const Rebound multi = dimer_collision(substeps);
  for (const Rebound& r : {single, multi}) {
    EXPECT_NEAR(r.soft, -1.0 / 3.0, 0.01 / 3.0);
    EXPECT_NEAR(r.dimer, 2.0 / 3.0, 0.02 / 3.0);
    EXPECT_LT(r.momentum_error, 1e-12);  // pairwise forces and impulses: exact to round-off
  }
  EXPECT_NEAR(multi.soft, single.soft, 2e-3);
  EXPECT_NEAR(multi.dimer, single.dimer, 2e-3);
  // The point: the outer steps are set by the soft contact, tens of times fewer than the single rate's.
  EXPECT_LT(multi.outer_steps * 10, single.outer_steps);
}

TEST(MultiRate, RingPinchedAtTheOuterStepDeflectsAsAThinElasticRing) {
  // Thin-ring theory (Roark): -0.1488 and +0.1366 F R^3 / EI, within 10 %; and within 2 % of
  // the single-rate ring (the loads enter 20 times less often, an O(dt) lag on a ramp of 5 periods).
  double scale = 0.0;
  const Vec3 single = testing::pinched_ring(1, scale);
  const Vec3 multi = testing::pinched_ring(20, scale);
  EXPECT_NEAR(-multi.x() / (0.1488 * scale), 1.0, 0.10);
  EXPECT_NEAR(multi.y() / (0.1366 * scale), 1.0, 0.10);
  EXPECT_NEAR(multi.x() / single.x(), 1.0, 0.02);
  EXPECT_NEAR(multi.y() / single.y(), 1.0, 0.02);
}

}  // namespace
}  // namespace demcal
