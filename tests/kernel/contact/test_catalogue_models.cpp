// The catalogue beyond the first models, against closed forms:
//  - Walton-Braun: restitution sqrt(k1/k2) within 1 %, residual overlap delta_max (1 - e^2).
//  - JKR: pull-off 1.5 pi gamma R* within 1 %, separation at delta_c, zero-load equilibrium overlap.
//  - coulomb: a sliding sphere decelerates at mu g and ends rolling at 5/7 v0.
//  - constant and linear_cohesion: the force laws themselves.
//  - epsd: a rolling sphere stops at the distance its rolling limit predicts; a sphere on a slope below
//    the rolling-resistance angle stays.
//  - the combination rule and the registry's count.
#include <gtest/gtest.h>

#include <random>

#include <cmath>
#include <numbers>

#include "kernel/contact/adhesion/constant.hpp"
#include "kernel/contact/adhesion/jkr.hpp"
#include "kernel/contact/adhesion/linear_cohesion.hpp"
#include "kernel/contact/normal/hysteretic_linear_spring.hpp"
#include "kernel/contact/registry.hpp"
#include "kernel/contact/tangential/mindlin_deresiewicz.hpp"
#include "tests/kernel/kernel_test_support.hpp"
#include "kernel/contact/models.hpp"

namespace demcal {
namespace {

using contact::AdhesionChoice;
using contact::NormalChoice;
using contact::RollingChoice;
using contact::TangentialChoice;

constexpr double kPi = std::numbers::pi;

TEST(WaltonBraun, RestitutionIsSqrtOfStiffnessRatioAndLeavesResidualOverlap) {
  for (double e : {0.2, 0.5, 0.8}) {
    Interaction in;
    in.set(contact::param::restitution, e);
    in.set(contact::param::friction, 0.3);
    in.set(contact::param::normal_stiffness, 1e5);
    System s = testing::one_material_system(testing::kGlass, in,
                                            contact::combination<contact::normal::HystereticLinearSpring,
                                                                 contact::tangential::LinearSpringCoulomb>());
    const double r = 0.005, v = 0.5;
    s.particles.add_sphere(Vec3(-r - 1e-6, 0, 0), Vec3(v / 2, 0, 0), Vec3::Zero(), r, 2500.0, 0, false);
    s.particles.add_sphere(Vec3(r + 1e-6, 0, 0), Vec3(-v / 2, 0, 0), Vec3::Zero(), r, 2500.0, 0, false);
    testing::set_step(s, 0.01);
    Simulation sim(std::move(s));
    sim.keep_pair_forces(true);  // read after each step
    double max_overlap = 0.0, zero_force_overlap = -1.0;
    bool touched = false;
    for (int k = 0; k < 1'000'000; ++k) {
      sim.step();
      const auto& P = sim.system().particles;
      const double overlap = 2 * r - (P.position.col(0) - P.position.col(1)).norm();
      max_overlap = std::max(max_overlap, overlap);
      if (overlap > 0) touched = true;
      // The first step of unloading with zero force: the residual (plastic) overlap.
      if (touched && zero_force_overlap < 0 && overlap < max_overlap && sim.system().pairs.normal_force[0] == 0.0)
        zero_force_overlap = overlap;
      if (touched && overlap < -1e-7) break;
    }
    const auto& P = sim.system().particles;
    const int a = P.id[0] == 0 ? 0 : 1, b = 1 - a;
    EXPECT_NEAR((P.velocity(0, b) - P.velocity(0, a)) / v / e, 1.0, 0.01) << "e " << e;
    // Step-level resolution of where the force reaches zero: within 2 % of delta_max (1 - e^2).
    EXPECT_NEAR(zero_force_overlap / (max_overlap * (1 - e * e)), 1.0, 0.02) << "e " << e;
  }
}

contact::adhesion::Jkr::Params jkr_params() { return {1e7, 0.05}; }  // E* = 10 MPa, gamma = 0.05 J/m^2

TEST(Jkr, ForceLawPullOffSeparationAndEquilibrium) {
  using contact::adhesion::Jkr;
  const auto p = jkr_params();
  const double r = 0.0025;
  // Pull-off: the most attractive force along the stable branch a >= a_c, found by scanning.
  double most = 0.0;
  const double a_c = Jkr::separation_radius(p, r);
  for (int k = 0; k <= 200000; ++k) {
    const double a = a_c * (1.0 + 4.0 * k / 200000.0);
    most = std::min(most, Jkr::force_of(p, r, a));
  }
  EXPECT_NEAR(-most / (1.5 * kPi * p.gamma * r), 1.0, 1e-6);
  // delta_c is where the stable branch ends (d delta / da = 0) and equals -3 a_c^2 / R*.
  EXPECT_NEAR(Jkr::overlap_of(p, r, a_c) / (-Jkr::reach(p, r)), 1.0, 1e-12);
  EXPECT_LT(Jkr::overlap_of(p, r, a_c * 1.001), Jkr::overlap_of(p, r, a_c * 1.01));
  EXPECT_LT(Jkr::overlap_of(p, r, a_c * 1.001), Jkr::overlap_of(p, r, a_c * 0.99));
  // Zero load: a_0^3 = 9 pi gamma R*^2 / (2 E*).
  const double a0 = std::cbrt(9 * kPi * p.gamma * r * r / (2 * p.e_star));
  EXPECT_NEAR(Jkr::force_of(p, r, a0) / (1.5 * kPi * p.gamma * r), 0.0, 1e-9);
  // contact_radius inverts overlap_of on the stable branch.
  for (double a : {1.01 * a_c, a0, 10 * a0}) EXPECT_NEAR(Jkr::contact_radius(p, r, Jkr::overlap_of(p, r, a)) / a, 1.0, 1e-9);
}

// The closed-form contact radius over the range a DEM bed spans (E* 0.1-1000 MPa, gamma 1e-4-10 J/m^2,
// R* 10 um-0.1 m, a from just past a_c to 1000 a_c): it inverts overlap_of to 1e-12 from 1.01 a_c up.
// Nearer a_c the inversion is ill-conditioned (d delta / da = 0 there: an overlap known to rounding
// fixes a only to its square root), so 1e-6 a_c past a_c it is held to 1e-8.
TEST(Jkr, ClosedFormContactRadiusInvertsTheOverlapEverywhereOnTheStableBranch) {
  using contact::adhesion::Jkr;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst_far = 0.0, worst_near = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const Jkr::Params p{std::pow(10.0, 5.0 + 4.0 * unit(rng)), std::pow(10.0, -4.0 + 5.0 * unit(rng))};
    const double r = std::pow(10.0, -5.0 + 4.0 * unit(rng));
    const double a_c = Jkr::separation_radius(p, r);
    const double far = a_c * (1.01 + 1000.0 * unit(rng)), near = a_c * (1.0 + 1e-6);
    worst_far = std::max(worst_far, std::abs(Jkr::contact_radius(p, r, Jkr::overlap_of(p, r, far)) / far - 1.0));
    worst_near = std::max(worst_near, std::abs(Jkr::contact_radius(p, r, Jkr::overlap_of(p, r, near)) / near - 1.0));
  }
  EXPECT_LT(worst_far, 1e-12);
  EXPECT_LT(worst_near, 1e-8);
}

// Two spheres with JKR pulled apart slowly at constant speed: the largest attraction is the pull-off
// force, and the pair lets go at delta_c.
TEST(Jkr, PairPulledApartSlowlyPullsOffAndSeparatesAtDeltaC) {
  const Material soft{"soft", 2500.0, 1e7, 0.3};
  Interaction in;
  in.set(contact::param::restitution, 1.0);  // no dashpot: a quasi-static pull measures the JKR law alone
  in.set(contact::param::friction, 0.3);
  in.set(contact::param::surface_energy, 0.05);
  System s = testing::one_material_system(soft, in, contact::combination<contact::normal::Hertz,
                                                                         contact::tangential::Mindlin,
                                                                         contact::adhesion::Jkr>());
  const double r = 0.005, speed = 1e-4;  // slow: inertia negligible against the pull-off
  // Start at the zero-load equilibrium overlap, then pull: one sphere fixed, the other moved at `speed`.
  const double r_eff = r / 2;
  const double e_star = soft.young / (2 * (1 - soft.poisson * soft.poisson));
  const contact::adhesion::Jkr::Params p{e_star, in[contact::param::surface_energy]};
  const double a0 = std::cbrt(9 * kPi * p.gamma * r_eff * r_eff / (2 * e_star));
  const double d0 = contact::adhesion::Jkr::overlap_of(p, r_eff, a0);
  s.particles.add_sphere(Vec3(0, 0, 0), Vec3::Zero(), Vec3::Zero(), r, 2500.0, 0, true);
  s.particles.add_sphere(Vec3(2 * r - d0, 0, 0), Vec3(speed, 0, 0), Vec3::Zero(), r, 2500.0, 0, false);
  testing::set_step(s, 0.2);
  Simulation sim(std::move(s));
  sim.keep_pair_forces(true);  // read after each step
  double most = 0.0, last_overlap_in_contact = 1.0;
  auto& sys = sim.system();
  const int mover = sim.index_of(1);
  EXPECT_NEAR(sys.pairs.normal_force[0] / (1.5 * kPi * p.gamma * r_eff), 0.0, 1e-3);  // equilibrium at start
  for (int k = 0; k < 200000; ++k) {
    sys.particles.velocity(0, mover) = speed;  // prescribed pull
    sys.particles.force.col(mover).setZero();
    if (!sim.step()) break;
    const auto& P = sys.particles;
    const double overlap = 2 * r - (P.position.col(0) - P.position.col(1)).norm();
    if (!sys.pairs.touching.empty() && sys.pairs.touching[0]) {
      most = std::min(most, sys.pairs.normal_force[0]);
      last_overlap_in_contact = overlap;
    } else if (overlap < 0) {
      break;
    }
  }
  EXPECT_NEAR(-most / (1.5 * kPi * p.gamma * r_eff), 1.0, 0.01);
  // Let go within one step's travel of delta_c.
  EXPECT_NEAR(last_overlap_in_contact, -contact::adhesion::Jkr::reach(p, r_eff), speed * sys.settings.time_step * 2);
}

TEST(SimpleAdhesion, ConstantAndLinearCohesionForceLaws) {
  const contact::AdhesionInput in{2e-6, 0.004, 0.3, 0.35, 0.008, 0.008};
  const auto c = contact::adhesion::Constant::force({0.02}, in, nullptr);
  EXPECT_DOUBLE_EQ(c.force, -0.02);
  EXPECT_DOUBLE_EQ(c.friction_load, 0.35);
  const auto l = contact::adhesion::LinearCohesion::force({5e4}, in, nullptr);
  EXPECT_NEAR(l.force, -5e4 * kPi * 0.004 * 2e-6, 1e-15);
}

const Material kSoft{"soft", 2500.0, 1e8, 0.3};

Simulation sphere_on_plane(const Interaction& in, contact::ModelChoice model, const Vec3& v0, const Vec3& gravity) {
  System s = testing::one_material_system(kSoft, in, model, gravity);
  testing::add_plane(s, Vec3::Zero(), Vec3::UnitZ());
  const double r = 0.01, m = 2500.0 * 4.0 / 3.0 * kPi * r * r * r;
  const double e_star = kSoft.young / (2.0 * (1.0 - kSoft.poisson * kSoft.poisson));
  const double delta = std::pow(m * 9.81 / (4.0 / 3.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
  s.particles.add_sphere(Vec3(0, 0, r - delta), v0, Vec3::Zero(), r, 2500.0, 0, false);
  testing::set_step(s, 0.1);
  return Simulation(std::move(s));
}

TEST(CoulombFriction, SlidingSphereDeceleratesAtMuGAndRollsAtFiveSevenths) {
  Interaction in;
  in.set(contact::param::restitution, 0.3);
  in.set(contact::param::friction, 0.3);
  Simulation sim = sphere_on_plane(in, contact::combination<contact::normal::Hertz, contact::tangential::Coulomb>(), Vec3(1, 0, 0), Vec3(0, 0, -9.81));
  const double t_roll = 2.0 / (7.0 * 0.3 * 9.81);
  while (sim.system().time < 0.5 * t_roll) sim.step();
  EXPECT_NEAR((1.0 - sim.system().particles.velocity(0, 0)) / sim.system().time / (0.3 * 9.81), 1.0, 0.01);
  while (sim.system().time < 3 * t_roll) ASSERT_TRUE(sim.step()) << sim.status().reason;
  EXPECT_NEAR(sim.system().particles.velocity(0, 0) / (5.0 / 7.0), 1.0, 0.01);
}

TEST(Epsd, RollingSphereStopsAtTheDistanceOfItsRollingLimit) {
  // Rolling (no slip) from v1 at the plastic limit M = epsilon r |F_n| (wall: r_mean = r) decelerates at
  // 5/7 epsilon g, as constant_torque does at 5/7 mu_r g; the sphere starts already rolling.
  Interaction in;
  in.set(contact::param::restitution, 0.3);
  in.set(contact::param::friction, 0.5);
  in.set(contact::param::rolling_friction, 0.05);
  const double v1 = 0.5, r = 0.01;
  System s = testing::one_material_system(kSoft, in, contact::combination<contact::normal::Hertz,
                                                                          contact::tangential::Mindlin,
                                                                          contact::adhesion::None,
                                                                          contact::rolling::Epsd>(),
                                          Vec3(0, 0, -9.81));
  testing::add_plane(s, Vec3::Zero(), Vec3::UnitZ());
  const double m = 2500.0 * 4.0 / 3.0 * kPi * r * r * r;
  const double e_star = kSoft.young / (2.0 * (1.0 - kSoft.poisson * kSoft.poisson));
  const double delta = std::pow(m * 9.81 / (4.0 / 3.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
  s.particles.add_sphere(Vec3(0, 0, r - delta), Vec3(v1, 0, 0), Vec3(0, v1 / (r - delta / 2), 0), r, 2500.0, 0, false);
  testing::set_step(s, 0.1);
  Simulation sim(std::move(s));
  const double expected = v1 * v1 / (2.0 * 5.0 / 7.0 * 0.05 * 9.81);
  double stop = -1.0;
  while (sim.system().time < 10.0) {
    ASSERT_TRUE(sim.step()) << sim.status().reason;
    if (sim.system().particles.velocity(0, 0) <= 1e-4) {
      stop = sim.system().particles.position(0, 0);
      break;
    }
  }
  ASSERT_GT(stop, 0.0);
  // 2 %: the spring's elastic windup at the start and the rolling lever r - delta/2 against r.
  EXPECT_NEAR(stop / expected, 1.0, 0.02);
}

// Where a sphere on a slope tilted by `theta_deg` (gravity tilted instead of the plane; static friction
// 0.8, rolling resistance 0.1 of rolling model R) has rolled to after 1 s [m].
template <class Rolling>
double slope_drift(double theta_deg) {
  Interaction in;
  in.set(contact::param::restitution, 0.3);
  in.set(contact::param::friction, 0.8);
  in.set(contact::param::rolling_friction, 0.1);
  const double th = theta_deg * kPi / 180.0;
  const Vec3 g(9.81 * std::sin(th), 0, -9.81 * std::cos(th));
  Simulation sim = sphere_on_plane(
      in, contact::combination<contact::normal::Hertz, contact::tangential::Mindlin, contact::adhesion::None, Rolling>(),
      Vec3::Zero(), g);
  while (sim.system().time < 1.0) EXPECT_TRUE(sim.step());
  return sim.system().particles.position(0, 0);
}

TEST(Epsd, SphereOnSlopeBelowRollingResistanceAngleStays) {
  // On a slope theta with static friction, rolling starts only if tan(theta) > epsilon r_mean / r = epsilon
  // (torque balance about the contact). epsilon = 0.1 holds at 4 deg (tan = 0.07), not at 8 deg.
  EXPECT_LT(std::abs(slope_drift<contact::rolling::Epsd>(4.0)), 1e-4);
  EXPECT_GT(slope_drift<contact::rolling::Epsd>(8.0), 0.05);
}

TEST(Epsd, SpinOfASpherePinchedBetweenTwoPlatesDiesOutUnderTheStiffnessCap) {
  // A 6 mm sphere (E = 50 MPa, as in the direct shear box) pressed between a floor and a ceiling at 2 %
  // of its radius on each, no friction, spun about a horizontal axis at 1 rad/s, at the scenes' step
  // (20 % of Rayleigh). With rolling_stiffness_cap 0.1 the two rolling spring-dashpots (damping ratio
  // 0.3) bring the spin to rest: after 2 000 steps (some 140 of the capped springs' periods) it is
  // below 1e-3 of the start. Without the cap, at rolling_stiffness_factor 50 the springs are 14 times
  // stiffer in frequency than the normal contact, omega dt = 2.7 for the pair, past the explicit step's
  // limit of 2: the spin grows (measured: to 4.4 rad/s) until the springs go plastic and chatter.
  auto spin_after = [](double cap) {
    const Material soft{"soft", 2650.0, 5e7, 0.3};
    Interaction in;
    in.set(contact::param::restitution, 0.3);
    in.set(contact::param::friction, 0.0);
    in.set(contact::param::rolling_friction, 0.15);
    in.set(contact::param::rolling_stiffness_cap, cap);
    const double r = 0.003, delta = 0.02 * r;
    System s = testing::one_material_system(soft, in, contact::combination<contact::normal::Hertz, contact::tangential::Mindlin,
                                                                            contact::adhesion::None, contact::rolling::Epsd>());
    testing::add_plane(s, Vec3::Zero(), Vec3::UnitZ());
    testing::add_plane(s, Vec3(0, 0, 2.0 * (r - delta)), -Vec3::UnitZ(), "ceiling");
    s.particles.add_sphere(Vec3(0, 0, r - delta), Vec3::Zero(), Vec3(1.0, 0, 0), r, soft.density, 0, false);
    testing::set_step(s, 0.2);
    Simulation sim(std::move(s));
    for (int k = 0; k < 2000; ++k) EXPECT_TRUE(sim.step()) << sim.status().reason;
    return sim.system().particles.angular_velocity.col(0).norm();
  };
  EXPECT_LT(spin_after(0.1), 1e-3);
  EXPECT_GT(spin_after(0.0), 1.0);  // the uncapped spring's instability, kept as the default (epsd.hpp)
}

TEST(ConstantTorque, SphereOnSlopeBelowRollingResistanceAngleStays) {
  // The same slope for constant_torque: against a wall R* = r, so rolling starts only if tan(theta) >
  // mu_r. mu_r = 0.1 holds at 4 deg and not at 8; "holds" is the epsd test's bound (0.1 mm in 1 s, a
  // fraction 1e-2 of the radius).
  EXPECT_LT(std::abs(slope_drift<contact::rolling::ConstantTorque>(4.0)), 1e-4) << "crept at 4 deg";
  EXPECT_GT(slope_drift<contact::rolling::ConstantTorque>(8.0), 0.05);
}

TEST(Combinations, MindlinAndJkrNeedHertzAndTheRestAreValid) {
  EXPECT_EQ(contact::invalid_combination_reason(contact::combination<contact::normal::Hertz,
                                                                     contact::tangential::Mindlin,
                                                                     contact::adhesion::Jkr>()), "");
  EXPECT_NE(contact::invalid_combination_reason(contact::combination<contact::normal::LinearSpringDashpot,
                                                                     contact::tangential::Mindlin>()), "");
  EXPECT_NE(contact::invalid_combination_reason(contact::combination<contact::normal::HystereticLinearSpring,
                                                                     contact::tangential::Coulomb,
                                                                     contact::adhesion::Jkr>()), "");
  // hertz: 4 tangential x 6 adhesion; each linear normal: 2 tangential x 5 adhesion; all x 3 rolling.
  EXPECT_EQ(contact::valid_combinations().size(), size_t((24 + 10 + 10) * 3));
}

// Every valid combination runs a small drop without going unstable: each compiled loop is exercised.
TEST(Combinations, EveryValidCombinationRunsADrop) {
  for (const auto& c : contact::valid_combinations()) {
    Interaction in;
    in.set(contact::param::restitution, 0.5);
    in.set(contact::param::friction, 0.4);
    in.set(contact::param::rolling_friction, 0.05);
    in.set(contact::param::adhesion_force, 1e-4);
    in.set(contact::param::cohesion_energy_density, 1e3);
    in.set(contact::param::surface_energy, 0.01);
    in.set(contact::param::moisture_content, 0.01);
    System s = testing::one_material_system(kSoft, in, c, Vec3(0, 0, -9.81));
    testing::add_plane(s, Vec3::Zero(), Vec3::UnitZ());
    for (int k = 0; k < 4; ++k)
      s.particles.add_sphere(Vec3(0.003 * k, 0.001 * k, 0.0101 + 0.0205 * k), Vec3(0.1, 0, -0.2), Vec3::Zero(), 0.01, 2500.0, 0, false);
    testing::set_step(s, 0.2);
    Simulation sim(std::move(s));
    sim.run(3000);
    EXPECT_TRUE(sim.status().stable) << contact::describe(c) << ": " << sim.status().reason;
  }
}

}  // namespace
}  // namespace demcal

namespace demcal {
namespace {

// Mindlin-Deresiewicz at constant normal force N, pushed along x: against Mindlin's analytic curve
//   T(d) = mu N [1 - (1 - 16 G* a d / (3 mu N))^(3/2)]   (full slip at d = 3 mu N / (16 G* a)),
// within 2 % (the explicit increments lag the curve by O(step)); then a load-unload-reload loop
// dissipates energy (positive loop area).
TEST(MindlinDeresiewicz, MonotonicLoadingFollowsMindlinAndLoopsDissipate) {
  using contact::tangential::MindlinDeresiewicz;
  const MindlinDeresiewicz::Params p{1e9, 0.4, 0.0};  // no dashpot: the spring's own law
  const double N = 10.0, a = 1e-4, mu_n = p.friction * N;
  const double slip = 3.0 * mu_n / (16.0 * p.g_star * a);
  double h[MindlinDeresiewicz::kHistory] = {};
  const int steps = 20000;
  const double dt = 1e-6, v = slip / (steps * dt);
  auto push = [&](double velocity) {
    const contact::TangentialInput in{{velocity, 0, 0}, {0, 0, 1}, 1e-6, 1e-3, 1e-3, N, 0.0, a, dt, 0.0};
    return -MindlinDeresiewicz::force(p, in, h).x();  // force opposes the displacement
  };
  double d = 0.0, worst = 0.0;
  for (int k = 0; k < int(0.95 * steps); ++k) {
    const double t = push(v);
    d += v * dt;
    const double analytic = mu_n * (1.0 - std::pow(1.0 - 16.0 * p.g_star * a * d / (3.0 * mu_n), 1.5));
    if (d > 0.05 * slip) worst = std::max(worst, std::abs(t / analytic - 1.0));
  }
  EXPECT_LT(worst, 0.02);
  // Loop: back to -0.95 slip and forward again to +0.95 slip; the work done on the contact is positive.
  double work = 0.0, t = push(0.0);
  for (int k = 0; k < int(1.9 * steps); ++k) {
    const double t_next = push(-v);
    work += 0.5 * (t + t_next) * (-v * dt);
    t = t_next;
  }
  for (int k = 0; k < int(1.9 * steps); ++k) {
    const double t_next = push(v);
    work += 0.5 * (t + t_next) * (v * dt);
    t = t_next;
  }
  EXPECT_GT(work, 0.0);
}

// At a turning point the contact is stiffer on unloading (theta = 1) than it was on virgin loading
// just before (theta = (1 - T*/(mu N))^(1/3)), which is what makes the loop hysteretic.
TEST(MindlinDeresiewicz, UnloadingStartsStifferThanLoadingEnded) {
  using contact::tangential::MindlinDeresiewicz;
  const MindlinDeresiewicz::Params p{1e9, 0.4, 0.0};  // no dashpot: the spring's own law
  const double N = 10.0, a = 1e-4, dt = 1e-6, v = 1e-3;
  double h[MindlinDeresiewicz::kHistory] = {};
  auto push = [&](double velocity) {
    const contact::TangentialInput in{{velocity, 0, 0}, {0, 0, 1}, 1e-6, 1e-3, 1e-3, N, 0.0, a, dt, 0.0};
    return -MindlinDeresiewicz::force(p, in, h).x();
  };
  double before = 0.0, t = 0.0;
  while (t < 0.7 * p.friction * N) {
    before = t;
    t = push(v);
  }
  const double loading_step = t - before;
  const double unloading_step = t - push(-v);
  const double theta = std::cbrt(1.0 - t / (p.friction * N));
  EXPECT_NEAR(loading_step / unloading_step, theta, 0.01);
  EXPECT_NEAR(unloading_step, 8.0 * p.g_star * a * v * dt, 1e-9 * unloading_step + 1e-15);
}

}  // namespace
}  // namespace demcal
