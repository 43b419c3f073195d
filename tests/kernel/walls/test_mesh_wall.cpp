// A sphere resting on a mesh gets one contact where it touches an edge shared by two triangles or a
// vertex shared by six, and the wall force is that of a single contact.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/kernel/kernel_test_support.hpp"

namespace demcal {
namespace {

std::shared_ptr<geometry::TriangleMesh> roof() {
  // Two faces meeting at a ridge along x at z = 0, each sloping down at 30 degrees.
  const double s = std::tan(M_PI / 6.0);
  std::vector<std::array<Vec3, 3>> soup{
      {Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, -s)}, {Vec3(-1, 0, 0), Vec3(1, 1, -s), Vec3(-1, 1, -s)},
      {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(-1, -1, -s)}, {Vec3(1, 0, 0), Vec3(-1, -1, -s), Vec3(1, -1, -s)}};
  return std::make_shared<geometry::TriangleMesh>(geometry::TriangleMesh::from_triangles(soup));
}

std::shared_ptr<geometry::TriangleMesh> fan(double apex_height) {
  std::vector<std::array<Vec3, 3>> soup;
  for (int k = 0; k < 6; ++k) {
    const double a0 = k * M_PI / 3, a1 = (k + 1) * M_PI / 3;
    soup.push_back({Vec3(0, 0, apex_height), Vec3(std::cos(a0), std::sin(a0), 0), Vec3(std::cos(a1), std::sin(a1), 0)});
  }
  return std::make_shared<geometry::TriangleMesh>(geometry::TriangleMesh::from_triangles(soup));
}

int contacts_of_sphere_on(std::shared_ptr<geometry::TriangleMesh> mesh, const Vec3& centre, double radius,
                          double* wall_force_z) {
  Interaction in;
  System s = testing::one_material_system(testing::kGlass, in, {});
  WallState w;
  w.wall.name = "mesh";
  w.wall.kind = WallKind::Mesh;
  w.wall.mesh = mesh;
  w.wall.grid = std::make_shared<geometry::TriangleGrid>(*mesh);
  s.walls.push_back(w);
  s.particles.add_sphere(centre, Vec3::Zero(), Vec3::Zero(), radius, 2500.0, 0, true);
  s.particles.inv_mass[0] = 1.0 / s.particles.mass[0];  // held in place by zero velocity, but not "fixed"
  testing::set_step(s, 0.1);
  Simulation sim(std::move(s));
  *wall_force_z = sim.system().walls[0].force.z();
  return sim.system().walls[0].candidates.active[0];
}

TEST(MeshWall, SphereOnSharedEdgeHasOneContact) {
  const double r = 0.01, overlap = 1e-5;
  double fz = 0.0;
  EXPECT_EQ(contacts_of_sphere_on(roof(), Vec3(0, 0, r - overlap), r, &fz), 1);
  // One Hertz contact's force, not two: F = 4/3 E* sqrt(r) overlap^1.5.
  const double e_star = testing::kGlass.young / (2 * (1 - 0.04));
  EXPECT_NEAR(-fz / (4.0 / 3.0 * e_star * std::sqrt(r) * std::pow(overlap, 1.5)), 1.0, 1e-6);
}

TEST(MeshWall, SphereOnVertexSharedBySixHasOneContact) {
  const double r = 0.01, overlap = 1e-5;
  double fz = 0.0;
  EXPECT_EQ(contacts_of_sphere_on(fan(0.0), Vec3(0, 0, r - overlap), r, &fz), 1);  // flat fan
  EXPECT_EQ(contacts_of_sphere_on(fan(0.3), Vec3(0, 0, 0.3 + r - overlap), r, &fz), 1);  // pyramid apex
}

}  // namespace
}  // namespace demcal
