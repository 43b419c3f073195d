// A spinning sphere dropped onto a plane (Chung & Ooi 2011, Granular Matter 13:643, the sliding-impact
// benchmark): aluminium alloy, R = 0.1 m, E = 70 GPa, nu = 0.33, rho = 2700 kg/m^3, falling at
// Vn = 0.2 m/s with no tangential velocity and spin omega0 about +y onto a plane 1000 times stiffer,
// mu = 0.4, e = 0.5, no gravity (gravity would add its own impulse m g t_c, 2 % of the normal one).
//
// Kinematics (z up, the plane's normal +z): the contact point is r = (0, 0, -R) from the centre, so its
// velocity is V + omega x r = (Vx - omega R, 0, Vz): the initial slip is -omega0 R along x. Friction on
// the sphere points +x (against the slip), so Vx grows; its torque r x F = (0, -R F, 0) slows the spin.
// With the normal impulse J_n = m (1 + e) Vn, rigid-body theory (a sphere, I = 2/5 m R^2) gives:
//   sliding throughout, J_t = mu J_n:  V'x = mu (1 + e) Vn,  omega' = omega0 - 5/2 mu (1 + e) Vn / R;
//     this holds while the final slip V'x - omega' R = 7/2 mu (1 + e) Vn - omega0 R stays negative,
//     i.e. chi = 7/2 mu (1 + e) Vn / (omega0 R) < 1;
//   chi >= 1, the slip stops (no tangential compliance): V'x = omega' R = omega0 R / (7/2).
// The tangential rebound beta = (V'x - omega' R) / (omega0 R) is minus the ratio of the contact point's
// final to initial slip: chi - 1 while the sphere slides throughout; 0 when it ends rolling; > 0 when
// the slip has reversed, which tangential elasticity does for 1 < chi < 2.5 (the spring stretched while
// the contact stuck gives its energy back: Maw, Barber & Fawcett 1976).
//
// Tolerances. The step is 5 % of the Rayleigh time, ~400 steps per contact; the measured restitution
// is e to 2e-4 and the sliding impulses are theory's to 1e-3 at this step, so the 1 % bar (the
// benchmark's) is loose for the step's error and tight against the errors it guards against: a
// friction cap taken from a tensile dashpot force gave 3 % too much; mindlin's spring reset with the
// dashpot in it lost 8 to 14 %; a tangential spring without a dashpot (it starts from zero while the
// damped normal force grows as delta^(1/4) at first contact, so the contact sticks at first) lost up
// to 8 % (linear_spring_coulomb) and 2.5 % (mindlin_deresiewicz). beta to 0.01 where the sphere
// slides throughout: 1 % of omega0 R.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "kernel/contact/models.hpp"
#include "tests/kernel/kernel_test_support.hpp"

namespace demcal {
namespace {

const Material kAlloy{"aluminium_alloy", 2700.0, 70e9, 0.33};
const Material kPlate{"stiff_plate", 7800.0, 70e12, 0.3};  // 1000 times stiffer: a rigid plane to 1e-3
constexpr double kR = 0.1, kVn = 0.2, kMu = 0.4, kE = 0.5;

// The spin that gives chi [rad/s].
double omega_of(double chi) { return 3.5 * kMu * (1.0 + kE) * kVn / (chi * kR); }

struct Rebound {
  double vx, omega, vz;  // after the impact [m/s, rad/s, m/s]
  double worst_cap_ratio;  // largest |F_t| / (mu F_n) seen during the contact
  double least_normal;     // smallest normal force during the contact [N]
  double repulsive_impulse;  // impulse of the repulsive part of the normal force, sum of max(F_n, 0) dt [N s]
  double beta(double omega0) const { return (vx - omega * kR) / (omega0 * kR); }
};

struct Law {
  contact::TangentialChoice tangential;
  const char* name;
  bool elastic;  // a tangential spring
};

const Law kLaws[] = {
    {contact::choice_of<contact::tangential::Coulomb>(), "coulomb", false},
    {contact::choice_of<contact::tangential::LinearSpringCoulomb>(), "linear_spring_coulomb", true},
    {contact::choice_of<contact::tangential::Mindlin>(), "mindlin", true},
    {contact::choice_of<contact::tangential::MindlinDeresiewicz>(), "mindlin_deresiewicz", true},
};

Rebound sliding_impact(contact::TangentialChoice tangential, double omega0,
                       contact::NormalChoice normal = contact::choice_of<contact::normal::Hertz>()) {
  Interaction in;
  in.set(contact::param::restitution, kE);
  in.set(contact::param::friction, kMu);
  System s = testing::one_material_system(kAlloy, in, {normal, tangential});
  const int plate = s.materials.add_material(kPlate);
  s.materials.set_interaction(0, plate, in);
  testing::add_plane(s, Vec3::Zero(), Vec3::UnitZ());
  s.walls.back().wall.material = plate;
  s.particles.add_sphere(Vec3(0, 0, kR + 1e-7), Vec3(0, 0, -kVn), Vec3(0, omega0, 0), kR, kAlloy.density, 0, false);
  testing::set_step(s, 0.05);
  Simulation sim(std::move(s));
  Rebound out{0, 0, 0, 0, 1e300, 0};
  bool touched = false;
  for (int k = 0; k < 100000; ++k) {
    EXPECT_TRUE(sim.step()) << sim.status().reason;
    const auto& P = sim.system().particles;
    const double gap = P.position(2, 0) - kR;
    if (gap < 0.0) {
      touched = true;
      // No gravity: the force on the sphere is the contact's, normal along z, tangential in x-y.
      const double f_n = P.force(2, 0), f_t = std::hypot(P.force(0, 0), P.force(1, 0));
      out.least_normal = std::min(out.least_normal, f_n);
      out.repulsive_impulse += std::max(f_n, 0.0) * sim.system().settings.time_step;
      if (f_n > 0.0) out.worst_cap_ratio = std::max(out.worst_cap_ratio, f_t / (kMu * f_n));
      else if (f_t > 0.0) out.worst_cap_ratio = 1e300;  // friction without a repulsive normal force
    }
    if (touched && gap > 1e-6) break;
  }
  const auto& P = sim.system().particles;
  out.vx = P.velocity(0, 0), out.vz = P.velocity(2, 0), out.omega = P.angular_velocity(1, 0);
  return out;
}

// chi from 0.2 to 20: 12 values, 5 where the sphere slides throughout.
const double kChis[] = {0.2, 0.35, 0.5, 0.8, 0.95, 1.2, 1.5, 2.0, 2.4, 4.0, 10.0, 20.0};

class SlidingImpact : public ::testing::TestWithParam<Law> {};

TEST_P(SlidingImpact, MatchesRigidBodyTheoryWhereItSlidesAndReversesTheSlipWhereElastic) {
  const Law law = GetParam();
  const double j_t = kMu * (1.0 + kE) * kVn;  // Coulomb's tangential impulse per unit mass [m/s]
  const bool print = std::getenv("DEMCAL_PRINT_SLIDING_IMPACT") != nullptr;
  for (double chi : kChis) {
    const double omega0 = omega_of(chi);
    const Rebound r = sliding_impact(law.tangential, omega0);
    const double beta = r.beta(omega0);
    if (print)
      std::printf("%-22s chi %5.2f  beta %+.4f  omega' %+9.4f  V'x %.5f  e %.5f\n", law.name, chi, beta, r.omega, r.vx,
                  r.vz / kVn);
    SCOPED_TRACE(::testing::Message() << law.name << " chi " << chi);
    EXPECT_NEAR(r.vz / kVn, kE, 0.01 * kE);         // restitution unchanged by friction
    EXPECT_GE(r.least_normal, 0.0);                  // the damped Hertz force never pulls
    EXPECT_LE(r.worst_cap_ratio, 1.0 + 1e-9);        // |F_t| <= mu F_n at every step
    if (chi < 1.0) {
      EXPECT_NEAR(r.vx / j_t, 1.0, 0.01);
      EXPECT_NEAR(r.omega / (omega0 - 2.5 * j_t / kR), 1.0, 0.01);
      EXPECT_NEAR(beta, chi - 1.0, 0.01);
    } else if (!law.elastic) {
      // Rigid-body rolling: the slip stops and stays stopped.
      EXPECT_NEAR(r.vx / (omega0 * kR / 3.5), 1.0, 0.01);
      EXPECT_NEAR(beta, 0.0, 0.01);
    } else if (chi < 2.5) {
      EXPECT_GT(beta, 0.0);  // the slip reverses
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryTangentialModel, SlidingImpact, ::testing::ValuesIn(kLaws),
                         [](const ::testing::TestParamInfo<Law>& info) { return std::string(info.param.name); });

// linear_spring_coulomb with the linear normal models. With hysteretic_linear_spring (no dashpot: its
// force starts from zero as the spring's does) friction gets mu times the repulsive normal impulse from
// the first step where the sphere slides throughout: 1 %, as above. With linear_spring_dashpot the pair
// is seed 002's model, kept as published: no tangential dashpot. Its normal force jumps to
// 2 zeta sqrt(m* k_n) |v_n| at first touch while the spring starts from zero, so the contact sticks
// until the spring has loaded to the cap, and friction falls short of mu J_rep, the more the slower
// the slip (larger chi): measured 1.1 % at chi = 0.35 and 4.5 % at 0.8. The test holds what is true of
// that law: never more than mu J_rep (to 1e-3, the step's error), short by more at 0.8 than at 0.35,
// and by under 10 % at 0.8 (a law that lost the cap or stuck throughout would be far outside).
// mu J_rep, not m (1 + e) Vn: linear_spring_dashpot's force is not clipped and pulls at the end of the
// impact, where friction has no load (so the sphere slides throughout only below a chi somewhat under
// 1: 0.35 and 0.8 here).
TEST(SlidingImpact, LinearSpringCoulombUnderTheLinearNormalModels) {
  const double mass = kAlloy.density * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;  // [kg]
  const auto share_of_coulomb = [&](contact::NormalChoice normal, double chi) {
    const Rebound r = sliding_impact(contact::choice_of<contact::tangential::LinearSpringCoulomb>(), omega_of(chi), normal);
    if (std::getenv("DEMCAL_PRINT_SLIDING_IMPACT"))
      std::printf("linear_spring_coulomb, normal %d  chi %4.2f  V'x %.5f  mu J_rep / m %.5f  e %.5f\n", normal.index,
                  chi, r.vx, kMu * r.repulsive_impulse / mass, r.vz / kVn);
    SCOPED_TRACE(::testing::Message() << "normal " << normal.index << " chi " << chi);
    EXPECT_NEAR(r.vz / kVn, kE, 0.01 * kE);
    EXPECT_LT(r.vx - r.omega * kR, 0.0);  // still sliding at the end
    return r.vx / (kMu * r.repulsive_impulse / mass);
  };
  const auto hysteretic = contact::choice_of<contact::normal::HystereticLinearSpring>();
  for (double chi : {0.35, 0.8}) EXPECT_NEAR(share_of_coulomb(hysteretic, chi), 1.0, 0.01) << "chi " << chi;

  const auto seed_two = contact::choice_of<contact::normal::LinearSpringDashpot>();
  const double at_035 = share_of_coulomb(seed_two, 0.35), at_08 = share_of_coulomb(seed_two, 0.8);
  EXPECT_LE(at_035, 1.0 + 1e-3);
  EXPECT_LT(at_08, at_035);
  EXPECT_GT(at_08, 0.9);
}

}  // namespace
}  // namespace demcal
