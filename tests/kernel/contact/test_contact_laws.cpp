// One suite over every valid combination of the registry (kernel/contact/models.hpp), in 3D and, for
// the combinations valid on discs, in 2D: two spheres (discs) driven along a prescribed closed path (approach, press to a peak overlap, slide forth and back,
// roll forth and back, pull apart), with the force computed by the compiled contact loop itself.
// Checked for each combination:
//  - unloading returns to the state the law defines: zero force and cleared history once apart; on
//    the way out zero force at zero overlap (elastic laws), the plastic overlap d_max (1 - e^2)
//    (hysteretic_linear_spring), the pull-off force 1.5 pi gamma R* (jkr), the constant attraction
//    (constant);
//  - no energy is created over the closed cycle;
//  - objectivity: the path rotated rigidly gives the rotated forces and torques;
//  - symmetry: the two spheres get opposite forces and no net angular momentum, and swapping which
//    sphere moves gives the same force on the mover.
// Tolerances are stated where they are used.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "kernel/contact/force_engine.hpp"
#include "kernel/contact/models.hpp"
#include "kernel/contact/registry.hpp"
#include "kernel/sim/time_step.hpp"

namespace demcal {
namespace {

constexpr double kRadius = 0.005;                   // [m]
constexpr double kPeakOverlap = 0.01 * kRadius;     // [m]
// Beyond every law's reach with the values below, and such that no sample of the path falls on zero
// overlap exactly (a knife edge where rounding decides whether the pair touches) [m].
constexpr double kStartGap = 0.0101234 * kRadius;
constexpr int kStepsPerLeg = 800;                   // quasi-static: dashpot forces a few % of elastic
const Material kSoil{"soil", 2600.0, 5e7, 0.3};

Interaction probe_interaction() {
  using namespace contact::param;
  Interaction in;
  in.set(restitution, 0.5).set(friction, 0.5).set(rolling_friction, 0.1);
  in.set(adhesion_force, 0.05);             // [N], against a peak Hertz force of about 0.6 N
  in.set(cohesion_energy_density, 1e5);     // [J/m^3]: about 0.04 N at the peak overlap
  in.set(surface_energy, 8.0);              // [J/m^2]: pull-off 1.5 pi gamma R* = 0.094 N
  return in;
}

// One sample of the path: the mover's centre, velocity and spin, and what the contact did.
struct Sample {
  Vec3 x, v, w;
  Vec3 force_mover, force_still, torque_mover, torque_still;
  double overlap;
  double static_normal;  // normal force on the mover at this position with the motion stopped [N]
};

struct Leg {
  Vec3 dx;  // displacement of the mover over the leg [m]
  Vec3 dphi;  // rotation of the mover over the leg [rad]
};

// The closed path in the pair's own frame (normal x, tangent y, rolling axis z about which the mover
// spins), mapped by `q`.
std::vector<Leg> closed_path(const Eigen::Matrix3d& q) {
  const double press = kStartGap + kPeakOverlap;
  const double slide = 3.0 * kPeakOverlap;  // past the slip distance of every tangential law here
  const double roll = 0.2;                  // [rad], past the epsd limit
  // Press, back off a fifth (so that sliding and rolling stay off the loading branch of a hysteretic law:
  // its tangent stiffness jumps there), slide, roll, pull apart.
  const double back = 0.2 * kPeakOverlap;
  const std::vector<Leg> local{{Vec3(-press, 0, 0), Vec3::Zero()}, {Vec3(back, 0, 0), Vec3::Zero()},
                               {Vec3(0, slide, 0), Vec3::Zero()},
                               {Vec3(0, -2 * slide, 0), Vec3::Zero()}, {Vec3(0, slide, 0), Vec3::Zero()},
                               {Vec3::Zero(), Vec3(0, 0, roll)},        {Vec3::Zero(), Vec3(0, 0, -roll)},
                               {Vec3(press - back, 0, 0), Vec3::Zero()}};
  std::vector<Leg> out;
  for (const Leg& l : local) out.push_back({q * l.dx, q * l.dphi});
  return out;
}

// A combination and the dimension it runs in (2: plane-strain discs of unit thickness in x-y).
struct Case {
  contact::ModelChoice model;
  int dimension;
};

// The probe's two bodies, the still one at the origin and the mover at `mover_at`.
System probe_system(const Case& c, const Vec3& mover_at, int mover) {
  System s;
  const int m = s.materials.add_material(kSoil);
  s.materials.set_interaction(m, m, probe_interaction());
  s.model = c.model;
  s.settings.gravity = Vec3::Zero();
  s.settings.dimension = c.dimension;
  for (int k = 0; k < 2; ++k) {
    const Vec3 x = k == mover ? mover_at : Vec3::Zero();
    if (c.dimension == 2) s.particles.add_disc(x, Vec3::Zero(), Vec3::Zero(), kRadius, kSoil.density, m, false);
    else s.particles.add_sphere(x, Vec3::Zero(), Vec3::Zero(), kRadius, kSoil.density, m, false);
  }
  return s;
}

double step_of(const Case& c) { return 0.1 * critical_time_step(probe_system(c, Vec3(1, 0, 0), 0)).seconds; }

// Runs the combination along the path: the still body at the origin, the mover starting at distance
// 2 r + gap along q's x axis (q turns about z in 2D). `mover_first`: which particle index moves.
std::vector<Sample> run_path(const Case& c, const Eigen::Matrix3d& q, bool mover_first) {
  const int mover = mover_first ? 0 : 1, still = 1 - mover;
  const Vec3 start = q * Vec3(2 * kRadius + kStartGap, 0, 0);
  System s = probe_system(c, start, mover);
  const double dt = step_of(c);
  s.settings.time_step = dt;
  auto engine = contact::make_force_engine(s);
  PairList& L = s.pairs;
  L.stride = engine->history_stride();
  L.offsets = {0, 1, 1};
  L.neighbor = {1};
  L.history.assign(L.stride, 0.0);
  L.touching = {0};
  L.normal_force = {0.0};
  L.overlap = {0.0};

  std::vector<Sample> out;
  Vec3 x = start;
  ParticleStore& P = s.particles;
  for (const Leg& leg : closed_path(q)) {
    const Vec3 v = leg.dx / (kStepsPerLeg * dt), w = leg.dphi / (kStepsPerLeg * dt);
    for (int k = 0; k < kStepsPerLeg; ++k) {
      P.position.col(mover) = x;
      P.velocity.col(mover) = v;
      // The force with the motion stopped (no dashpot), on a copy of the contact's state.
      const PairList before = L;
      P.position.col(mover) = x;
      P.velocity.col(mover).setZero();
      P.angular_velocity.col(mover).setZero();
      engine->compute(s);
      const double static_normal = P.force.col(mover).dot(x.normalized());
      L = before;
      P.velocity.col(mover) = v;
      P.angular_velocity.col(mover) = w;
      engine->compute(s);
      out.push_back({x, v, w, P.force.col(mover), P.force.col(still), P.torque.col(mover), P.torque.col(still),
                     L.overlap[0], static_normal});
      x += v * dt;
      s.time += dt;
      ++s.step;
    }
  }
  // Apart again: one more evaluation, which must find nothing.
  P.position.col(mover) = x;
  P.velocity.col(mover).setZero();
  P.angular_velocity.col(mover).setZero();
  engine->compute(s);
  out.push_back({x, Vec3::Zero(), Vec3::Zero(), P.force.col(mover), P.force.col(still), P.torque.col(mover),
                 P.torque.col(still), L.overlap[0], P.force.col(mover).dot(x.normalized())});
  for (double h : L.history) EXPECT_EQ(h, 0.0) << "history left after the pair came apart";
  EXPECT_EQ(L.touching[0], 0);
  return out;
}

double peak_force(const std::vector<Sample>& path) {
  double f = 0.0;
  for (const Sample& p : path) f = std::max(f, p.force_mover.norm());
  return f;
}

// Work done by the contact on the two spheres over the path, trapezoidal in each leg (exact for a
// linear spring): force . displacement of the mover and torque . rotation of the mover (the still
// sphere neither moves nor turns).
double contact_work(const std::vector<Sample>& path, double dt) {
  double work = 0.0;
  for (size_t k = 0; k + 1 < path.size(); ++k) {
    const Vec3 f = 0.5 * (path[k].force_mover + path[k + 1].force_mover);
    const Vec3 t = 0.5 * (path[k].torque_mover + path[k + 1].torque_mover);
    work += f.dot(path[k].v * dt) + t.dot(path[k].w * dt);
  }
  return work;
}

class EveryCombination : public ::testing::TestWithParam<Case> {};

// The same combination without adhesion.
Case without_adhesion(Case c) {
  c.model.adhesion = contact::choice_of<contact::adhesion::None>();
  return c;
}

TEST_P(EveryCombination, ReturnsToTheUnloadedStateTheLawDefines) {
  const Case c = GetParam();
  const contact::ModelChoice& model = c.model;
  const auto path = run_path(c, Eigen::Matrix3d::Identity(), true);
  const Sample& last = path.back();
  EXPECT_EQ(last.force_mover.norm(), 0.0);
  EXPECT_EQ(last.torque_mover.norm(), 0.0);
  const double peak = peak_force(path);
  ASSERT_GT(peak, 0.0);
  // The unloading leg: the last kStepsPerLeg samples before the final one. Static forces (the motion
  // stopped at each sample), so that no dashpot blurs the law's own unloaded state.
  // Laws that add an attraction to the contact (constant, linear_cohesion) are checked on top of the
  // contact alone below; the unloaded state of the contact is that of the combination without them.
  const bool additive = contact::uses<contact::adhesion::Constant>(model) ||
                        contact::uses<contact::adhesion::LinearCohesion>(model);
  const auto contact_only = additive ? run_path(without_adhesion(c), Eigen::Matrix3d::Identity(), true) : path;
  const size_t unload_begin = path.size() - 1 - kStepsPerLeg;
  double last_touching = 0.0, lowest = 0.0, first_zero_overlap = -1.0;
  for (size_t k = unload_begin; k + 1 < path.size(); ++k) {
    const double fn = contact_only[k].static_normal;
    if (path[k].overlap > 0.0) last_touching = fn;
    lowest = std::min(lowest, fn);
    if (first_zero_overlap < 0.0 && path[k].overlap > 0.0 && fn == 0.0) first_zero_overlap = path[k].overlap;
  }
  const Interaction in = probe_interaction();
  const double r_eff = 0.5 * kRadius;
  if (contact::uses<contact::normal::HystereticLinearSpring>(model)) {
    // Walton-Braun: the force reaches zero at the plastic overlap d_max (1 - e^2) and stays zero. The
    // path samples the overlap in steps of under 2 d_max / kStepsPerLeg: 1 % of d_max covers that.
    const double e = in[contact::param::restitution];
    ASSERT_GT(first_zero_overlap, 0.0);
    EXPECT_NEAR(first_zero_overlap, kPeakOverlap * (1.0 - e * e), 0.01 * kPeakOverlap);
  } else if (contact::uses<contact::adhesion::Jkr>(model)) {
    // The pull-off branch: in displacement control the force passes through its minimum -1.5 pi gamma R*
    // before the pair separates at d_c < 0. 1 %: the sampling of the curve near its flat minimum.
    const double pull_off = 1.5 * std::numbers::pi * in[contact::param::surface_energy] * r_eff;
    EXPECT_NEAR(lowest, -pull_off, 0.01 * pull_off);
  } else {
    // Elastic laws: next to no force at the last overlapping sample (within one sampling step of zero
    // overlap: the spring there is under 1 % of the peak).
    EXPECT_LT(std::abs(last_touching), 0.01 * peak);
  }
  // Adhesion adds its own law on top of the contact and nothing else: on every overlapping sample the
  // static normal force minus that of the same combination without adhesion is the adhesion law
  // (1e-9 of the peak: rounding).
  if (additive) {
    const auto& plain = contact_only;
    for (size_t k = 0; k < path.size(); ++k) {
      if (path[k].overlap <= 0.0) continue;
      const double law = contact::uses<contact::adhesion::Constant>(model)
                             ? -in[contact::param::adhesion_force]
                             : -in[contact::param::cohesion_energy_density] * std::numbers::pi * r_eff * path[k].overlap;
      ASSERT_NEAR(path[k].static_normal - plain[k].static_normal, law, 1e-9 * peak) << "step " << k;
    }
  }
}

TEST_P(EveryCombination, CreatesNoEnergyOverAClosedCycle) {
  const Case c = GetParam();
  const auto path = run_path(c, Eigen::Matrix3d::Identity(), true);
  const double work = contact_work(path, step_of(c));
  // The contact may only take energy out (dashpots, friction, plasticity, adhesion hysteresis). The
  // trapezoidal work of an elastic cycle is zero up to the curvature of a Hertzian spring over one step:
  // 1e-4 of the peak force times the peak overlap bounds that.
  EXPECT_LE(work, 1e-4 * peak_force(path) * kPeakOverlap);
}

TEST_P(EveryCombination, IsObjective) {
  const Case c = GetParam();
  const Vec3 axis = c.dimension == 2 ? Vec3(0, 0, 1) : Vec3(1, 2, 3).normalized();
  const Eigen::Matrix3d q = Eigen::AngleAxisd(0.7, axis).toRotationMatrix();
  const auto plain = run_path(c, Eigen::Matrix3d::Identity(), true);
  const auto turned = run_path(c, q, true);
  ASSERT_EQ(plain.size(), turned.size());
  // Rotating the inputs rounds differently: 1e-9 of the peak force (and peak force x radius).
  const double f_tol = 1e-9 * peak_force(plain), t_tol = f_tol * kRadius;
  for (size_t k = 0; k < plain.size(); ++k) {
    ASSERT_LE((turned[k].force_mover - q * plain[k].force_mover).norm(), f_tol) << "step " << k;
    ASSERT_LE((turned[k].torque_mover - q * plain[k].torque_mover).norm(), t_tol) << "step " << k;
  }
}

TEST_P(EveryCombination, IsSymmetricBetweenTheTwoSpheres) {
  const Case c = GetParam();
  const auto path = run_path(c, Eigen::Matrix3d::Identity(), true);
  const double f_tol = 1e-12 * peak_force(path), t_tol = 1e-9 * peak_force(path) * kRadius;
  for (size_t k = 0; k < path.size(); ++k) {
    const Sample& p = path[k];
    ASSERT_LE((p.force_mover + p.force_still).norm(), f_tol) << "step " << k;
    // Angular momentum about the still sphere's centre (the origin) is conserved by the contact.
    ASSERT_LE((p.x.cross(p.force_mover) + p.torque_mover + p.torque_still).norm(), t_tol) << "step " << k;
  }
  // The same path with the mover stored second: the pair's row is the still sphere's. Same force on the
  // mover up to rounding (1e-9 of the peak).
  const auto swapped = run_path(c, Eigen::Matrix3d::Identity(), false);
  ASSERT_EQ(swapped.size(), path.size());
  for (size_t k = 0; k < path.size(); ++k) {
    ASSERT_LE((swapped[k].force_mover - path[k].force_mover).norm(), 1e-9 * peak_force(path)) << "step " << k;
    ASSERT_LE((swapped[k].torque_mover - path[k].torque_mover).norm(), t_tol) << "step " << k;
  }
}

std::vector<Case> every_case() {
  std::vector<Case> out;
  for (const auto& m : contact::valid_combinations()) {
    out.push_back({m, 3});
    if (contact::invalid_in_2d_reason(m).empty()) out.push_back({m, 2});
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryCombination, ::testing::ValuesIn(every_case()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           std::string name = contact::describe(info.param.model);
                           for (char& ch : name)
                             if (ch == ' ') ch = '_';
                           return name + (info.param.dimension == 2 ? "_2d" : "");
                         });

}  // namespace
}  // namespace demcal
