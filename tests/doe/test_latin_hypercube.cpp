#include "doe/latin_hypercube.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace demcal::doe {
namespace {

void expect_one_point_per_stratum(const Design& design) {
  const auto n = design.rows();
  for (Eigen::Index k = 0; k < design.cols(); ++k) {
    std::vector<int> count(static_cast<std::size_t>(n), 0);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double u = design(i, k);
      ASSERT_GE(u, 0.0);
      ASSERT_LT(u, 1.0);
      ++count[static_cast<std::size_t>(std::floor(u * static_cast<double>(n)))];
    }
    for (Eigen::Index s = 0; s < n; ++s) {
      EXPECT_EQ(count[static_cast<std::size_t>(s)], 1)
          << "stratum " << s << " of dimension " << k << ", n = " << n;
    }
  }
}

TEST(LatinHypercube, ExactlyOnePointPerStratumInEveryDimension) {
  for (int n : {1, 2, 3, 7, 32, 100}) {
    for (int d : {1, 2, 5, 9}) {
      for (std::uint64_t seed : {0ULL, 1ULL, 987654321ULL}) {
        const Design design = latin_hypercube(n, d, seed);
        ASSERT_EQ(design.rows(), n);
        ASSERT_EQ(design.cols(), d);
        expect_one_point_per_stratum(design);
      }
    }
  }
}

TEST(LatinHypercube, PointsSitAtStratumCentres) {
  const Design design = latin_hypercube(10, 3, 5);
  for (Eigen::Index i = 0; i < design.rows(); ++i) {
    for (Eigen::Index k = 0; k < design.cols(); ++k) {
      const double scaled = design(i, k) * 10.0 - 0.5;
      EXPECT_NEAR(scaled, std::round(scaled), 1e-12);
    }
  }
}

TEST(LatinHypercube, DeterministicBySeed) {
  EXPECT_EQ(latin_hypercube(40, 4, 77), latin_hypercube(40, 4, 77));
  EXPECT_NE(latin_hypercube(40, 4, 77), latin_hypercube(40, 4, 78));
}

TEST(LatinHypercube, MaximinOptimisationSpreadsPoints) {
  double random_sum = 0.0, optimised_sum = 0.0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    random_sum += min_pairwise_distance(latin_hypercube(30, 4, seed, 0));
    optimised_sum += min_pairwise_distance(latin_hypercube(30, 4, seed, 3000));
  }
  EXPECT_GT(optimised_sum, 1.2 * random_sum);
}

TEST(LatinHypercube, RejectsInvalidArguments) {
  EXPECT_THROW(latin_hypercube(0, 2, 1), std::invalid_argument);
  EXPECT_THROW(latin_hypercube(5, 0, 1), std::invalid_argument);
  EXPECT_THROW(latin_hypercube(5, 2, 1, -1), std::invalid_argument);
}

TEST(MinPairwiseDistance, MeasuresClosestPair) {
  Design points(3, 2);
  points << 0.0, 0.0, 1.0, 0.0, 0.0, 0.5;
  EXPECT_DOUBLE_EQ(min_pairwise_distance(points), 0.5);
  EXPECT_TRUE(std::isinf(min_pairwise_distance(Design::Zero(1, 2))));
}

}  // namespace
}  // namespace demcal::doe
