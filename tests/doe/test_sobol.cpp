#include "doe/sobol.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace demcal::doe {
namespace {

// Counts points per cell of a 2^a x 2^b grid over dimensions (j, k).
void expect_one_point_per_cell(const Design& x, int j, int k, int a, int b) {
  const int rows = 1 << a, cols = 1 << b;
  std::vector<int> count(static_cast<std::size_t>(rows * cols), 0);
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const int r = static_cast<int>(std::floor(x(i, j) * rows));
    const int c = static_cast<int>(std::floor(x(i, k) * cols));
    ++count[static_cast<std::size_t>(r * cols + c)];
  }
  for (int cell : count) ASSERT_EQ(cell, 1) << "grid 2^" << a << " x 2^" << b;
}

void expect_stratified(const Design& x, int dim) {
  const auto n = x.rows();
  std::vector<int> count(static_cast<std::size_t>(n), 0);
  for (Eigen::Index i = 0; i < n; ++i) {
    ++count[static_cast<std::size_t>(std::floor(x(i, dim) * static_cast<double>(n)))];
  }
  for (int c : count) ASSERT_EQ(c, 1) << "dimension " << dim;
}

TEST(Sobol, UnscrambledFirstPointsMatchTheSequence) {
  const Design x = sobol(7, 3, 0, false);
  const double expected[7][3] = {{0.5, 0.5, 0.5},       {0.75, 0.25, 0.25},
                                 {0.25, 0.75, 0.75},    {0.375, 0.375, 0.625},
                                 {0.875, 0.875, 0.125}, {0.625, 0.125, 0.875},
                                 {0.125, 0.625, 0.375}};
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(x(i, j), expected[i][j]) << i << "," << j;
  }
}

TEST(Sobol, UnscrambledIgnoresSeed) {
  EXPECT_EQ(sobol(50, 6, 1, false), sobol(50, 6, 2, false));
}

// With the origin restored, the first 2^m unscrambled points form a digital
// net: one point per 1/2^m interval in every dimension, and dimensions 1 and 2
// form a (0, m, 2)-net.  This holds only if every embedded m_k is odd and the
// recurrence is right.
TEST(Sobol, UnscrambledPointsWithOriginFormANet) {
  const int m = 9, n = 1 << m;
  Design x = Design::Zero(n, kSobolMaxDimensions);
  x.bottomRows(n - 1) = sobol(n - 1, kSobolMaxDimensions, 0, false);
  for (int j = 0; j < kSobolMaxDimensions; ++j) expect_stratified(x, j);
  for (int a = 0; a <= m; ++a) expect_one_point_per_cell(x, 0, 1, a, m - a);
}

TEST(Sobol, ScramblingPreservesNetStructure) {
  const int m = 8, n = 1 << m;
  for (std::uint64_t seed : {1ULL, 2ULL, 42ULL}) {
    const Design x = sobol(n, kSobolMaxDimensions, seed);
    for (int j = 0; j < kSobolMaxDimensions; ++j) expect_stratified(x, j);
    for (int a = 0; a <= m; ++a) expect_one_point_per_cell(x, 0, 1, a, m - a);
  }
}

TEST(Sobol, ScrambledIsDeterministicBySeedAndInsideUnitCube) {
  const Design a = sobol(100, 5, 7);
  EXPECT_EQ(a, sobol(100, 5, 7));
  EXPECT_NE(a, sobol(100, 5, 8));
  EXPECT_NE(a, sobol(100, 5, 7, false));
  EXPECT_TRUE((a.array() >= 0.0).all());
  EXPECT_TRUE((a.array() < 1.0).all());
}

TEST(Sobol, ScrambledCoordinatesAverageOneHalf) {
  const Design x = sobol(1 << 12, 4, 3);
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(x.col(j).mean(), 0.5, 1e-3);
}

TEST(Sobol, RejectsInvalidArguments) {
  EXPECT_THROW(sobol(0, 2, 1), std::invalid_argument);
  EXPECT_THROW(sobol(8, 0, 1), std::invalid_argument);
  EXPECT_THROW(sobol(8, kSobolMaxDimensions + 1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace demcal::doe
