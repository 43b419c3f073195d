#include "doe/box_behnken.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace demcal::doe {
namespace {

int textbook_runs(int d) {
  switch (d) {
    case 3: return 12;
    case 4: return 24;
    case 5: return 40;
    case 6: return 48;
    case 7: return 56;
    default: return -1;
  }
}

TEST(BoxBehnken, PointCountsMatchTextbook) {
  for (int d = 3; d <= 7; ++d) {
    for (int c : {0, 3}) {
      const Design x = box_behnken(d, c);
      EXPECT_EQ(x.rows(), textbook_runs(d) + c) << "d = " << d;
      EXPECT_EQ(x.cols(), d);
    }
  }
}

// Pairwise designs (d <= 5) vary two factors per run; the 6- and 7-factor
// designs vary three, so the count of zeros is d - 2 or d - 3.
TEST(BoxBehnken, NonCentreRunsHoldBlockSizeNonZeros) {
  for (int d = 3; d <= 7; ++d) {
    const int varied = d <= 5 ? 2 : 3;
    const Eigen::MatrixXd x = box_behnken_coded(d, 2);
    for (Eigen::Index i = 0; i < textbook_runs(d); ++i) {
      EXPECT_EQ((x.row(i).array() == 0.0).count(), d - varied) << "d = " << d;
      EXPECT_EQ((x.row(i).array().abs() == 1.0).count(), varied);
    }
    for (Eigen::Index i = textbook_runs(d); i < x.rows(); ++i) EXPECT_TRUE(x.row(i).isZero());
  }
}

TEST(BoxBehnken, ColumnsBalancedOrthogonalAndEquallyReplicated) {
  for (int d = 3; d <= 7; ++d) {
    const Eigen::MatrixXd x = box_behnken_coded(d, 1);
    const Eigen::MatrixXd gram = x.transpose() * x;
    for (int i = 0; i < d; ++i) {
      EXPECT_EQ(x.col(i).sum(), 0.0);
      EXPECT_EQ(gram(i, i), gram(0, 0)) << "every factor is varied equally often";
      for (int j = 0; j < d; ++j) {
        if (i != j) {
          EXPECT_EQ(gram(i, j), 0.0);
        }
      }
    }
  }
}

// The 7-factor design rests on a balanced incomplete block design with
// lambda = 1: every pair of factors is varied together in exactly one block
// of 2^3 runs.
TEST(BoxBehnken, SevenFactorBlocksAreBalanced) {
  const Eigen::MatrixXd nonzero = (box_behnken_coded(7, 0).array() != 0.0).cast<double>();
  const Eigen::MatrixXd together = nonzero.transpose() * nonzero;
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 7; ++j) {
      if (i != j) {
        EXPECT_EQ(together(i, j), 8.0);
      }
    }
  }
}

TEST(BoxBehnken, UnitLevelsAreZeroHalfOne) {
  const Design x = box_behnken(4, 1);
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    for (Eigen::Index j = 0; j < x.cols(); ++j) {
      const double u = x(i, j);
      EXPECT_TRUE(u == 0.0 || u == 0.5 || u == 1.0) << u;
    }
  }
}

TEST(BoxBehnken, RejectsUnsupportedSizes) {
  EXPECT_THROW(box_behnken(2, 1), std::invalid_argument);
  EXPECT_THROW(box_behnken(8, 1), std::invalid_argument);
  EXPECT_THROW(box_behnken(3, -1), std::invalid_argument);
}

}  // namespace
}  // namespace demcal::doe
