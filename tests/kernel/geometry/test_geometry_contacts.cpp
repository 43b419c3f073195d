// Sphere-mesh contacts: one contact per physical touch on shared edges, shared vertices, flat faces
// near edges and finely tessellated surfaces; two in a concave corner.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "tests/kernel/geometry/geometry_test_shapes.hpp"
#include "kernel/geometry/mesh_contacts.hpp"

namespace demcal::geometry {
namespace {

using Soup = std::vector<std::array<Vec3, 3>>;

// Appends a triangle wound so that its normal points along `outward`.
void add_triangle(Soup& soup, const Vec3& a, Vec3 b, Vec3 c, const Vec3& outward) {
  if ((b - a).cross(c - a).dot(outward) < 0.0) std::swap(b, c);
  soup.push_back({a, b, c});
}

// Quad p00 p10 p11 p01 as two triangles split along p00-p11.
void add_quad(Soup& soup, const Vec3& p00, const Vec3& p10, const Vec3& p11, const Vec3& p01,
              const Vec3& outward) {
  add_triangle(soup, p00, p10, p11, outward);
  add_triangle(soup, p00, p11, p01, outward);
}

// Unit square in z = 0 made of two triangles; the diagonal runs from (0,0) to (1,1).
TriangleMesh flat_quad() {
  Soup soup;
  add_quad(soup, Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), Vec3::UnitZ());
  return TriangleMesh::from_triangles(soup);
}

// Six triangles around a centre vertex at height `apex` above a unit hexagon in z = 0.
TriangleMesh hex_fan(double apex) {
  Soup soup;
  const double pi = std::acos(-1.0);
  for (int k = 0; k < 6; ++k) {
    const Vec3 r0(std::cos(k * pi / 3), std::sin(k * pi / 3), 0.0);
    const Vec3 r1(std::cos((k + 1) * pi / 3), std::sin((k + 1) * pi / 3), 0.0);
    add_triangle(soup, Vec3(0, 0, apex), r0, r1, Vec3::UnitZ());
  }
  return TriangleMesh::from_triangles(soup);
}

// Cube [-0.5, 0.5]^3, each face split into n x n quads.
TriangleMesh tessellated_cube(int n) {
  return TriangleMesh::from_triangles(test_shapes::cube_soup(n, Vec3::Constant(-0.5), 1.0));
}

std::vector<MeshContact> contacts_of(const TriangleMesh& mesh, const Vec3& centre, double radius) {
  std::vector<int> all(mesh.triangles.size());
  std::iota(all.begin(), all.end(), 0);
  std::vector<MeshContact> out;
  sphere_mesh_contacts(mesh, centre, radius, all.data(), static_cast<int>(all.size()), out);
  return out;
}

int find_vertex(const TriangleMesh& mesh, const Vec3& p) {
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    if ((mesh.vertices[v] - p).norm() < 1e-12) return static_cast<int>(v);
  return -1;
}

int find_edge(const TriangleMesh& mesh, const Vec3& p, const Vec3& q) {
  const int a = find_vertex(mesh, p), b = find_vertex(mesh, q);
  for (std::size_t e = 0; e < mesh.edges.size(); ++e)
    if (mesh.edges[e][0] == std::min(a, b) && mesh.edges[e][1] == std::max(a, b)) return static_cast<int>(e);
  return -1;
}

void expect_vec_near(const Vec3& got, const Vec3& want, double tol) {
  EXPECT_LE((got - want).norm(), tol) << "got " << got.transpose() << ", want " << want.transpose();
}

TEST(MeshContacts, RoofRidgeGivesOneEdgeContact) {
  // Two faces meeting at 90 degrees along the ridge x = z = 0, normals (-1,0,1)/sqrt2 and (1,0,1)/sqrt2.
  Soup soup;
  add_triangle(soup, Vec3(0, -1, 0), Vec3(0, 1, 0), Vec3(-1, 0, -1), Vec3(-1, 0, 1));
  add_triangle(soup, Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(1, 0, -1), Vec3(1, 0, 1));
  const TriangleMesh roof = TriangleMesh::from_triangles(soup);
  const int ridge = find_edge(roof, Vec3(0, -1, 0), Vec3(0, 1, 0));

  for (const Vec3& centre : {Vec3(0, 0.2, 0.3), Vec3(0.1, -0.3, 0.3), Vec3(-0.2, 0.0, 0.3)}) {
    SCOPED_TRACE(centre.transpose());
    const auto c = contacts_of(roof, centre, 0.5);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].feature, MeshFeature::Edge);
    EXPECT_EQ(c[0].feature_id, ridge);
    EXPECT_EQ(c[0].triangle, 0);
    const Vec3 on_ridge(0.0, centre.y(), 0.0);
    expect_vec_near(c[0].point, on_ridge, 1e-14);
    EXPECT_NEAR(c[0].distance, (centre - on_ridge).norm(), 1e-14);
    expect_vec_near(c[0].normal, (centre - on_ridge).normalized(), 1e-13);
  }

  // Beyond 45 degrees the centre is over the left face: one face contact, the ridge is not repeated.
  const Vec3 centre(-0.3, 0.0, 0.1);
  const auto c = contacts_of(roof, centre, 0.5);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].feature, MeshFeature::Face);
  EXPECT_EQ(c[0].feature_id, 0);
  const Vec3 n = Vec3(-1, 0, 1).normalized();
  EXPECT_NEAR(c[0].distance, (centre - Vec3(0, 0, 0)).dot(n), 1e-14);
  expect_vec_near(c[0].normal, n, 1e-13);
}

TEST(MeshContacts, FlatQuadDiagonalGivesOneContact) {
  const TriangleMesh quad = flat_quad();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> along(0.05, 0.95);
  for (int i = 0; i < 200; ++i) {
    const double s = along(rng);
    const Vec3 centre(s, s, 0.1);  // over the diagonal, whatever rounding makes of "over"
    const auto c = contacts_of(quad, centre, 0.2);
    ASSERT_EQ(c.size(), 1u) << "s = " << s;
    EXPECT_NEAR(c[0].distance, 0.1, 1e-15);
    expect_vec_near(c[0].normal, Vec3::UnitZ(), 1e-13);
    expect_vec_near(c[0].point, Vec3(s, s, 0.0), 1e-15);
  }
  const auto c = contacts_of(quad, Vec3(0.5, 0.5, 0.1), 0.2);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].feature, MeshFeature::Edge);
  EXPECT_EQ(c[0].feature_id, find_edge(quad, Vec3(0, 0, 0), Vec3(1, 1, 0)));
}

TEST(MeshContacts, FlatFaceNearAnEdgeGivesOneFaceContact) {
  const TriangleMesh quad = flat_quad();
  // Over triangle 0 (below the diagonal), 0.035 from the diagonal: triangle 1 sees the diagonal edge
  // within reach, and that must not add a second contact.
  const Vec3 centre(0.6, 0.55, 0.1);
  const auto c = contacts_of(quad, centre, 0.2);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].feature, MeshFeature::Face);
  EXPECT_EQ(c[0].triangle, 0);
  EXPECT_NEAR(c[0].distance, 0.1, 1e-15);
  expect_vec_near(c[0].point, Vec3(0.6, 0.55, 0.0), 1e-15);
  expect_vec_near(c[0].normal, Vec3::UnitZ(), 1e-13);
}

TEST(MeshContacts, SharedVertexOfSixTrianglesGivesOneContact) {
  for (const double apex : {0.0, 0.5}) {
    SCOPED_TRACE(apex == 0.0 ? "flat fan" : "pyramid apex");
    const TriangleMesh fan = hex_fan(apex);
    const int centre_vertex = find_vertex(fan, Vec3(0, 0, apex));
    const auto c = contacts_of(fan, Vec3(0, 0, apex + 0.1), 0.2);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].feature, MeshFeature::Vertex);
    EXPECT_EQ(c[0].feature_id, centre_vertex);
    EXPECT_EQ(c[0].triangle, 0);
    EXPECT_NEAR(c[0].distance, 0.1, 1e-15);
    expect_vec_near(c[0].normal, Vec3::UnitZ(), 1e-13);

    // Slightly off the vertex, in every direction and at scales from rounding noise up: still one.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> angle(0.0, 2.0 * std::acos(-1.0));
    for (const double offset : {1e-15, 1e-12, 1e-9, 1e-6, 1e-3, 3e-2}) {
      for (int i = 0; i < 50; ++i) {
        const double phi = angle(rng);
        const Vec3 centre(offset * std::cos(phi), offset * std::sin(phi), apex + 0.1);
        ASSERT_EQ(contacts_of(fan, centre, 0.2).size(), 1u) << "offset " << offset << " phi " << phi;
      }
    }
  }
}

TEST(MeshContacts, ConcaveCornerGivesTwoContacts) {
  // Floor z = 0 (normal +z) meeting a wall x = 0 (normal +x).
  Soup soup;
  add_quad(soup, Vec3(0, -1, 0), Vec3(1, -1, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), Vec3::UnitZ());
  add_quad(soup, Vec3(0, -1, 0), Vec3(0, 1, 0), Vec3(0, 1, 1), Vec3(0, -1, 1), Vec3::UnitX());
  const TriangleMesh corner = TriangleMesh::from_triangles(soup);

  const auto c = contacts_of(corner, Vec3(0.1, 0.3, 0.15), 0.2);
  ASSERT_EQ(c.size(), 2u);
  int floor = -1, wall = -1;
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(c[i].feature, MeshFeature::Face);
    (c[i].normal.z() > 0.5 ? floor : wall) = i;
  }
  ASSERT_GE(floor, 0);
  ASSERT_GE(wall, 0);
  EXPECT_NEAR(c[floor].distance, 0.15, 1e-15);
  expect_vec_near(c[floor].normal, Vec3::UnitZ(), 1e-13);
  EXPECT_NEAR(c[wall].distance, 0.1, 1e-15);
  expect_vec_near(c[wall].normal, Vec3::UnitX(), 1e-13);

  // Near the corner but clear of the wall: the floor alone.
  const auto one = contacts_of(corner, Vec3(0.3, 0.0, 0.15), 0.2);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].feature, MeshFeature::Face);
  expect_vec_near(one[0].normal, Vec3::UnitZ(), 1e-13);
}

TEST(MeshContacts, SphereOnFinelyTessellatedPlateGivesOneContact) {
  // 10 x 10 quads with jittered interior vertices: spheres larger than the triangles overlap the
  // edges and vertices of many triangles that do not contain the contact point.
  constexpr int n = 10;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.3 / n, 0.3 / n);
  std::vector<Vec3> grid((n + 1) * (n + 1));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      Vec3 p(static_cast<double>(i) / n, static_cast<double>(j) / n, 0.0);
      if (i > 0 && i < n && j > 0 && j < n) p += Vec3(jitter(rng), jitter(rng), 0.0);
      grid[i * (n + 1) + j] = p;
    }
  Soup soup;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      add_quad(soup, grid[i * (n + 1) + j], grid[(i + 1) * (n + 1) + j], grid[(i + 1) * (n + 1) + j + 1],
               grid[i * (n + 1) + j + 1], Vec3::UnitZ());
  const TriangleMesh plate = TriangleMesh::from_triangles(soup);

  std::uniform_real_distribution<double> inside(0.25, 0.75), height(0.001, 0.05), extra(0.001, 0.15);
  std::vector<Vec3> centres;
  for (int i = 0; i < 500; ++i) centres.emplace_back(inside(rng), inside(rng), height(rng));
  for (int i = 3; i <= 7; ++i)  // exactly over vertices and edge midpoints
    for (int j = 3; j <= 7; ++j) {
      const Vec3& p = grid[i * (n + 1) + j];
      const Vec3& q = grid[(i + 1) * (n + 1) + j + 1];
      centres.push_back(p + Vec3(0, 0, 0.02));
      centres.push_back(0.5 * (p + q) + Vec3(0, 0, 0.02));
    }
  for (const Vec3& centre : centres) {
    const auto c = contacts_of(plate, centre, centre.z() + extra(rng));
    ASSERT_EQ(c.size(), 1u) << "centre " << centre.transpose();
    EXPECT_NEAR(c[0].distance, centre.z(), 1e-14);
    expect_vec_near(c[0].normal, Vec3::UnitZ(), 1e-12);
    expect_vec_near(c[0].point, Vec3(centre.x(), centre.y(), 0.0), 1e-14);
  }
}

TEST(MeshContacts, ConvexTessellatedCubeGivesTheClosestPointOnly) {
  // Outside a convex surface the distance has one local minimum: exactly one contact, at the point
  // the box itself gives, whether that lies on a face, a cube edge or a cube corner.
  const TriangleMesh cube = tessellated_cube(4);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-0.8, 0.8), extra(0.001, 0.3);
  std::vector<Vec3> centres = {Vec3(0.25, 0.0, 0.6), Vec3(0.6, 0.6, 0.25),     Vec3(0.6, 0.6, 0.6),
                               Vec3(0.5, 0.5, 0.7),  Vec3(0.125, 0.125, 0.55), Vec3(0.7, -0.25, 0.5)};
  while (centres.size() < 600) {
    const Vec3 p(u(rng), u(rng), u(rng));
    if (p.cwiseAbs().maxCoeff() > 0.5) centres.push_back(p);
  }
  for (const Vec3& centre : centres) {
    const Vec3 closest = centre.cwiseMax(Vec3::Constant(-0.5)).cwiseMin(Vec3::Constant(0.5));
    const double d = (centre - closest).norm();
    const auto c = contacts_of(cube, centre, d + extra(rng));
    ASSERT_EQ(c.size(), 1u) << "centre " << centre.transpose();
    EXPECT_NEAR(c[0].distance, d, 1e-14);
    expect_vec_near(c[0].point, closest, 1e-14);
    expect_vec_near(c[0].normal, (centre - closest) / d, 1e-12);
  }
}

TEST(MeshContacts, OutOfReachAndTouchingExactly) {
  const TriangleMesh quad = flat_quad();
  EXPECT_TRUE(contacts_of(quad, Vec3(0.5, 0.2, 0.3), 0.2).empty());
  EXPECT_TRUE(contacts_of(quad, Vec3(0.5, 0.2, 0.2), 0.2).empty()) << "zero overlap is no contact";
  EXPECT_TRUE(contacts_of(quad, Vec3(1.3, 0.5, 0.0), 0.2).empty()) << "beside the quad, in its plane";
  EXPECT_EQ(contacts_of(quad, Vec3(0.5, 0.2, 0.1999), 0.2).size(), 1u);
}

TEST(MeshContacts, CentreOnTheSurfaceUsesTheFaceNormal) {
  const TriangleMesh quad = flat_quad();
  const auto c = contacts_of(quad, Vec3(0.7, 0.2, 0.0), 0.05);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_LE(c[0].distance, 1e-15);
  expect_vec_near(c[0].normal, Vec3::UnitZ(), 0.0);
}

TEST(MeshContacts, AppendsAndIgnoresCandidateOrder) {
  const TriangleMesh cube = tessellated_cube(3);
  const Vec3 centre(0.45, 0.4, 0.2);  // inside, near a cube edge: two faces touched from within
  std::vector<int> order(cube.triangles.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<MeshContact> sorted_out;
  sphere_mesh_contacts(cube, centre, 0.2, order.data(), static_cast<int>(order.size()), sorted_out);
  ASSERT_EQ(sorted_out.size(), 2u);

  std::mt19937 rng(1);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<MeshContact> out(1);  // a caller's earlier contact stays in front
  out[0].triangle = 12345;
  sphere_mesh_contacts(cube, centre, 0.2, order.data(), static_cast<int>(order.size()), out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].triangle, 12345);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(out[i + 1].triangle, sorted_out[i].triangle);
    EXPECT_EQ(out[i + 1].feature, sorted_out[i].feature);
    EXPECT_EQ(out[i + 1].feature_id, sorted_out[i].feature_id);
    EXPECT_EQ(out[i + 1].distance, sorted_out[i].distance);
  }
}

}  // namespace
}  // namespace demcal::geometry
