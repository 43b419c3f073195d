#pragma once

#include "doe/design.hpp"

#include <cstdint>

namespace demcal::doe {

// Highest dimension for which direction numbers are embedded.
constexpr int kSobolMaxDimensions = 32;

// First n points of the d-dimensional Sobol sequence (Sobol' 1967) with the
// Joe-Kuo direction numbers new-joe-kuo-6.21201 (Joe & Kuo 2008, SIAM J. Sci.
// Comput. 30), generated in Gray-code order (Antonov & Saleev 1979).
//
// Unscrambled, the sequence starts at index 1 and skips the origin, a
// degenerate corner point that is useless as a simulation run: in 2-D it
// reads (0.5, 0.5), (0.75, 0.25), (0.25, 0.75), (0.375, 0.375), ...; seed is
// ignored.
//
// Scrambled, the sequence starts at index 0 so that the first 2^m points keep
// the (t, m, d)-net property, and every coordinate receives an Owen nested
// uniform scramble (Owen 1995): digit k is flipped by a random bit drawn from
// a hash of (seed, dimension, k, the k preceding digits), which is exactly a
// random permutation at every node of the base-2 digit tree, applied to all
// 32 digits, followed by a random tail below the last digit.  Deterministic
// in seed; the result lies in [0, 1).
//
// Throws std::invalid_argument unless n > 0 and 1 <= d <= kSobolMaxDimensions.
Design sobol(int n, int d, std::uint64_t seed, bool scramble = true);

}  // namespace demcal::doe
