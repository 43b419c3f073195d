// cube_root, the contact laws' vectorisable cube root, against std::cbrt.
// Tolerance 4 ulp: the root's last correction y - (y^3 - x) / (3 y^2) rounds y^3, which leaves up to
// that much (4 ulp was the worst of 2e7 samples over every exponent); a relative 1e-15 is far below
// anything a contact law's inputs carry.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include "kernel/contact/cube_root.hpp"

namespace demcal::contact {
namespace {

std::int64_t ulps_apart(double a, double b) {
  std::int64_t ia, ib;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  return ia > ib ? ia - ib : ib - ia;
}

TEST(CubeRoot, WithinFourUlpOfTheLibraryOverEveryExponent) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> exponent(-1074.0, 1023.0), unit(0.0, 1.0);
  std::int64_t worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = i % 2 ? std::exp2(exponent(rng)) : unit(rng);
    worst = std::max(worst, ulps_apart(cube_root(x), std::cbrt(x)));
  }
  EXPECT_LE(worst, 4);
}

TEST(CubeRoot, ExactWherePowersOfEightAndSmallCubesAre) {
  EXPECT_EQ(cube_root(0.0), 0.0);
  EXPECT_EQ(cube_root(1.0), 1.0);
  EXPECT_EQ(cube_root(8.0), 2.0);
  EXPECT_EQ(cube_root(0.125), 0.5);
  EXPECT_EQ(cube_root(0x1p-1071), 0x1p-357);  // subnormal
  EXPECT_EQ(cube_root(0x1p1020), 0x1p340);
  for (int k = 2; k < 200; ++k) EXPECT_EQ(cube_root(double(k) * k * k), double(k)) << k;
}

TEST(CubeRoot, IncreasingAcrossTheReductionsSeams) {
  // The reductions switch at powers of 8: the root must not step back where they do.
  for (int e = -1020; e <= 1020; e += 3) {
    const double seam = std::ldexp(1.0, e);
    EXPECT_LE(cube_root(std::nextafter(seam, 0.0)), cube_root(seam)) << e;
    EXPECT_LE(cube_root(seam), cube_root(std::nextafter(seam, 2.0 * seam))) << e;
  }
}

}  // namespace
}  // namespace demcal::contact
