// TriangleGrid: queries equal a brute-force bounding-box test, and feeding its candidates to the
// contact search gives the same contacts as passing every triangle.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "kernel/geometry/mesh_contacts.hpp"
#include "kernel/geometry/triangle_grid.hpp"

namespace demcal::geometry {
namespace {

// Random triangles of widely varying size in [0, 1]^3 (some much larger than the mean).
TriangleMesh random_mesh(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::array<Vec3, 3>> soup;
  for (int i = 0; i < n; ++i) {
    const Vec3 base(u(rng), u(rng), u(rng));
    const double size = (i % 17 == 0) ? 0.8 : 0.02 + 0.1 * u(rng);
    std::array<Vec3, 3> tri;
    for (Vec3& p : tri)
      p = (base + size * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5)).cwiseMax(0.0).cwiseMin(1.0);
    soup.push_back(tri);
  }
  return TriangleMesh::from_triangles(soup);
}

std::vector<int> brute_force(const TriangleMesh& mesh, const Vec3& centre, double reach) {
  std::vector<int> hits;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 lo = mesh.vertices[tri[0]].cwiseMin(mesh.vertices[tri[1]]).cwiseMin(mesh.vertices[tri[2]]);
    const Vec3 hi = mesh.vertices[tri[0]].cwiseMax(mesh.vertices[tri[1]]).cwiseMax(mesh.vertices[tri[2]]);
    bool inside = true;
    for (int a = 0; a < 3; ++a) inside = inside && lo[a] - reach <= centre[a] && centre[a] <= hi[a] + reach;
    if (inside) hits.push_back(static_cast<int>(t));
  }
  return hits;
}

TEST(TriangleGrid, QueriesMatchBruteForce) {
  std::mt19937 rng(21);
  const TriangleMesh mesh = random_mesh(rng, 400);
  ASSERT_GT(mesh.triangles.size(), 350u);
  std::uniform_real_distribution<double> where(-0.3, 1.3), reach_of(0.0, 0.25);
  std::vector<int> got;
  // Default cell size, a hint, and a hint so small that the cell cap must step in.
  for (const double hint : {0.0, 0.1, 1e-6}) {
    const TriangleGrid grid(mesh, hint);
    SCOPED_TRACE(testing::Message() << "hint " << hint << ", cell " << grid.cell_size());
    const auto& d = grid.dims();
    EXPECT_LE(static_cast<double>(d[0]) * d[1] * d[2], 4096.0) << "cells are capped";
    if (hint == 0.1) {
      EXPECT_DOUBLE_EQ(grid.cell_size(), hint);
    }
    for (int i = 0; i < 2000; ++i) {
      const Vec3 centre(where(rng), where(rng), where(rng));
      const double reach = i % 10 == 0 ? 0.0 : reach_of(rng);
      grid.query(centre, reach, got);
      ASSERT_EQ(got, brute_force(mesh, centre, reach))
          << "centre " << centre.transpose() << " reach " << reach;
    }
    // On the boundary of a triangle box: a vertex, exactly `reach` away along an axis.
    for (std::size_t v = 0; v < mesh.vertices.size(); v += 7) {
      const Vec3 centre = mesh.vertices[v] + Vec3(0.0, 0.0, 0.125);
      grid.query(centre, 0.125, got);
      ASSERT_EQ(got, brute_force(mesh, centre, 0.125));
    }
  }
}

TEST(TriangleGrid, EmptyMeshAndFarQueries) {
  const TriangleGrid empty(TriangleMesh{});
  std::vector<int> got = {1, 2, 3};
  empty.query(Vec3::Zero(), 1.0, got);
  EXPECT_TRUE(got.empty());

  std::mt19937 rng(2);
  const TriangleMesh mesh = random_mesh(rng, 50);
  const TriangleGrid grid(mesh);
  grid.query(Vec3(1e30, -1e30, 5.0), 0.1, got);
  EXPECT_TRUE(got.empty());
  grid.query(Vec3(0.5, 0.5, 0.5), 10.0, got);
  EXPECT_EQ(got.size(), mesh.triangles.size());
}

TEST(TriangleGrid, CandidatesGiveTheSameContactsAsAllTriangles) {
  std::mt19937 rng(4);
  const TriangleMesh mesh = random_mesh(rng, 300);
  const TriangleGrid grid(mesh, 0.1);
  std::vector<int> all(mesh.triangles.size());
  std::iota(all.begin(), all.end(), 0);
  std::uniform_real_distribution<double> where(0.0, 1.0), radius_of(0.01, 0.1);
  std::vector<int> candidates;
  std::vector<MeshContact> from_grid, from_all;
  int touching = 0;
  for (int i = 0; i < 500; ++i) {
    const Vec3 centre(where(rng), where(rng), where(rng));
    const double radius = radius_of(rng);
    grid.query(centre, radius, candidates);
    from_grid.clear();
    from_all.clear();
    sphere_mesh_contacts(mesh, centre, radius, candidates.data(), static_cast<int>(candidates.size()),
                         from_grid);
    sphere_mesh_contacts(mesh, centre, radius, all.data(), static_cast<int>(all.size()), from_all);
    ASSERT_EQ(from_grid.size(), from_all.size());
    for (std::size_t k = 0; k < from_all.size(); ++k) {
      EXPECT_EQ(from_grid[k].triangle, from_all[k].triangle);
      EXPECT_EQ(from_grid[k].feature, from_all[k].feature);
      EXPECT_EQ(from_grid[k].feature_id, from_all[k].feature_id);
    }
    touching += !from_all.empty();
  }
  EXPECT_GT(touching, 50) << "the test must exercise real contacts";
}

}  // namespace
}  // namespace demcal::geometry
