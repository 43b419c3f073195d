// Plane and cylinder walls: contact normal and overlap from the geometry, and prescribed motion.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/kernel/kernel_test_support.hpp"

namespace demcal {
namespace {

Wall cylinder(double radius, double length) {
  Wall w;
  w.name = "drum";
  w.kind = WallKind::Cylinder;
  w.point = Vec3::Zero();
  w.axis_dir = Vec3::UnitZ();
  w.cyl_radius = radius;
  w.length = length;
  return w;
}

TEST(CylinderWall, SphereInsideTouchesInnerSurface) {
  const Wall w = cylinder(0.05, 0.1);
  std::vector<geometry::MeshContact> scratch;
  std::vector<WallContactPoint> out;
  // Centre 0.046 m from the axis: a 5 mm sphere overlaps the inside surface by 1 mm.
  wall_contacts(w, w.pose_at(0), Vec3(0.0, 0.046, 0.05), 0.005, nullptr, 0, scratch, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(0.005 - out[0].distance, 0.001, 1e-12);
  EXPECT_NEAR(out[0].normal.y(), -1.0, 1e-12);  // pushes the sphere back towards the axis
  out.clear();
  wall_contacts(w, w.pose_at(0), Vec3(0.0, 0.02, 0.05), 0.005, nullptr, 0, scratch, out);
  EXPECT_TRUE(out.empty());
  // Beyond the open end: no contact.
  wall_contacts(w, w.pose_at(0), Vec3(0.0, 0.046, 0.12), 0.005, nullptr, 0, scratch, out);
  EXPECT_TRUE(out.empty());
}

TEST(CylinderWall, HoldsSettlingSpheres) {
  Interaction in;
  System s = testing::one_material_system(testing::kGlass, in, {}, Vec3(0, 0, -9.81));
  testing::add_plane(s, Vec3::Zero(), Vec3::UnitZ());
  WallState drum;
  drum.wall = cylinder(0.012, 0.1);
  s.walls.push_back(drum);
  for (int k = 0; k < 6; ++k)
    s.particles.add_sphere(Vec3(0.006 * std::cos(k), 0.006 * std::sin(k), 0.005 + 0.011 * k), Vec3(0.3, 0.2, 0), Vec3::Zero(),
                           0.005, 2500.0, 0, false);
  testing::set_step(s, 0.2);
  Simulation sim(std::move(s));
  for (int k = 0; k < 20000; ++k) ASSERT_TRUE(sim.step()) << sim.status().reason;
  const auto& P = sim.system().particles;
  for (int i = 0; i < P.size(); ++i) {
    EXPECT_LT(std::hypot(P.position(0, i), P.position(1, i)), 0.012 - 0.005 + 1e-4);
    EXPECT_GT(P.position(2, i), 0.005 - 1e-4);
  }
}

TEST(PlaneWall, TranslatesAndRotatesAsPrescribed) {
  Wall w;
  w.kind = WallKind::Plane;
  w.point = Vec3::Zero();
  w.normal = Vec3::UnitX();
  w.motion.velocity = Vec3(0, 0, 2.0);
  w.motion.axis = Vec3::UnitZ();
  w.motion.angular_speed = M_PI / 2;  // a quarter turn per second
  const WallPose pose = w.pose_at(1.0);
  EXPECT_NEAR((pose.centre - Vec3(0, 0, 2.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((pose.rotation * Vec3::UnitX() - Vec3::UnitY()).norm(), 0.0, 1e-12);
  // Surface velocity at 1 m from the axis: translation plus omega x r.
  EXPECT_NEAR((w.velocity_at(pose, Vec3(1, 0, 2)) - Vec3(0, M_PI / 2, 2.0)).norm(), 0.0, 1e-12);
  std::vector<geometry::MeshContact> scratch;
  std::vector<WallContactPoint> out;
  // After the quarter turn the plane's normal is +y: a sphere at y = 0.004 overlaps it by 1 mm.
  wall_contacts(w, pose, Vec3(0.3, 0.004, 2.0), 0.005, nullptr, 0, scratch, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].normal.y(), 1.0, 1e-12);
  EXPECT_NEAR(0.005 - out[0].distance, 0.001, 1e-12);
}

}  // namespace
}  // namespace demcal
