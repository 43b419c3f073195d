#include "doe/design.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace demcal::doe {
namespace {

TEST(ParameterRange, LinearMapsEndpointsAndMidpoint) {
  const ParameterRange r{"friction", 0.2, 0.8, false};
  EXPECT_DOUBLE_EQ(r.to_value(0.0), 0.2);
  EXPECT_DOUBLE_EQ(r.to_value(0.5), 0.5);
  EXPECT_DOUBLE_EQ(r.to_value(1.0), 0.8);
  EXPECT_NEAR(r.to_unit(0.65), 0.75, 1e-15);
}

TEST(ParameterRange, LogSpreadsDecadesEvenly) {
  const ParameterRange r{"youngs_modulus", 1e6, 1e9, true};
  EXPECT_NEAR(r.to_value(0.0), 1e6, 1e-6);
  EXPECT_NEAR(r.to_value(1.0 / 3.0), 1e7, 1e-3);
  EXPECT_NEAR(r.to_value(2.0 / 3.0), 1e8, 1e-2);
  EXPECT_NEAR(r.to_value(1.0), 1e9, 1e-1);
  EXPECT_NEAR(r.to_unit(r.to_value(0.37)), 0.37, 1e-14);
}

TEST(ParameterRange, RejectsInvalidRanges) {
  EXPECT_THROW((ParameterRange{"a", 1.0, 1.0, false}.to_value(0.5)), std::invalid_argument);
  EXPECT_THROW((ParameterRange{"a", 2.0, 1.0, false}.to_value(0.5)), std::invalid_argument);
  EXPECT_THROW((ParameterRange{"a", 0.0, 1.0, true}.to_value(0.5)), std::invalid_argument);
  EXPECT_THROW((ParameterRange{"a", -1.0, 1.0, true}.to_value(0.5)), std::invalid_argument);
  EXPECT_THROW((ParameterRange{"a", 0.0, INFINITY, false}.to_value(0.5)),
               std::invalid_argument);
  EXPECT_THROW((ParameterRange{"a", 1.0, 10.0, true}.to_unit(0.0)), std::invalid_argument);
}

TEST(ScaleDesign, MapsEachColumnThroughItsRange) {
  Design unit(3, 2);
  unit << 0.0, 0.0, 0.5, 0.5, 1.0, 1.0;
  const std::vector<ParameterRange> ranges = {{"restitution", 0.1, 0.9, false},
                                              {"stiffness", 1e3, 1e7, true}};
  const Eigen::MatrixXd values = scale_design(unit, ranges);
  ASSERT_EQ(values.rows(), 3);
  ASSERT_EQ(values.cols(), 2);
  EXPECT_NEAR(values(0, 0), 0.1, 1e-15);
  EXPECT_NEAR(values(1, 0), 0.5, 1e-15);
  EXPECT_NEAR(values(2, 0), 0.9, 1e-15);
  EXPECT_NEAR(values(0, 1), 1e3, 1e-9);
  EXPECT_NEAR(values(1, 1), 1e5, 1e-7);
  EXPECT_NEAR(values(2, 1), 1e7, 1e-5);
}

TEST(ScaleDesign, RejectsColumnCountMismatch) {
  const Design unit = Design::Constant(2, 3, 0.5);
  const std::vector<ParameterRange> ranges = {{"a", 0.0, 1.0, false}};
  EXPECT_THROW(scale_design(unit, ranges), std::invalid_argument);
}

TEST(CodedLevels, RoundTripThroughUnitSpace) {
  Eigen::MatrixXd coded(1, 3);
  coded << -2.0, 0.0, 2.0;
  const Design unit = coded_to_unit(coded, 2.0);
  EXPECT_DOUBLE_EQ(unit(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(unit(0, 1), 0.5);
  EXPECT_DOUBLE_EQ(unit(0, 2), 1.0);
  EXPECT_TRUE(unit_to_coded(unit, 2.0).isApprox(coded));
  EXPECT_THROW(coded_to_unit(coded, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace demcal::doe
