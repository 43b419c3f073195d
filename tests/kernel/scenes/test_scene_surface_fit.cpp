// The heap-surface fit recovers the slope of a synthetic cone, ignoring its rounded apex and the toe,
// and on a cone built of particles its radius and angle follow the cone, not the radial bins.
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
    // Where the profile drops to the toe height: 0.1 m less toe / tan(angle). Within half a bin: the
    // profile is interpolated linearly across the sharp foot of this cone, which rounds the corner.
    EXPECT_NEAR(fit.heap_radius, 0.1 - 0.002 / std::tan(angle * M_PI / 180.0), 0.0025) << angle;
    EXPECT_NEAR(fit.heap_height, 0.85 * 0.1 * std::tan(angle * M_PI / 180.0), 1e-3) << angle;
  }
}

// A heap of particles of diameter d: one sphere top per lattice site of pitch d (jittered by d / 5
// horizontally and d / 10 vertically) on a cone of slope `angle_deg` and foot radius `radius`, with two
// layers of buried particles under it and a single loose layer beyond the foot, as a settled heap has.
std::vector<Vec3> particle_cone(double angle_deg, double radius, double d, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double t = std::tan(angle_deg * M_PI / 180.0);
  const int n = int(1.4 * radius / d);
  std::vector<Vec3> tops;
  for (int iy = -n; iy <= n; ++iy)
    for (int ix = -n; ix <= n; ++ix) {
      const double x = ix * d + 0.2 * d * u(rng), y = iy * d + 0.2 * d * u(rng);
      const double r = std::hypot(x, y);
      if (r > 1.4 * radius) continue;
      const double z = std::max(0.0, (radius - r) * t) + d + 0.1 * d * u(rng);
      tops.push_back(Vec3(x, y, z));
      for (int below = 1; below <= 2 && z - below * d > 0.5 * d; ++below) tops.push_back(Vec3(x, y, z - below * d));
    }
  return tops;
}

// The fitted line rests on every surface particle in the band, so neither the heap radius nor the angle
// moves in steps of the 8 mm bins as the heap grows by a fifth of a bin at a time.
TEST(SurfaceFit, ParticleHeapIsNotQuantisedByTheBins) {
  const double d = 0.008;
  for (double angle : {25.0, 33.0}) {
    const double t = std::tan(angle * M_PI / 180.0);
    for (int step = 0; step < 5; ++step) {
      const double radius = 0.09 + 0.2 * d * step;
      SurfaceFitOptions o;
      o.base_z = 0.0;
      o.bin_width = d;
      o.toe_height = 1.5 * d;  // one diameter above the loose layer, whose tops are at d
      const SurfaceFit fit = fit_heap_surface(particle_cone(angle, radius, d, unsigned(100 * angle + step)), o);
      ASSERT_TRUE(fit.ok) << angle << " " << radius;
      EXPECT_EQ(fit.sectors_fitted, 8);
      // The profile crosses toe height at radius - (toe - d) / tan(angle); within a quarter of a bin
      // (binned, the radius would be a whole number of bins, up to a bin off).
      EXPECT_NEAR(fit.heap_radius, radius - 0.5 * d / t, 0.25 * d) << angle << " " << radius;
      // About 20 surface particles per sector line, heights scattered by +-d/10: the mean of 8 sectors
      // is within 0.6 degrees (over 3 of its standard errors).
      EXPECT_NEAR(fit.angle_deg, angle, 0.6) << radius;
    }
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
  // The steep side's foot (0.052 m) lies inside the default band of the heap radius (0.09 m); a band
  // to half the radius keeps both sides' lines on their flanks.
  SurfaceFitOptions o = options(0.0);
  o.band_hi = 0.5;
  const SurfaceFit fit = fit_heap_surface(pts, o);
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
