#include "doe/hadamard.hpp"
#include "doe/plackett_burman.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace demcal::doe {
namespace {

Eigen::RowVectorXd signs(const std::string& pattern) {
  Eigen::RowVectorXd row(static_cast<Eigen::Index>(pattern.size()));
  for (std::size_t i = 0; i < pattern.size(); ++i) row(i) = pattern[i] == '+' ? 1.0 : -1.0;
  return row;
}

TEST(Hadamard, OrthogonalForEverySupportedOrderUpTo100) {
  int supported = 0;
  for (int n = 1; n <= 100; ++n) {
    if (!hadamard_supported(n)) continue;
    ++supported;
    const Eigen::MatrixXd h = hadamard(n);
    ASSERT_EQ(h.rows(), n);
    EXPECT_TRUE((h.array().abs() == 1.0).all()) << n;
    EXPECT_TRUE((h.col(0).array() == 1.0).all()) << n;
    EXPECT_TRUE((h.transpose() * h).isApprox(n * Eigen::MatrixXd::Identity(n, n))) << n;
  }
  // 1, 2 and every multiple of 4 up to 100 except 52, 92 and 100.
  EXPECT_EQ(supported, 2 + 25 - 3);
  for (int n : {3, 6, 52, 92, 100}) {
    EXPECT_FALSE(hadamard_supported(n));
    EXPECT_THROW(hadamard(n), std::invalid_argument);
  }
}

TEST(PlackettBurman, RunCountIsNextMultipleOfFour) {
  EXPECT_EQ(plackett_burman_runs(1), 4);
  EXPECT_EQ(plackett_burman_runs(3), 4);
  EXPECT_EQ(plackett_burman_runs(4), 8);
  EXPECT_EQ(plackett_burman_runs(7), 8);
  EXPECT_EQ(plackett_burman_runs(11), 12);
  EXPECT_EQ(plackett_burman_runs(12), 16);
  EXPECT_EQ(plackett_burman_runs(19), 20);
  EXPECT_EQ(plackett_burman_runs(23), 24);
}

TEST(PlackettBurman, ColumnsBalancedAndOrthogonal) {
  for (int d = 1; d <= 47; ++d) {
    const Eigen::MatrixXd x = plackett_burman_coded(d);
    const int n = plackett_burman_runs(d);
    ASSERT_EQ(x.rows(), n);
    ASSERT_EQ(x.cols(), d);
    EXPECT_TRUE((x.array().abs() == 1.0).all());
    const Eigen::MatrixXd gram = x.transpose() * x;
    EXPECT_EQ(gram, n * Eigen::MatrixXd::Identity(d, d)) << "d = " << d;
    EXPECT_TRUE((x.colwise().sum().array() == 0.0).all()) << "d = " << d;
  }
}

// First rows of the cyclic designs in Plackett & Burman (1946).
TEST(PlackettBurman, CyclicGeneratorsMatchPublishedRows) {
  EXPECT_EQ(plackett_burman_coded(3).row(0), signs("++-"));
  EXPECT_EQ(plackett_burman_coded(7).row(0), signs("+++-+--"));
  EXPECT_EQ(plackett_burman_coded(11).row(0), signs("++-+++---+-"));
  EXPECT_EQ(plackett_burman_coded(19).row(0), signs("++--++++-+-+----++-"));
  EXPECT_EQ(plackett_burman_coded(23).row(0), signs("+++++-+-++--++--+-+----"));
  // Subsequent rows are cyclic shifts; the last is all minus.
  const Eigen::MatrixXd x = plackett_burman_coded(11);
  EXPECT_EQ(x.row(1), signs("-++-+++---+"));
  EXPECT_EQ(x.row(11), signs("-----------"));
}

TEST(PlackettBurman, UnitLevelsAreZeroOne) {
  const Design x = plackett_burman(9);
  EXPECT_EQ(x.rows(), 12);
  EXPECT_TRUE(((x.array() == 0.0) || (x.array() == 1.0)).all());
}

TEST(PlackettBurman, RejectsInvalidSizes) {
  EXPECT_THROW(plackett_burman(0), std::invalid_argument);
  EXPECT_THROW(plackett_burman(50), std::invalid_argument);  // would need N = 52
}

}  // namespace
}  // namespace demcal::doe
