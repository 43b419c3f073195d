#include "doe/discrepancy.hpp"

#include "doe/latin_hypercube.hpp"
#include "doe/random.hpp"
#include "doe/sobol.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace demcal::doe {
namespace {

Design uniform_random(int n, int d, std::uint64_t seed) {
  detail::SplitMix64 rng(seed);
  Design x(n, d);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < d; ++j) x(i, j) = rng.uniform();
  }
  return x;
}

TEST(CenteredL2Discrepancy, SingleCentrePointHasClosedForm) {
  // n = 1 at z = 0: CD^2 = (13/12)^d - 2 + 1.
  for (int d : {1, 2, 5}) {
    const Design x = Design::Constant(1, d, 0.5);
    EXPECT_NEAR(centered_l2_discrepancy(x), std::sqrt(std::pow(13.0 / 12.0, d) - 1.0),
                1e-14);
  }
}

TEST(CenteredL2Discrepancy, MatchesPublishedValue) {
  // The 6-point, 2-D Latin square of the scipy.stats.qmc.discrepancy
  // documentation, whose CD^2 it reports as 0.008142039609053464.
  Design x(6, 2);
  x << 1, 3, 2, 6, 3, 2, 4, 5, 5, 1, 6, 4;
  x = (x.array() - 0.5) / 6.0;
  const double cd = centered_l2_discrepancy(x);
  EXPECT_NEAR(cd * cd, 0.008142039609053464, 1e-14);
}

TEST(CenteredL2Discrepancy, InvariantUnderReflection) {
  const Design x = uniform_random(40, 3, 11);
  Design reflected = x;
  reflected.col(1) = 1.0 - reflected.col(1).array();
  EXPECT_NEAR(centered_l2_discrepancy(x), centered_l2_discrepancy(reflected), 1e-14);
}

TEST(CenteredL2Discrepancy, ScrambledSobolBeatsUniformRandom) {
  double sobol_sum = 0.0, random_sum = 0.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    sobol_sum += centered_l2_discrepancy(sobol(128, 5, seed));
    random_sum += centered_l2_discrepancy(uniform_random(128, 5, 1000 + seed));
  }
  EXPECT_LT(sobol_sum, 0.6 * random_sum);
}

TEST(CenteredL2Discrepancy, LatinHypercubeBeatsUniformRandom) {
  double lhs_sum = 0.0, random_sum = 0.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    lhs_sum += centered_l2_discrepancy(latin_hypercube(64, 4, seed));
    random_sum += centered_l2_discrepancy(uniform_random(64, 4, 2000 + seed));
  }
  EXPECT_LT(lhs_sum, random_sum);
}

TEST(CenteredL2Discrepancy, RejectsEmptyOrOutOfRangeDesigns) {
  EXPECT_THROW(centered_l2_discrepancy(Design(0, 2)), std::invalid_argument);
  EXPECT_THROW(centered_l2_discrepancy(Design::Constant(3, 2, 1.5)),
               std::invalid_argument);
}

}  // namespace
}  // namespace demcal::doe
