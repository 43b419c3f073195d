// The heap-surface fit recovers the slope of a synthetic cone, ignoring its rounded apex and the toe.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kernel/scenes/surface_fit.hpp"

namespace demcal {
namespace {

// Points scattered over a disk of radius `spread` on a cone of slope `angle_deg` standing on z = base,
// the apex rounded off (capped at 85 % of its height) and a thin layer of loose points beyond the toe.
std::vector<Vec3> cone_points(double angle_deg, double radius, double spread, double base, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double t = std::tan(angle_deg * M_PI / 180.0);
  const double height = radius * t;
  std::vector<Vec3> pts;
  for (int k = 0; k < n; ++k) {
    const double r = spread * std::sqrt(u(rng)), a = 2.0 * M_PI * u(rng);
    double z = r < radius ? std::min(height - r * t, 0.85 * height) : 0.2 * u(rng) * 0.002;
    pts.push_back(Vec3(0.3 + r * std::cos(a), -0.1 + r * std::sin(a), base + z));
  }
  return pts;
}

SurfaceFitOptions options(double base) {
  SurfaceFitOptions o;
  o.axis_point = Vec3(0.3, -0.1, 0.0);
  o.base_z = base;
  o.bin_width = 0.005;
  o.toe_height = 0.002;
  return o;
}

TEST(SurfaceFit, RecoversSyntheticConeSlopes) {
  for (double angle : {12.0, 27.5, 38.0}) {
    const auto pts = cone_points(angle, 0.1, 0.15, 0.02, 40000, unsigned(angle));
    const SurfaceFit fit = fit_heap_surface(pts, options(0.02));
    ASSERT_TRUE(fit.ok) << angle;
    EXPECT_NEAR(fit.angle_deg, angle, 0.5) << angle;
    EXPECT_LT(fit.angle_std_deg, 0.5) << angle;
    EXPECT_EQ(fit.sectors_fitted, 8);
    EXPECT_NEAR(fit.heap_radius, 0.1, 0.0051) << angle;
    EXPECT_NEAR(fit.heap_height, 0.85 * 0.1 * std::tan(angle * M_PI / 180.0), 1e-3) << angle;
  }
}

TEST(SurfaceFit, AsymmetricHeapShowsSpreadOverAzimuth) {
  // Slope 20 degrees for x > 0 and 35 degrees for x < 0: the sectors disagree and the spread says so.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> pts;
  for (int k = 0; k < 40000; ++k) {
    const double r = 0.12 * std::sqrt(u(rng)), a = 2.0 * M_PI * u(rng);
    const double t = std::tan((std::cos(a) > 0 ? 20.0 : 35.0) * M_PI / 180.0);
    const double radius = 0.1 * std::tan(20.0 * M_PI / 180.0) / t;  // same apex height on both sides
    pts.push_back(Vec3(0.3 + r * std::cos(a), -0.1 + r * std::sin(a), r < radius ? (radius - r) * t : 0.0));
  }
  const SurfaceFit fit = fit_heap_surface(pts, options(0.0));
  ASSERT_TRUE(fit.ok);
  EXPECT_GT(fit.angle_std_deg, 3.0);
  EXPECT_GT(fit.angle_deg, 20.0);
  EXPECT_LT(fit.angle_deg, 35.0);
}

TEST(SurfaceFit, FlatLayerHasNoHeap) {
  std::vector<Vec3> pts;
  for (int k = 0; k < 100; ++k) pts.push_back(Vec3(0.3 + 0.001 * k, -0.1, 0.001));
  const SurfaceFit fit = fit_heap_surface(pts, options(0.0));
  EXPECT_FALSE(fit.ok);
  EXPECT_EQ(fit.heap_radius, 0.0);
}

}  // namespace
}  // namespace demcal
