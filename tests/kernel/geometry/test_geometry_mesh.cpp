// TriangleMesh::from_triangles: welding, dropped degenerate triangles, edges, normals and adjacency.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "tests/kernel/geometry/geometry_test_shapes.hpp"
#include "kernel/geometry/triangle_mesh.hpp"

namespace demcal::geometry {
namespace {

using Soup = std::vector<std::array<Vec3, 3>>;

// Cube [-size/2, size/2]^3, each face split into n x n quads.
Soup cube_soup(int n, double size = 1.0) { return test_shapes::cube_soup(n, Vec3::Constant(-0.5 * size), size); }

void expect_consistent_topology(const TriangleMesh& m) {
  ASSERT_EQ(m.triangle_edges.size(), m.triangles.size());
  ASSERT_EQ(m.face_normals.size(), m.triangles.size());
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    const Vec3 n = (m.vertices[tri[1]] - m.vertices[tri[0]]).cross(m.vertices[tri[2]] - m.vertices[tri[0]]);
    EXPECT_NEAR(m.face_normals[t].norm(), 1.0, 1e-14);
    EXPECT_GT(m.face_normals[t].dot(n), 0.0) << "normal follows the right-hand rule of the winding";
    for (int k = 0; k < 3; ++k) {
      const auto& e = m.edges[m.triangle_edges[t][k]];
      EXPECT_EQ(e[0], std::min(tri[k], tri[(k + 1) % 3]));
      EXPECT_EQ(e[1], std::max(tri[k], tri[(k + 1) % 3]));
      const auto around_edge = m.triangles_of_edge(m.triangle_edges[t][k]);
      EXPECT_TRUE(std::find(around_edge.begin(), around_edge.end(), static_cast<int>(t)) !=
                  around_edge.end());
      const auto around_vertex = m.triangles_of_vertex(tri[k]);
      EXPECT_TRUE(std::find(around_vertex.begin(), around_vertex.end(), static_cast<int>(t)) !=
                  around_vertex.end());
    }
  }
  for (std::size_t v = 0; v < m.vertices.size(); ++v)
    for (const int e : m.edges_of_vertex(static_cast<int>(v)))
      EXPECT_TRUE(m.edges[e][0] == static_cast<int>(v) || m.edges[e][1] == static_cast<int>(v));
  EXPECT_EQ(m.edge_triangle_list.size(), 3 * m.triangles.size());
  EXPECT_EQ(m.vertex_triangle_list.size(), 3 * m.triangles.size());
  EXPECT_EQ(m.vertex_edge_list.size(), 2 * m.edges.size());
}

TEST(GeometryTriangleMesh, CubeTopology) {
  const TriangleMesh m = TriangleMesh::from_triangles(cube_soup(1));
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_EQ(m.edges.size(), 18u);
  EXPECT_EQ(m.triangles.size(), 12u);
  expect_consistent_topology(m);
  for (std::size_t e = 0; e < m.edges.size(); ++e)
    EXPECT_EQ(m.triangles_of_edge(static_cast<int>(e)).size(), 2u) << "closed surface";
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    const Vec3 centroid = (m.vertices[tri[0]] + m.vertices[tri[1]] + m.vertices[tri[2]]) / 3.0;
    EXPECT_NEAR(m.face_normals[t].dot(centroid), 0.5, 1e-12) << "outward, axis-aligned";
  }
  EXPECT_LE((m.bbox_min - Vec3::Constant(-0.5)).norm(), 1e-15);
  EXPECT_LE((m.bbox_max - Vec3::Constant(0.5)).norm(), 1e-15);
  EXPECT_NEAR(m.tolerance, TriangleMesh::relative_tolerance * std::sqrt(3.0), 1e-20);
}

TEST(GeometryTriangleMesh, TessellatedCubeIsAClosedManifold) {
  const TriangleMesh m = TriangleMesh::from_triangles(cube_soup(4));
  EXPECT_EQ(m.triangles.size(), 192u);
  EXPECT_EQ(m.edges.size(), 288u);
  EXPECT_EQ(m.vertices.size(), 98u);  // Euler: V - E + F = 2
  expect_consistent_topology(m);
}

TEST(GeometryTriangleMesh, WeldsCornersWithinToleranceOnly) {
  Soup soup = cube_soup(1);
  Soup jittered = soup;
  for (auto& tri : jittered)
    for (Vec3& p : tri) p += Vec3(1e-12, -1e-12, 1e-12);  // below 1e-9 x diagonal: the same corner
  jittered.insert(jittered.end(), soup.begin(), soup.end());
  EXPECT_EQ(TriangleMesh::from_triangles(jittered).vertices.size(), 8u);

  soup[0][0] += Vec3(1e-6, 0.0, 0.0);  // far above the tolerance: a separate vertex
  EXPECT_EQ(TriangleMesh::from_triangles(soup).vertices.size(), 9u);
}

TEST(GeometryTriangleMesh, DropsDegenerateTrianglesAndTheirVertices) {
  const Soup soup = {
      {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)},
      {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)},        // collinear
      {Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(0, 0, 5)},        // repeated corner
      {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 1e-13, 0)},  // height far below tolerance
  };
  const TriangleMesh m = TriangleMesh::from_triangles(soup);
  ASSERT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.vertices.size(), 3u);
  EXPECT_EQ(m.edges.size(), 3u);
  EXPECT_LE((m.face_normals[0] - Vec3::UnitZ()).norm(), 1e-15);
  expect_consistent_topology(m);
}

TEST(GeometryTriangleMesh, EmptyAndInvalidInput) {
  EXPECT_TRUE(TriangleMesh::from_triangles({}).triangles.empty());
  const Soup point = {{Vec3(1, 1, 1), Vec3(1, 1, 1), Vec3(1, 1, 1)}};
  EXPECT_TRUE(TriangleMesh::from_triangles(point).triangles.empty());
  const Soup bad = {{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, std::nan(""), 0)}};
  EXPECT_THROW(TriangleMesh::from_triangles(bad), std::invalid_argument);
}

}  // namespace
}  // namespace demcal::geometry
