#include "doe/full_factorial.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <vector>

namespace demcal::doe {
namespace {

TEST(FullFactorial, PointCountIsProductOfLevels) {
  for (const auto& levels : std::vector<std::vector<int>>{
           {1}, {5}, {2, 2}, {3, 4}, {2, 3, 5}, {1, 2, 1, 3}, {2, 2, 2, 2, 2, 2}}) {
    int product = 1;
    for (int k : levels) product *= k;
    const Design design = full_factorial(levels);
    EXPECT_EQ(design.rows(), product);
    EXPECT_EQ(design.cols(), static_cast<Eigen::Index>(levels.size()));
  }
}

TEST(FullFactorial, LevelsAreEvenlySpacedAndSingleLevelSitsAtCentre) {
  const Design design = full_factorial({3, 1, 2});
  std::set<double> first, second, third;
  for (Eigen::Index i = 0; i < design.rows(); ++i) {
    first.insert(design(i, 0));
    second.insert(design(i, 1));
    third.insert(design(i, 2));
  }
  EXPECT_EQ(first, (std::set<double>{0.0, 0.5, 1.0}));
  EXPECT_EQ(second, (std::set<double>{0.5}));
  EXPECT_EQ(third, (std::set<double>{0.0, 1.0}));
}

TEST(FullFactorial, LastDimensionVariesFastest) {
  const Design design = full_factorial({2, 3});
  Design expected(6, 2);
  expected << 0, 0, 0, 0.5, 0, 1, 1, 0, 1, 0.5, 1, 1;
  EXPECT_EQ(design, expected);
}

TEST(FullFactorial, AllPointsDistinct) {
  const Design design = full_factorial({4, 3, 2});
  std::set<std::vector<double>> rows;
  for (Eigen::Index i = 0; i < design.rows(); ++i) {
    rows.insert({design(i, 0), design(i, 1), design(i, 2)});
  }
  EXPECT_EQ(rows.size(), 24U);
}

TEST(FullFactorial, RejectsInvalidLevels) {
  EXPECT_THROW(full_factorial({}), std::invalid_argument);
  EXPECT_THROW(full_factorial({3, 0}), std::invalid_argument);
  EXPECT_THROW(full_factorial({-2}), std::invalid_argument);
  EXPECT_THROW(full_factorial(std::vector<int>(40, 2)), std::invalid_argument);
}

}  // namespace
}  // namespace demcal::doe
