// The capillary bridge (kernel/contact/adhesion/capillary.hpp):
//  - its force law against Young-Laplace bridges solved numerically here (the exact meniscus of a
//    bridge between two equal spheres, an independent reference): within 3 % at theta = 0 for
//    V / R^3 = 0.001-0.1 and separations up to 0.6 S_c (largest error measured 1.9 %), within 9 % at
//    theta = 30 deg up to 0.5 S_c (largest measured 8.4 %): the closed form's stated accuracy;
//  - in a simulation: no pull on approach, a pull from contact on and across the gap while held there,
//    rupture within a step's travel of S_c and nothing after;
//  - energy: a pair flying apart from contact loses the work of the bridge's force over 0..S_c, no more;
//  - against a wall: a sphere pulled onto a plane settles where its Hertz force balances the bridge;
//  - a material whose bridges would be funicular is refused with the interaction's JSON path.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kernel/contact/adhesion/capillary.hpp"
#include "kernel/scenes/scene_table.hpp"
#include "tests/kernel/kernel_test_support.hpp"
#include "tests/kernel/scenes/scene_test_support.hpp"

namespace demcal {
namespace {

using contact::adhesion::Capillary;
constexpr double kPi = std::numbers::pi;

// ---- Young-Laplace reference ----------------------------------------------------------------------
// A liquid bridge between two equal spheres of radius 1 whose surfaces are S apart, surface tension 1,
// contact angle theta. The meniscus y(x) (x along the axis from the mid-plane, y its distance from the
// axis) has constant mean curvature: -y'' / (1 + y'^2)^(3/2) + 1 / (y sqrt(1 + y'^2)) = P, with P the
// liquid's pressure over the gas's. It meets the sphere (centre at x = S/2 + 1) at filling angle beta
// with slope y' = cot(beta + theta), and is symmetric about the mid-plane (y' = 0 there, the neck).
// Shooting from the contact line to the mid-plane for P gives the neck radius y_0, the volume and the
// exact axial force F = 2 pi y_0 - pi P y_0^2 (tension at the neck plus the pressure on its section).
struct Meniscus {
  double neck_slope, neck_radius, volume;
  bool ok;
};

Meniscus shoot(double beta, double pressure, double half_gap, double theta) {
  constexpr int kSteps = 800;  // RK4: the forces below move in the 5th digit from 800 to 4000 steps
  const double x_contact = half_gap + 1.0 - std::cos(beta);
  double y = std::sin(beta), slope = 1.0 / std::tan(beta + theta);
  const double dx = -x_contact / kSteps;
  auto curvature = [&](double y_, double s_) {
    const double q = 1.0 + s_ * s_;
    return q / y_ - pressure * q * std::sqrt(q);
  };
  double integral = 0.0;  // of pi y^2 over 0..x_contact, Simpson per step
  for (int k = 0; k < kSteps; ++k) {
    const double k1y = slope, k1s = curvature(y, slope);
    const double k2y = slope + 0.5 * dx * k1s, k2s = curvature(y + 0.5 * dx * k1y, slope + 0.5 * dx * k1s);
    const double k3y = slope + 0.5 * dx * k2s, k3s = curvature(y + 0.5 * dx * k2y, slope + 0.5 * dx * k2s);
    const double k4y = slope + dx * k3s, k4s = curvature(y + dx * k3y, slope + dx * k3s);
    const double y_next = y + dx / 6 * (k1y + 2 * k2y + 2 * k3y + k4y);
    const double y_mid = y + 0.5 * dx * k1y + dx * dx / 8 * k1s;
    const double slope_next = slope + dx / 6 * (k1s + 2 * k2s + 2 * k3s + k4s);
    if (!(y_next > 0.0) || !std::isfinite(slope_next)) return {0, 0, 0, false};
    integral += kPi * (-dx) / 6 * (y * y + 4 * y_mid * y_mid + y_next * y_next);
    y = y_next, slope = slope_next;
  }
  const double cap = x_contact - half_gap;  // the sphere's cap inside the bridge
  return {slope, y, 2.0 * (integral - kPi * cap * cap * (3.0 - cap) / 3.0), true};
}

struct Bridge {
  double force, volume;
  bool ok;
};

// The bridge of filling angle beta: the pressure that makes the profile symmetric, bracketed outward
// from the toroidal (circular-meniscus) estimate and bisected.
Bridge bridge_at(double beta, double half_gap, double theta) {
  const double rho1 = (1.0 - std::cos(beta) + half_gap) / std::cos(beta + theta);
  const double rho2 = std::sin(beta) - rho1 * (1.0 - std::sin(beta + theta));
  const double guess = 1.0 / rho2 - 1.0 / rho1;
  auto slope_at = [&](double p) { return shoot(beta, p, half_gap, theta); };
  // Walk outward on each side until two neighbouring shots that both reach the mid-plane differ in sign.
  double lo = 0.0, hi = 0.0;
  Meniscus m_lo{};
  bool found = false;
  for (int side : {-1, 1}) {
    double p_prev = guess;
    Meniscus m_prev = slope_at(guess);
    for (double step = 0.02 * (std::abs(guess) + 1.0); !found && step < 1e4; step *= 1.4) {
      const double p_next = guess + side * step;
      const Meniscus m_next = slope_at(p_next);
      if (m_prev.ok && m_next.ok && (m_prev.neck_slope > 0) != (m_next.neck_slope > 0)) {
        lo = p_prev, hi = p_next, m_lo = m_prev, found = true;
      }
      p_prev = p_next, m_prev = m_next;
    }
    if (found) break;
  }
  if (!found) return {0, 0, false};
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    const Meniscus m = slope_at(mid);
    if ((m.neck_slope > 0) == (m_lo.neck_slope > 0)) lo = mid, m_lo = m;
    else hi = mid;
  }
  const double p = 0.5 * (lo + hi);
  const Meniscus m = slope_at(p);
  return {2.0 * kPi * m.neck_radius - kPi * p * m.neck_radius * m.neck_radius, m.volume, m.ok};
}

// The bridge of volume V at separation S: the filling angle bisected on the volume.
Bridge young_laplace_bridge(double volume, double gap, double theta) {
  double lo = 1e-3, hi = 1.2;
  for (int it = 0; it < 50; ++it) {
    const double mid = 0.5 * (lo + hi);
    const Bridge b = bridge_at(mid, 0.5 * gap, theta);
    // Too small a filling angle cannot span the gap at all (no symmetric profile): too little liquid.
    if (!b.ok || b.volume < volume) lo = mid;
    else hi = mid;
  }
  return bridge_at(0.5 * (lo + hi), 0.5 * gap, theta);
}

Capillary::Params unit_params(double theta) { return {std::cos(theta), 1.0 + 0.5 * theta, 0.0, 0.0}; }

TEST(Capillary, ForceFollowsYoungLaplaceBridgesWithinTheStatedAccuracy) {
  struct Case {
    double volume, gap_of_rupture, theta_deg, tolerance;
  };
  const Case cases[] = {
      {0.001, 0.0, 0, 0.03}, {0.001, 0.3, 0, 0.03},  {0.001, 0.6, 0, 0.03}, {0.01, 0.0, 0, 0.03},
      {0.01, 0.3, 0, 0.03},  {0.01, 0.6, 0, 0.03},   {0.1, 0.0, 0, 0.03},   {0.1, 0.3, 0, 0.03},
      {0.1, 0.6, 0, 0.03},   {0.001, 0.5, 30, 0.09}, {0.01, 0.0, 30, 0.09}, {0.01, 0.5, 30, 0.09},
      {0.05, 0.0, 30, 0.09}, {0.05, 0.5, 30, 0.09},
  };
  for (const Case& c : cases) {
    const double theta = c.theta_deg * kPi / 180.0;
    const Capillary::Params p = unit_params(theta);
    const double gap = c.gap_of_rupture * p.rupture_factor * std::cbrt(c.volume);
    const Bridge reference = young_laplace_bridge(c.volume, gap, theta);
    ASSERT_TRUE(reference.ok) << "V " << c.volume << " S " << gap;
    ASSERT_NEAR(reference.volume / c.volume, 1.0, 1e-6);
    // Two equal spheres of radius 1: R* = 1/2, Willett's R = 1.
    const double law = Capillary::pull(p, 0.5, c.volume, gap);
    EXPECT_NEAR(law / reference.force, 1.0, c.tolerance)
        << "V/R^3 " << c.volume << ", S " << gap << ", theta " << c.theta_deg << " deg: law " << law
        << ", Young-Laplace " << reference.force;
  }
  // The reference itself: a vanishing bridge at contact pulls with 2 pi R gamma cos(theta) (the
  // Derjaguin limit), within 7 % at V/R^3 = 0.001.
  EXPECT_NEAR(young_laplace_bridge(0.001, 0.0, 0.0).force / (2 * kPi), 1.0, 0.07);
}

// ---- In a simulation ------------------------------------------------------------------------------
constexpr double kR = 1e-3;  // sphere radius [m]
const Material kWetSand{"sand", 2500.0, 1e7, 0.3};

Interaction wet_interaction(double restitution) {
  Interaction in;
  in.set(contact::param::restitution, restitution);
  in.set(contact::param::friction, 0.3);
  in.set(contact::param::moisture_content, 0.01);  // V/R^3 = 0.0175 between equal spheres
  return in;
}

contact::ModelChoice hertz_capillary() {
  return contact::combination<contact::normal::Hertz, contact::tangential::Mindlin, contact::adhesion::Capillary>();
}

Capillary::Params sand_params(const Interaction& in) {
  return Capillary::resolve(make_pair_properties(kWetSand, kWetSand, in));
}

TEST(Capillary, FormsOnContactPullsAcrossTheGapAndRupturesAtSc) {
  const Interaction in = wet_interaction(1.0);
  const Capillary::Params p = sand_params(in);
  const double volume = Capillary::volume(p, kR, kR), s_c = Capillary::rupture_distance(p, kR, kR);
  EXPECT_NEAR(volume / (kR * kR * kR), 0.01 * 2.5 * (4.0 / 3.0) * kPi / 6.0, 1e-12);
  EXPECT_NEAR(s_c, std::cbrt(volume), 1e-15);  // theta = 0: Lian's distance is V^(1/3)

  System s = testing::one_material_system(kWetSand, in, hertz_capillary());
  const double speed = 0.01;  // [m/s]; a step moves the sphere ~1/200 of S_c
  s.particles.add_sphere(Vec3(0, 0, 0), Vec3::Zero(), Vec3::Zero(), kR, kWetSand.density, 0, true);
  s.particles.add_sphere(Vec3(2 * kR + 0.5 * s_c, 0, 0), Vec3(-speed, 0, 0), Vec3::Zero(), kR, kWetSand.density, 0, false);
  testing::set_step(s, 0.2);
  Simulation sim(std::move(s));
  sim.keep_pair_forces(true);  // read after each step
  System& sys = sim.system();
  const int mover = sim.index_of(1);
  auto gap = [&] { return (sys.particles.position.col(0) - sys.particles.position.col(1)).norm() - 2 * kR; };
  auto pair_force = [&] { return sys.pairs.touching.empty() || !sys.pairs.touching[0] ? 0.0 : sys.pairs.normal_force[0]; };
  auto move = [&](double v) {
    sys.particles.velocity(0, mover) = v;
    sys.particles.force.col(mover).setZero();
    return sim.step();
  };
  // Approach from half the rupture distance: nothing pulls before the surfaces touch.
  while (gap() > 0.0) {
    EXPECT_EQ(pair_force(), 0.0) << "pulled on approach at gap " << gap();
    ASSERT_TRUE(move(-speed));
  }
  for (int k = 0; k < 5; ++k) ASSERT_TRUE(move(-speed));  // pressed a little
  // Pulled apart: attraction at every gap below S_c, equal to the law's.
  double last_bridged_gap = -1.0;
  bool held = false;
  for (int k = 0; k < 100000 && gap() < 2 * s_c; ++k) {
    ASSERT_TRUE(move(speed));
    const double g = gap();
    if (g <= 0.0) continue;
    if (pair_force() != 0.0) {
      EXPECT_NEAR(pair_force() / -Capillary::pull(p, 0.5 * kR, volume, g), 1.0, 1e-9) << "gap " << g;
      last_bridged_gap = g;
    } else {
      EXPECT_GT(g, s_c) << "no pull inside the rupture distance";
    }
    if (!held && g > 0.5 * s_c) {
      // Held still across the gap for a while: the pull stays.
      held = true;
      for (int q = 0; q < 50; ++q) ASSERT_TRUE(move(0.0));
      EXPECT_NEAR(pair_force() / -Capillary::pull(p, 0.5 * kR, volume, gap()), 1.0, 1e-9);
      EXPECT_LT(pair_force(), 0.0);
    }
  }
  EXPECT_TRUE(held);
  EXPECT_NEAR(last_bridged_gap, s_c, 2 * speed * sys.settings.time_step);
  // Once ruptured, the pair does not pull again at any gap until it touches.
  for (int k = 0; k < 200; ++k) {
    ASSERT_TRUE(move(-speed));
    if (gap() <= 0.0) break;
    EXPECT_EQ(pair_force(), 0.0);
  }
}

TEST(Capillary, PairFlyingApartLosesTheWorkOfRuptureAndNoMore) {
  const Interaction in = wet_interaction(1.0);  // no dashpot: the bridge is the only loss
  const Capillary::Params p = sand_params(in);
  const double volume = Capillary::volume(p, kR, kR), s_c = Capillary::rupture_distance(p, kR, kR);
  // The work of rupture, by the trapezoid rule on 20 000 intervals of the law.
  double work = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k)
    work += 0.5 * (Capillary::pull(p, 0.5 * kR, volume, s_c * k / n) + Capillary::pull(p, 0.5 * kR, volume, s_c * (k + 1) / n)) * s_c / n;
  const double mass = kWetSand.density * 4.0 / 3.0 * kPi * kR * kR * kR;
  const double v = std::sqrt(3.0 * work / mass);  // each sphere; kinetic energy m v^2 = 3 W
  System s = testing::one_material_system(kWetSand, in, hertz_capillary());
  s.particles.add_sphere(Vec3(0, 0, 0), Vec3(-v, 0, 0), Vec3::Zero(), kR, kWetSand.density, 0, false);
  s.particles.add_sphere(Vec3(2 * kR - 1e-9, 0, 0), Vec3(v, 0, 0), Vec3::Zero(), kR, kWetSand.density, 0, false);
  testing::set_step(s, 0.05);
  Simulation sim(std::move(s));
  const double kinetic_before = mass * v * v;
  const auto& P = sim.system().particles;
  for (int k = 0; k < 1'000'000; ++k) {
    ASSERT_TRUE(sim.step());
    if ((P.position.col(0) - P.position.col(1)).norm() - 2 * kR > 1.5 * s_c) break;
  }
  const double kinetic_after = 0.5 * mass * (P.velocity.col(0).squaredNorm() + P.velocity.col(1).squaredNorm());
  EXPECT_NEAR((kinetic_before - kinetic_after) / work, 1.0, 0.01);
}

TEST(Capillary, SphereOnAWallSettlesWhereHertzBalancesTheBridge) {
  const Interaction in = wet_interaction(0.3);  // damped, so that it settles
  const Capillary::Params p = sand_params(in);
  System s = testing::one_material_system(kWetSand, in, hertz_capillary());
  testing::add_plane(s, Vec3::Zero(), Vec3::UnitZ());
  s.particles.add_sphere(Vec3(0, 0, kR - 1e-9), Vec3::Zero(), Vec3::Zero(), kR, kWetSand.density, 0, false);
  testing::set_step(s, 0.2);
  Simulation sim(std::move(s));
  sim.run(20000);
  ASSERT_TRUE(sim.status().stable) << sim.status().reason;
  // A wall holds no liquid (V = V_i / 2k) and counts as a sphere of infinite radius: R* = r, R = 2r.
  const double pull = Capillary::pull(p, kR, Capillary::volume(p, kR, 0.0), 0.0);
  const double e_star = kWetSand.young / (2 * (1 - kWetSand.poisson * kWetSand.poisson));
  const double overlap = std::pow(pull / (4.0 / 3.0 * e_star * std::sqrt(kR)), 2.0 / 3.0);
  EXPECT_NEAR((kR - sim.system().particles.position(2, 0)) / overlap, 1.0, 0.01);
  EXPECT_GT(pull, 0.9 * 4 * kPi * kR * 0.072);  // about the sphere-plane limit 4 pi r gamma
}

TEST(Capillary, FunicularBridgesAreRefusedWithTheInteractionPath) {
  // w = 0.21 of a soil at 2650 kg/m^3, all of it in 6 bridges a particle: V/R^3 = 0.39.
  nlohmann::json scene = {{"test", "angle_of_repose"},
                          {"materials", {{"soil", {{"density", 2650}, {"young", 5e6}, {"poisson", 0.3}}}}},
                          {"interactions", {{{"between", {"soil", "soil"}}, {"friction", 0.5}, {"moisture_content", 0.21}}}},
                          {"model", {{"adhesion", "capillary"}}},
                          {"particles", {{"material", "soil"}, {"radius_range", {0.0045, 0.0055}}}},
                          {"cylinder", {{"diameter", 0.1}, {"lift_speed", 0.1}}},
                          {"cache", false}};
  try {
    run_scene_file(scene, "wet.json");
    FAIL() << "a funicular moisture was accepted";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/interactions/0"), std::string::npos) << what;
    EXPECT_NE(what.find("V/R^3 = 0.3885"), std::string::npos) << what;
    EXPECT_NE(what.find("bridged_fraction"), std::string::npos) << what;
  }
  // A tenth of it in bridges is pendular, and accepted.
  scene["interactions"][0]["bridged_fraction"] = 0.1;
  EXPECT_NO_THROW(check_entry(*find_scene("angle_of_repose"), scene, "wet.json"));
}

}  // namespace
}  // namespace demcal
