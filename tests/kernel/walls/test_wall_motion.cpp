// Wall motion as a function of the system time: the delayed start and the sin^2 ramp against their
// closed forms (kernel/walls/wall.hpp), and a wall whose motion starts at t = 1 s moving, and pushing a
// sphere, exactly as one started at 0, shifted by 1 s: whether the run itself starts at 1 s (a restart,
// a later phase) or at 0 and waits.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/kernel/kernel_test_support.hpp"

namespace demcal {
namespace {

WallMotion ramped(double start, double ramp) {
  WallMotion m;
  m.velocity = Vec3(0.2, 0.0, 0.0);
  m.angular_speed = 3.0;
  m.axis = Vec3::UnitZ();
  m.pivot = Vec3(1.0, 2.0, 3.0);
  m.start_time = start;
  m.ramp_time = ramp;
  return m;
}

TEST(WallMotion, RampHasItsClosedFormAndTravelIsItsIntegral) {
  const double start = 0.5, T = 0.2;
  const WallMotion m = ramped(start, T);
  EXPECT_EQ(m.speed_factor(0.0), 0.0);
  EXPECT_EQ(m.speed_factor(start), 0.0);
  EXPECT_EQ(m.travel_time(start), 0.0);
  // Half way: sin^2(pi / 4) = 1/2, S = T/4 - T/(2 pi); at the end and after: 1, T/2 + (tau - T).
  EXPECT_NEAR(m.speed_factor(start + 0.5 * T), 0.5, 1e-15);
  EXPECT_NEAR(m.travel_time(start + 0.5 * T), 0.25 * T - T / (2.0 * std::numbers::pi), 1e-15);
  EXPECT_EQ(m.speed_factor(start + T), 1.0);
  EXPECT_NEAR(m.travel_time(start + T), 0.5 * T, 1e-15);
  EXPECT_NEAR(m.travel_time(start + T + 0.3), 0.5 * T + 0.3, 1e-15);
  // dS/dt = s everywhere (central differences of step h: error h^2 S''' / 6 ~ 1e-10 here), and s is
  // continuous with zero slope at both ends of the ramp (no jolt).
  const double h = 1e-5;
  for (double t = 0.0; t < start + T + 0.1; t += 0.013)
    EXPECT_NEAR((m.travel_time(t + h) - m.travel_time(t - h)) / (2.0 * h), m.speed_factor(t), 1e-8) << t;
  EXPECT_NEAR((m.speed_factor(start + h) - m.speed_factor(start)) / h, 0.0, 1e-3);
  EXPECT_NEAR((m.speed_factor(start + T) - m.speed_factor(start + T - h)) / h, 0.0, 1e-3);
  // No ramp: full speed from the start time on.
  const WallMotion sudden = ramped(start, 0.0);
  EXPECT_EQ(sudden.speed_factor(start + 1e-9), 1.0);
  EXPECT_NEAR(sudden.travel_time(start + 0.25), 0.25, 1e-15);
}

TEST(WallMotion, PoseAndVelocityFollowTheSpeedFactor) {
  Wall w;
  w.kind = WallKind::Plane;
  w.motion = ramped(0.5, 0.2);
  const double t = 0.6;
  const WallPose p = w.pose_at(t);
  const double S = w.motion.travel_time(t), s = w.motion.speed_factor(t);
  EXPECT_NEAR((p.centre - (w.motion.pivot + S * w.motion.velocity)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((p.rotation - Mat3(Eigen::AngleAxisd(3.0 * S, Vec3::UnitZ()))).norm(), 0.0, 1e-15);
  EXPECT_NEAR((p.velocity - s * w.motion.velocity).norm(), 0.0, 1e-15);
  EXPECT_NEAR((p.angular_velocity - Vec3(0, 0, 3.0 * s)).norm(), 0.0, 1e-15);
  // Surface velocity 1 m from the pivot along x: v + omega x r.
  EXPECT_NEAR((w.velocity_at(p, p.centre + Vec3::UnitX()) - (p.velocity + Vec3(0, 3.0 * s, 0))).norm(), 0.0, 1e-15);
  // Before the start the wall rests at its body pose.
  const WallPose rest = w.pose_at(0.3);
  EXPECT_EQ(rest.centre, w.motion.pivot);
  EXPECT_EQ(rest.velocity, Vec3::Zero());
}

// A frictionless plane pushing a glass sphere (no gravity): the plane x = 0 facing +x, the sphere
// 0.1 mm in front of it, the plane's motion starting at `start` and ramping to 0.2 m/s over 2 ms.
System pusher(double start, double system_time) {
  Interaction in;
  in.set(contact::param::friction, 0.0);
  System s = testing::one_material_system(testing::kGlass, in, {});
  testing::add_plane(s, Vec3::Zero(), Vec3::UnitX(), "pusher");
  s.walls[0].wall.motion.velocity = Vec3(0.2, 0.0, 0.0);
  s.walls[0].wall.motion.start_time = start;
  s.walls[0].wall.motion.ramp_time = 2e-3;
  s.particles.add_sphere(Vec3(0.0051, 0.0, 0.0), Vec3::Zero(), Vec3::Zero(), 0.005, 2500.0, 0, false);
  testing::set_step(s, 0.2);
  s.time = system_time;
  return s;
}

struct Sample {
  double wall_x, x, v, work;
};

Sample sample(const Simulation& sim) {
  const System& s = sim.system();
  return {s.walls[0].pose.centre.x(), s.particles.position(0, 0), s.particles.velocity(0, 0), s.walls[0].work};
}

// The two runs' samples agree: positions to 1e-12 m (the clocks differ by the rounding of 1 s + k dt
// against k dt, ~1e-16 s a step, moving the wall by ~1e-13 m at 0.2 m/s over the run), the sphere's
// velocity to 1e-7 m/s and the wall's work to 1e-11 J, 5e-7 of their scale (0.2 m/s, 2.6e-5 J): the
// Hertz force sees that position error over a peak overlap of ~4e-6 m.
void expect_same(const Sample& a, const Sample& b, std::int64_t k) {
  EXPECT_NEAR(a.wall_x, b.wall_x, 1e-12) << "step " << k;
  EXPECT_NEAR(a.x, b.x, 1e-12) << "step " << k;
  EXPECT_NEAR(a.v, b.v, 1e-7) << "step " << k;
  EXPECT_NEAR(a.work, b.work, 1e-11) << "step " << k;
}

TEST(WallMotion, WallStartedAtOneSecondMovesAsOneStartedAtZeroShifted) {
  // The run starts at t = 1 s (after a preparation phase, or a restart) with the motion starting then.
  Simulation at_zero(pusher(0.0, 0.0)), at_one(pusher(1.0, 1.0));
  const std::int64_t steps = std::llround(5e-3 / at_zero.system().settings.time_step);
  bool pushed = false;
  for (std::int64_t k = 1; k <= steps; ++k) {
    ASSERT_TRUE(at_zero.step()) << at_zero.status().reason;
    ASSERT_TRUE(at_one.step()) << at_one.status().reason;
    if (k % 100 == 0) expect_same(sample(at_zero), sample(at_one), k);
    pushed = pushed || at_zero.system().particles.velocity(0, 0) > 0.0;
  }
  // The plane closed the 0.1 mm gap 1.3 ms into its ramp and pushed the sphere along.
  EXPECT_TRUE(pushed);
  EXPECT_GT(at_zero.system().particles.velocity(0, 0), 0.1);
  EXPECT_GT(at_zero.system().walls[0].work, 0.0);
}

TEST(WallMotion, DelayedStartWithinARunIsTheSameMotionShifted) {
  // The run starts at 0 and the motion N steps later: step k + N of the delayed run is step k of the
  // other. Until then the plane rests and the sphere, 0.1 mm away, feels nothing.
  Simulation now(pusher(0.0, 0.0));
  const double dt = now.system().settings.time_step;
  const std::int64_t delay = 1000;
  Simulation later(pusher(delay * dt, 0.0));
  for (std::int64_t k = 0; k < delay; ++k) ASSERT_TRUE(later.step());
  EXPECT_EQ(later.system().walls[0].pose.centre.x(), 0.0);
  EXPECT_EQ(later.system().particles.velocity(0, 0), 0.0);
  const std::int64_t steps = std::llround(5e-3 / dt);
  for (std::int64_t k = 1; k <= steps; ++k) {
    ASSERT_TRUE(now.step()) << now.status().reason;
    ASSERT_TRUE(later.step()) << later.status().reason;
    if (k % 100 == 0) expect_same(sample(now), sample(later), k);
  }
}

}  // namespace
}  // namespace demcal
