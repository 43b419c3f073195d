// Closest point on a triangle: every Voronoi region, region borders, and random triangles against a
// brute-force search over a dense sampling of the triangle.
#include <gtest/gtest.h>

#include <random>

#include "kernel/geometry/closest_point.hpp"

namespace demcal::geometry {
namespace {

const Vec3 kA(0.0, 0.0, 0.0);
const Vec3 kB(1.0, 0.0, 0.0);
const Vec3 kC(0.0, 1.0, 0.0);

void expect_near(const Vec3& got, const Vec3& want, double tol = 1e-12) {
  EXPECT_LE((got - want).norm(), tol) << "got " << got.transpose() << ", want " << want.transpose();
}

struct RegionCase {
  const char* name;
  Vec3 p;
  Vec3 point;
  MeshFeature feature;
  int index;
};

TEST(GeometryClosestPoint, EachOfTheSevenRegions) {
  const RegionCase cases[] = {
      {"face", Vec3(0.2, 0.2, 0.5), Vec3(0.2, 0.2, 0.0), MeshFeature::Face, -1},
      {"vertex a", Vec3(-1.0, -1.0, 0.3), kA, MeshFeature::Vertex, 0},
      {"vertex b", Vec3(2.0, -0.5, 0.0), kB, MeshFeature::Vertex, 1},
      {"vertex c", Vec3(-0.5, 2.0, 1.0), kC, MeshFeature::Vertex, 2},
      {"edge ab", Vec3(0.5, -1.0, 0.2), Vec3(0.5, 0.0, 0.0), MeshFeature::Edge, 0},
      {"edge bc", Vec3(1.0, 1.0, 0.1), Vec3(0.5, 0.5, 0.0), MeshFeature::Edge, 1},
      {"edge ca", Vec3(-1.0, 0.25, -0.3), Vec3(0.0, 0.25, 0.0), MeshFeature::Edge, 2},
  };
  for (const RegionCase& c : cases) {
    SCOPED_TRACE(c.name);
    const TrianglePoint r = closest_point_on_triangle(c.p, kA, kB, kC);
    expect_near(r.point, c.point);
    EXPECT_EQ(r.feature, c.feature);
    EXPECT_EQ(r.index, c.index);
    // The barycentric weights reproduce the point.
    expect_near(r.barycentric[0] * kA + r.barycentric[1] * kB + r.barycentric[2] * kC, r.point);
    EXPECT_NEAR(r.barycentric.sum(), 1.0, 1e-15);
  }
}

TEST(GeometryClosestPoint, BordersGoToTheLowerDimensionalFeature) {
  // Exactly above an edge: the edge, not the face.
  TrianglePoint r = closest_point_on_triangle(Vec3(0.5, 0.0, 1.0), kA, kB, kC);
  EXPECT_EQ(r.feature, MeshFeature::Edge);
  EXPECT_EQ(r.index, 0);
  // Exactly above a vertex: the vertex.
  r = closest_point_on_triangle(Vec3(1.0, 0.0, 1.0), kA, kB, kC);
  EXPECT_EQ(r.feature, MeshFeature::Vertex);
  EXPECT_EQ(r.index, 1);
  // On the face itself: the point, at distance zero.
  r = closest_point_on_triangle(Vec3(0.25, 0.25, 0.0), kA, kB, kC);
  EXPECT_EQ(r.feature, MeshFeature::Face);
  expect_near(r.point, Vec3(0.25, 0.25, 0.0));
}

TEST(GeometryClosestPoint, RandomTrianglesMatchDenseSampling) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto random_vec = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  constexpr int kSteps = 60;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 a = random_vec(), b = random_vec(), c = random_vec();
    const Vec3 p = 2.0 * random_vec();
    const TrianglePoint r = closest_point_on_triangle(p, a, b, c);
    double best = 1e300;
    for (int i = 0; i <= kSteps; ++i)
      for (int j = 0; i + j <= kSteps; ++j) {
        const double v = static_cast<double>(i) / kSteps, w = static_cast<double>(j) / kSteps;
        best = std::min(best, (p - (a + v * (b - a) + w * (c - a))).norm());
      }
    const double got = (p - r.point).norm();
    // Never farther than any sample, and the sampling is fine enough to come within a small margin.
    EXPECT_LE(got, best + 1e-12) << "trial " << trial;
    EXPECT_GE(got, best - 0.1) << "trial " << trial;
    expect_near(r.barycentric[0] * a + r.barycentric[1] * b + r.barycentric[2] * c, r.point, 1e-12);
    EXPECT_GE(r.barycentric.minCoeff(), -1e-12);
  }
}

}  // namespace
}  // namespace demcal::geometry
