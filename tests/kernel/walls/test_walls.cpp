// Plane and cylinder walls: contact normal and overlap from the geometry (the cylinder's inner and
// outer faces and the rims of its open ends), and prescribed motion.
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

// The contacts a wall at rest makes with a sphere of radius r at `centre`.
std::vector<WallContactPoint> contacts_with(const Wall& w, const Vec3& centre, double r = 0.005) {
  std::vector<geometry::MeshContact> scratch;
  std::vector<WallContactPoint> out;
  wall_contacts(w, w.pose_at(0), centre, r, nullptr, 0, scratch, out);
  return out;
}

TEST(CylinderWall, SphereInsideTouchesInnerSurface) {
  const Wall w = cylinder(0.05, 0.1);
  // Centre 0.046 m from the axis: a 5 mm sphere overlaps the inside surface by 1 mm.
  std::vector<WallContactPoint> out = contacts_with(w, Vec3(0.0, 0.046, 0.05));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(0.005 - out[0].distance, 0.001, 1e-12);
  EXPECT_NEAR(out[0].normal.y(), -1.0, 1e-12);  // pushes the sphere back towards the axis
  EXPECT_TRUE(contacts_with(w, Vec3(0.0, 0.02, 0.05)).empty());
  // Beyond the open end: no contact.
  EXPECT_TRUE(contacts_with(w, Vec3(0.0, 0.046, 0.12)).empty());
}

// The shell has two faces: a sphere just outside the radius, within the cylinder's length, touches
// the outer face and is pushed outward by its small overlap (not taken for one inside, overlapping by
// more than its radius).
TEST(CylinderWall, SphereOutsideTheShellTouchesTheOuterFace) {
  const Wall w = cylinder(0.05, 0.1);
  const std::vector<WallContactPoint> out = contacts_with(w, Vec3(0.0, 0.054, 0.002));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(0.005 - out[0].distance, 0.001, 1e-12);
  EXPECT_NEAR(out[0].normal.y(), 1.0, 1e-12);
  EXPECT_TRUE(contacts_with(w, Vec3(0.0, 0.056, 0.05)).empty());
}

// The contact of a 5 mm sphere at `centre` with the rim circle of radius 0.05 m at height `rim_z`
// (axis z through the origin), from the geometry alone: the closest point of the circle to the centre
// is the circle's point in the centre's azimuth.
struct RimExpectation {
  Vec3 normal;
  double overlap;
};
RimExpectation rim_expectation(const Vec3& centre, double rim_z) {
  const Vec3 radial(centre.x(), centre.y(), 0.0);
  const Vec3 rim = 0.05 * radial.normalized() + Vec3(0, 0, rim_z);
  return {(centre - rim).normalized(), 0.005 - (centre - rim).norm()};
}

TEST(CylinderWall, SphereBelowTheBottomEdgeTouchesTheRim) {
  const Wall w = cylinder(0.05, 0.1);
  // Inside the radius by 2 mm and below the bottom by 3 mm (the case: the centre is past the
  // edge), outside the radius by 3 mm and below by 2 mm, and above the top rim, 2 mm inside, 4 mm up, in
  // another azimuth. Each: one contact, normal from the rim point to the centre, overlap r - distance.
  const std::vector<std::pair<Vec3, double>> cases{{Vec3(0.0, 0.048, -0.003), 0.0},
                                                   {Vec3(0.0, 0.053, -0.002), 0.0},
                                                   {Vec3(0.048 * std::cos(1.0), 0.048 * std::sin(1.0), 0.104), 0.1}};
  for (const auto& [centre, rim_z] : cases) {
    const std::vector<WallContactPoint> out = contacts_with(w, centre);
    ASSERT_EQ(out.size(), 1u) << centre.transpose();
    const RimExpectation e = rim_expectation(centre, rim_z);
    ASSERT_GT(e.overlap, 0.0);
    // Rounding only: the same few operations in another order.
    EXPECT_NEAR(0.005 - out[0].distance, e.overlap, 1e-15) << centre.transpose();
    EXPECT_NEAR((out[0].normal - e.normal).norm(), 0.0, 1e-12) << centre.transpose();
    EXPECT_NEAR((out[0].point + out[0].distance * out[0].normal - centre).norm(), 0.0, 1e-15);
  }
  // The first case by hand: d = (0, -2, -3) mm, |d| = sqrt(13) mm.
  const std::vector<WallContactPoint> out = contacts_with(w, cases[0].first);
  EXPECT_NEAR(0.005 - out[0].distance, 0.005 - std::sqrt(13.0) * 1e-3, 1e-15);
  EXPECT_NEAR(out[0].normal.y(), -2.0 / std::sqrt(13.0), 1e-12);
  EXPECT_NEAR(out[0].normal.z(), -3.0 / std::sqrt(13.0), 1e-12);
  // Below the bottom but farther than a radius from the rim (near the axis, or 6 mm down): no contact.
  EXPECT_TRUE(contacts_with(w, Vec3(0.0, 0.02, -0.003)).empty());
  EXPECT_TRUE(contacts_with(w, Vec3(0.0, 0.05, -0.006)).empty());
  // The neighbour search keeps a sphere that could reach the rim within the skin, and drops one that cannot.
  EXPECT_TRUE(wall_within_reach(w, w.pose_at(0), Vec3(0.0, 0.05, -0.0055), 0.005, 0.001));
  EXPECT_FALSE(wall_within_reach(w, w.pose_at(0), Vec3(0.0, 0.05, -0.0065), 0.005, 0.001));
}

TEST(CylinderWall, RimAndSurfaceContactsMeetAtTheEndPlane) {
  const Wall w = cylinder(0.05, 0.1);
  // A sphere 1 mm inside the surface, just above and just below the bottom end plane: the same contact
  // to within the 1e-9 m it moved.
  const std::vector<WallContactPoint> above = contacts_with(w, Vec3(0.0, 0.046, 1e-9));
  const std::vector<WallContactPoint> below = contacts_with(w, Vec3(0.0, 0.046, -1e-9));
  ASSERT_EQ(above.size(), 1u);
  ASSERT_EQ(below.size(), 1u);
  EXPECT_NEAR(above[0].distance, below[0].distance, 1e-12);
  EXPECT_NEAR((above[0].normal - below[0].normal).norm(), 0.0, 1e-6);
}

TEST(CylinderWall, SphereFallingOntoTheRimFromOutsideIsReflectedAboutTheRimNormal) {
  // No gravity, no friction, restitution 1: a sphere coming straight down 3 mm outside the top rim meets
  // it when its centre is 4 mm above it, so the normal is (0, 3, 4) / 5 and an elastic, frictionless
  // impact reflects the velocity about it: v' = v - 2 (v . n) n. Before rim contact existed the sphere
  // fell past the rim untouched.
  Interaction in;
  in.set(contact::param::friction, 0.0);
  in.set(contact::param::restitution, 1.0);
  System s = testing::one_material_system(testing::kGlass, in, {});
  WallState drum;
  drum.wall = cylinder(0.05, 0.1);
  s.walls.push_back(drum);
  const Vec3 v0(0.0, 0.0, -0.1);
  s.particles.add_sphere(Vec3(0.0, 0.053, 0.1 + 0.0045), v0, Vec3::Zero(), 0.005, 2500.0, 0, false);
  testing::set_step(s, 0.2);
  Simulation sim(std::move(s));
  for (int k = 0; k < 20000; ++k) ASSERT_TRUE(sim.step()) << sim.status().reason;
  const Vec3 n(0.0, 0.6, 0.8);
  const Vec3 expected = v0 - 2.0 * v0.dot(n) * n;
  // The normal turns while the sphere is pressed in (by about the overlap over the distance, well under
  // 1e-3 here), so 1 % of the speed.
  EXPECT_NEAR((Vec3(sim.system().particles.velocity.col(0)) - expected).norm(), 0.0, 1e-3);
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
