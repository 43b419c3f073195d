#pragma once
// The cube root the contact laws take inside the batch loop. std::cbrt is a library call (glibc's
// takes frexp and ldexp besides), and one call keeps the whole loop over contacts scalar; this one
// is plain arithmetic and selects, so the loop still vectorises, and with -ffp-contract=off every
// SIMD width gives the same bits. Within 4 ulp of std::cbrt, a relative 1e-15
// (tests/kernel/contact/test_cube_root.cpp).
//   1. Scale x by exact powers of 8 into [1/8, 1) (greedy over 8^(2^k), k = 8 ... 0: reaches every
//      normal and subnormal double), the root by the matching powers of 2;
//   2. a cubic through four Chebyshev nodes of [1/8, 1) starts within 1.4 % of the root;
//   3. two Halley steps y (y^3 + 2x) / (2 y^3 + x), each cubing the relative error (1e-2 -> 1e-7 ->
//      rounding), and a last Newton correction y - (y^3 - x) / (3 y^2); what is left is the rounding
//      of y^3 in that correction.
#include "kernel/contact/contact_geometry.hpp"

namespace demcal::contact {

namespace cube_root_detail {
// 8^(2^k) and its inverse, and 2^(2^k), for k = 8 ... 0.
inline constexpr double kUp[9] = {0x1p768, 0x1p384, 0x1p192, 0x1p96, 0x1p48, 0x1p24, 0x1p12, 0x1p6, 0x1p3};
inline constexpr double kDown[9] = {0x1p-768, 0x1p-384, 0x1p-192, 0x1p-96, 0x1p-48,
                                    0x1p-24,  0x1p-12,  0x1p-6,   0x1p-3};
inline constexpr double kRootUp[9] = {0x1p256, 0x1p128, 0x1p64, 0x1p32, 0x1p16, 0x1p8, 0x1p4, 0x1p2, 0x1p1};
inline constexpr double kRootDown[9] = {0x1p-256, 0x1p-128, 0x1p-64, 0x1p-32, 0x1p-16,
                                        0x1p-8,   0x1p-4,   0x1p-2,  0x1p-1};
}  // namespace cube_root_detail

// x >= 0 and finite [any unit^3] -> x^(1/3).
DEMCAL_FORCE_INLINE double cube_root(double x) {
  using namespace cube_root_detail;
  double r = x, scale = 1.0;
  for (int k = 0; k < 9; ++k) {  // small x up to [1/8, 1)
    const bool small = r < kDown[k];
    r = small ? r * kUp[k] : r;
    scale = small ? scale * kRootDown[k] : scale;
  }
  for (int k = 0; k < 9; ++k) {  // large x down to [1, 8)
    const bool large = r >= kUp[k];
    r = large ? r * kDown[k] : r;
    scale = large ? scale * kRootUp[k] : scale;
  }
  const bool above_one = r >= 1.0;  // [1, 8) -> [1/8, 1)
  r = above_one ? r * 0.125 : r;
  scale = above_one ? scale * 2.0 : scale;
  double y = 0.3583673209302209 + r * (1.315345817852591 + r * (-1.0888337168929574 + r * 0.4166388065364723));
  for (int i = 0; i < 2; ++i) {
    const double y3 = y * y * y;
    y = y * (y3 + 2.0 * r) / (2.0 * y3 + r);
  }
  y -= (y * y * y - r) / (3.0 * y * y);
  return x > 0.0 ? y * scale : 0.0;
}

}  // namespace demcal::contact
