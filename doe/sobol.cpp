#include "doe/sobol.hpp"

#include "doe/random.hpp"

#include <array>
#include <bit>
#include <stdexcept>
#include <string>
#include <vector>

namespace demcal::doe {
namespace {

constexpr int kBits = 32;

// Rows 2..32 of new-joe-kuo-6.21201 (https://web.maths.unsw.edu.au/~fkuo/sobol/):
// degree s of the primitive polynomial, its interior coefficients a (bit
// s-2 is the coefficient of x^(s-1)), and the initial odd integers m_1..m_s.
// Dimension 1 is the van der Corput sequence and needs no row.
struct JoeKuoRow {
  int s;
  std::uint32_t a;
  std::array<std::uint32_t, 7> m;
};

constexpr std::array<JoeKuoRow, kSobolMaxDimensions - 1> kJoeKuo = {{
    {1, 0, {1}},
    {2, 1, {1, 3}},
    {3, 1, {1, 3, 1}},
    {3, 2, {1, 1, 1}},
    {4, 1, {1, 1, 3, 3}},
    {4, 4, {1, 3, 5, 13}},
    {5, 2, {1, 1, 5, 5, 17}},
    {5, 4, {1, 1, 5, 5, 5}},
    {5, 7, {1, 1, 7, 11, 19}},
    {5, 11, {1, 1, 5, 1, 1}},
    {5, 13, {1, 1, 1, 3, 11}},
    {5, 14, {1, 3, 5, 5, 31}},
    {6, 1, {1, 3, 3, 9, 7, 49}},
    {6, 13, {1, 1, 1, 15, 21, 21}},
    {6, 16, {1, 3, 1, 13, 27, 49}},
    {6, 19, {1, 1, 1, 15, 7, 5}},
    {6, 22, {1, 3, 1, 15, 13, 25}},
    {6, 25, {1, 1, 5, 5, 19, 61}},
    {7, 1, {1, 3, 7, 11, 23, 15, 103}},
    {7, 4, {1, 3, 7, 13, 13, 15, 69}},
    {7, 7, {1, 1, 3, 13, 7, 35, 63}},
    {7, 8, {1, 3, 5, 9, 1, 25, 53}},
    {7, 14, {1, 3, 1, 13, 9, 35, 107}},
    {7, 19, {1, 3, 1, 5, 27, 61, 31}},
    {7, 21, {1, 1, 5, 11, 19, 41, 61}},
    {7, 28, {1, 3, 5, 3, 3, 13, 69}},
    {7, 31, {1, 1, 7, 13, 1, 19, 1}},
    {7, 32, {1, 3, 7, 5, 13, 19, 59}},
    {7, 37, {1, 1, 3, 9, 25, 29, 41}},
    {7, 41, {1, 3, 5, 13, 23, 1, 55}},
    {7, 42, {1, 3, 7, 3, 13, 59, 17}},
}};

using Directions = std::array<std::uint32_t, kBits>;

// Direction integers v_k = m_k 2^(32-k), extended beyond the initial m_k by
// the polynomial recurrence exactly as in Joe & Kuo's reference generator.
Directions directions(int dimension) {
  Directions v{};
  if (dimension == 0) {
    for (int k = 0; k < kBits; ++k) v[k] = std::uint32_t{1} << (kBits - 1 - k);
    return v;
  }
  const JoeKuoRow& row = kJoeKuo[static_cast<std::size_t>(dimension - 1)];
  const int s = row.s;
  for (int k = 0; k < s; ++k) v[k] = row.m[k] << (kBits - 1 - k);
  for (int k = s; k < kBits; ++k) {
    v[k] = v[k - s] ^ (v[k - s] >> s);
    for (int i = 1; i < s; ++i) {
      if ((row.a >> (s - 1 - i)) & 1U) v[k] ^= v[k - i];
    }
  }
  return v;
}

// Owen scramble of a 32-digit binary fraction.  The flip of digit `level`
// depends only on the digits above it, so points sharing a prefix stay
// together: the nested structure that preserves net properties.
std::uint32_t owen_scramble(std::uint32_t x, std::uint64_t key) {
  std::uint32_t out = x;
  for (int level = 0; level < kBits; ++level) {
    const std::uint32_t prefix = level == 0 ? 0 : x >> (kBits - level);
    const std::uint64_t node = (static_cast<std::uint64_t>(level) << 32) | prefix;
    const std::uint64_t h = detail::mix64(key ^ detail::mix64(node));
    out ^= static_cast<std::uint32_t>(h >> 63) << (kBits - 1 - level);
  }
  return out;
}

// Uniform tail below the 32nd digit, 20 bits so that (x + tail) / 2^32 is
// exact in double precision and therefore strictly below 1.
double scramble_tail(std::uint32_t x, std::uint64_t key) {
  const std::uint64_t node = (static_cast<std::uint64_t>(kBits) << 32) | x;
  const std::uint64_t h = detail::mix64(key ^ detail::mix64(node));
  return static_cast<double>(h >> 44) * 0x1.0p-20;
}

}  // namespace

Design sobol(int n, int d, std::uint64_t seed, bool scramble) {
  if (n <= 0) {
    throw std::invalid_argument("sobol: expected n > 0, got " + std::to_string(n));
  }
  if (d <= 0 || d > kSobolMaxDimensions) {
    throw std::invalid_argument("sobol: expected 1 <= d <= " +
                                std::to_string(kSobolMaxDimensions) + ", got " +
                                std::to_string(d));
  }

  std::vector<Directions> v;
  std::vector<std::uint64_t> keys;
  const std::uint64_t base = detail::mix64(seed ^ 0x536F626F6C4F7765ULL);
  for (int j = 0; j < d; ++j) {
    v.push_back(directions(j));
    keys.push_back(detail::mix64(base + 0x9E3779B97F4A7C15ULL * (j + 1U)));
  }

  Design design(n, d);
  std::vector<std::uint32_t> x(static_cast<std::size_t>(d), 0);
  const std::uint32_t first = scramble ? 0U : 1U;
  const auto last = first + static_cast<std::uint32_t>(n);
  for (std::uint32_t index = 0; index < last; ++index) {
    if (index > 0) {
      // Gray-code step: flip the direction of the lowest set bit of index.
      const int c = std::countr_zero(index);
      for (int j = 0; j < d; ++j) x[j] ^= v[j][c];
    }
    if (index < first) continue;
    const auto row = static_cast<Eigen::Index>(index - first);
    for (int j = 0; j < d; ++j) {
      if (scramble) {
        const std::uint32_t y = owen_scramble(x[j], keys[j]);
        design(row, j) = (static_cast<double>(y) + scramble_tail(x[j], keys[j])) * 0x1.0p-32;
      } else {
        design(row, j) = static_cast<double>(x[j]) * 0x1.0p-32;
      }
    }
  }
  return design;
}

}  // namespace demcal::doe
