// A calibrated parameter's uncertainty from the points a study evaluated: exact on responses that
// are linear in the fitted coordinate, where the first-order analysis has no approximation left.
#include <gtest/gtest.h>

#include <cmath>

#include "calibration/analysis/parameter_uncertainty.hpp"

namespace demcal::calibration {
namespace {

// BOBYQA's first five points for two parameters: the best (centre) and a step either way.
std::vector<ResponsePoint> cross(double f0, double r0, double df, double dr, double (*y)(double, double),
                                 const std::string& name) {
  std::vector<ResponsePoint> out;
  for (auto [f, r] : {std::pair{f0, r0}, {f0 + df, r0}, {f0 - df, r0}, {f0, r0 + dr}, {f0, r0 - dr}})
    out.push_back({{{"friction", f}, {"rolling", r}}, {{name, y(f, r)}}});
  return out;
}

const std::vector<FreeParameter> kTwo{{"friction", 0.05, 0.9, false}, {"rolling", 0.01, 0.5, false}};

TEST(ParameterUncertainty, AValueTargetGivesTheNoiseOverTheSlope) {
  // Rx = 500 + 2000 friction + 800 rolling [N], replicate spread 30 N: s_friction = 30 / 2000,
  // s_rolling = 30 / 800, each with the other held.
  const auto points = cross(0.4, 0.2, 0.1, 0.05, [](double f, double r) { return 500 + 2000 * f + 800 * r; }, "Rx");
  const auto u = parameter_uncertainty(kTwo, {{"Rx", 612.71, {}, {}}}, points, 0, {{"Rx", 30.0}});
  ASSERT_EQ(u.size(), 2u);
  EXPECT_DOUBLE_EQ(u[0].value, 0.4);
  ASSERT_TRUE(u[0].standard_error && u[1].standard_error);
  EXPECT_NEAR(*u[0].standard_error, 30.0 / 2000.0, 1e-12);
  EXPECT_NEAR(*u[1].standard_error, 30.0 / 800.0, 1e-12);
  EXPECT_FALSE(u[0].admissible_low);
}

TEST(ParameterUncertainty, SeveralValueTargetsAddTheirInformation) {
  // Two measurements of the same slope and noise halve the variance: s = (30 / 2000) / sqrt(2).
  std::vector<ResponsePoint> points;
  for (double f : {0.4, 0.5, 0.3}) points.push_back({{{"friction", f}}, {{"a", 2000 * f}, {"b", 100 + 2000 * f}}});
  const auto u = parameter_uncertainty({{"friction", 0, 1, false}}, {{"a", 1.0, {}, {}}, {"b", 1.0, {}, {}}}, points, 0,
                                       {{"a", 30.0}, {"b", 30.0}});
  ASSERT_TRUE(u[0].standard_error);
  EXPECT_NEAR(*u[0].standard_error, 30.0 / 2000.0 / std::sqrt(2.0), 1e-12);
}

TEST(ParameterUncertainty, ARangeTargetPinsTheParameterToAnInterval) {
  // phi = 5 + 20 friction + 10 rolling [deg] at (0.4, 0.2): 15 deg. In 10..16 with rolling held:
  // friction in [0.15, 0.45]; with friction held: rolling in [-0.3, 0.3], clipped to its bounds
  // [0.01, 0.3].
  const auto points = cross(0.4, 0.2, 0.1, 0.05, [](double f, double r) { return 5 + 20 * f + 10 * r; }, "phi");
  const auto u = parameter_uncertainty(kTwo, {{"phi", {}, 10.0, 16.0}}, points, 0, {});
  ASSERT_TRUE(u[0].admissible_low && u[0].admissible_high);
  EXPECT_NEAR(*u[0].admissible_low, 0.15, 1e-12);
  EXPECT_NEAR(*u[0].admissible_high, 0.45, 1e-12);
  EXPECT_NEAR(*u[1].admissible_low, 0.01, 1e-12);
  EXPECT_NEAR(*u[1].admissible_high, 0.3, 1e-12);
  EXPECT_FALSE(u[0].standard_error);  // a range has no noise to scale
}

TEST(ParameterUncertainty, ALogScaledParameterIsFittedInItsLogarithm) {
  // Rx = 400 + 150 ln(c): linear in ln c; s_ln c = 30 / 150 = 0.2, so s_c = c * 0.2 at the best c.
  std::vector<ResponsePoint> points;
  for (double c : {1e5, 2e5, 5e4}) points.push_back({{{"c", c}}, {{"Rx", 400 + 150 * std::log(c)}}});
  const auto u = parameter_uncertainty({{"c", 1e4, 1e6, true}}, {{"Rx", 612.71, {}, {}}}, points, 0, {{"Rx", 30.0}});
  ASSERT_TRUE(u[0].standard_error);
  EXPECT_NEAR(*u[0].standard_error, 1e5 * 0.2, 1e-6);
}

TEST(ParameterUncertainty, SaysWhyAFigureIsMissing) {
  // Three points that vary only the friction: the rolling friction has no slope; without a
  // replicate spread there is no standard error either.
  std::vector<ResponsePoint> points;
  for (double f : {0.4, 0.5, 0.3}) points.push_back({{{"friction", f}, {"rolling", 0.2}}, {{"Rx", 2000 * f}}});
  const auto none = parameter_uncertainty(kTwo, {{"Rx", 612.71, {}, {}}}, points, 0, {});
  EXPECT_FALSE(none[0].standard_error);
  ASSERT_EQ(none[0].notes.size(), 1u);
  EXPECT_NE(none[0].notes[0].find("no replicate spread"), std::string::npos);
  const auto noisy = parameter_uncertainty(kTwo, {{"Rx", 612.71, {}, {}}}, points, 0, {{"Rx", 30.0}});
  EXPECT_TRUE(noisy[0].standard_error);
  EXPECT_FALSE(noisy[1].standard_error);
  ASSERT_EQ(noisy[1].notes.size(), 1u);
  EXPECT_NE(noisy[1].notes[0].find("do not vary it"), std::string::npos);
}

TEST(ParameterUncertainty, TooFewPointsGiveNoSlope) {
  const std::vector<ResponsePoint> points{{{{"friction", 0.4}, {"rolling", 0.2}}, {{"Rx", 800}}},
                                          {{{"friction", 0.5}, {"rolling", 0.3}}, {{"Rx", 900}}}};
  const auto u = parameter_uncertainty(kTwo, {{"Rx", 612.71, {}, {}}}, points, 0, {{"Rx", 30.0}});
  EXPECT_FALSE(u[0].standard_error);
  ASSERT_FALSE(u[0].notes.empty());
  EXPECT_NE(u[0].notes[0].find("2 point(s)"), std::string::npos);
}

TEST(ParameterUncertainty, ABestPointOutOfEveryRangeSaysSo) {
  // phi = 30 + (friction - 0.4) [deg]: 10..16 would take a friction of -19.6..-13.6, outside its bounds.
  std::vector<ResponsePoint> points;
  for (double f : {0.4, 0.5, 0.3}) points.push_back({{{"friction", f}}, {{"phi", 30 + 1 * (f - 0.4)}}});
  const auto u = parameter_uncertainty({{"friction", 0.05, 0.9, false}}, {{"phi", {}, 10.0, 16.0}}, points, 0, {});
  EXPECT_FALSE(u[0].admissible_low);
  ASSERT_FALSE(u[0].notes.empty());
  EXPECT_NE(u[0].notes.back().find("no value within its bounds"), std::string::npos);
}

TEST(ParameterUncertainty, ARangeTargetThatDoesNotRespondSaysSo) {
  // A plow's steel friction does not reach the shear box: phi stays 20 deg at every point.
  std::vector<ResponsePoint> points;
  for (double f : {0.15, 0.3, 0.0}) points.push_back({{{"steel", f}}, {{"phi", 20.0}}});
  const auto u = parameter_uncertainty({{"steel", 0.0, 0.6, false}}, {{"phi", {}, 10.0, 16.0}}, points, 0, {});
  EXPECT_FALSE(u[0].admissible_low);
  ASSERT_EQ(u[0].notes.size(), 1u);
  EXPECT_NE(u[0].notes[0].find("does not respond"), std::string::npos);
  // In range and unresponsive: the whole of its bounds.
  for (auto& p : points) p.means["phi"] = 12.0;
  const auto v = parameter_uncertainty({{"steel", 0.0, 0.6, false}}, {{"phi", {}, 10.0, 16.0}}, points, 0, {});
  ASSERT_TRUE(v[0].admissible_low);
  EXPECT_DOUBLE_EQ(*v[0].admissible_low, 0.0);
  EXPECT_DOUBLE_EQ(*v[0].admissible_high, 0.6);
}

}  // namespace
}  // namespace demcal::calibration
