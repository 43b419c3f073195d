#include "doe/sensitivity.hpp"

#include "doe/full_factorial.hpp"
#include "doe/latin_hypercube.hpp"
#include "doe/random.hpp"
#include "doe/sobol.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>

namespace demcal::doe {
namespace {

using Function = std::function<double(const Eigen::VectorXd&)>;

Eigen::VectorXd evaluate_all(const Eigen::MatrixXd& X, const Function& f) {
  Eigen::VectorXd y(X.rows());
  for (Eigen::Index i = 0; i < X.rows(); ++i) y(i) = f(X.row(i).transpose());
  return y;
}

// y = x1 + 2 x2^2 + x1 x3.
double hand_function(const Eigen::VectorXd& x) { return x(0) + 2.0 * x(1) * x(1) + x(0) * x(2); }

TEST(FitQuadratic, RecoversAnExactQuadraticInRawUnits) {
  const std::vector<ParameterRange> ranges = {
      {"a", 0.5, 2.0, false}, {"b", 10.0, 100.0, false}, {"c", -1.0, 1.0, false}};
  const Eigen::MatrixXd X = scale_design(latin_hypercube(40, 3, 9), ranges);
  // Term order: 1, x1, x2, x3, x1^2, x2^2, x3^2, x1x2, x1x3, x2x3.
  Eigen::VectorXd truth(10);
  truth << 1.5, -0.7, 0.02, 3.0, 0.4, -0.001, 2.0, 0.3, -1.1, 0.05;
  const Function f = [&](const Eigen::VectorXd& x) {
    return truth(0) + truth(1) * x(0) + truth(2) * x(1) + truth(3) * x(2) +
           truth(4) * x(0) * x(0) + truth(5) * x(1) * x(1) + truth(6) * x(2) * x(2) +
           truth(7) * x(0) * x(1) + truth(8) * x(0) * x(2) + truth(9) * x(1) * x(2);
  };
  const Eigen::VectorXd y = evaluate_all(X, f);

  const QuadraticSurface s = fit_quadratic(X, y, {"a", "b", "c"});
  ASSERT_EQ(s.coefficients.size(), 10);
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(s.coefficients(k), truth(k), 1e-9) << s.term_names[k];
  EXPECT_NEAR(s.r_squared, 1.0, 1e-12);
  EXPECT_NEAR(s.adjusted_r_squared, 1.0, 1e-12);
  EXPECT_EQ(s.term_names, (std::vector<std::string>{"1", "a", "b", "c", "a^2", "b^2", "c^2",
                                                    "a*b", "a*c", "b*c"}));
  EXPECT_DOUBLE_EQ(s.interaction(2, 0), s.interaction(0, 2));
  EXPECT_NEAR(s.interaction(0, 2), -1.1, 1e-9);
  EXPECT_NEAR(s.square(1), -0.001, 1e-9);
  const Eigen::Vector3d probe(1.2, 55.0, 0.3);
  EXPECT_NEAR(s.evaluate(probe), f(probe), 1e-9);
}

TEST(FitQuadratic, NoisyResponseHasAdjustedBelowPlainRSquared) {
  const Eigen::MatrixXd X = latin_hypercube(30, 2, 4);
  detail::SplitMix64 rng(5);
  const Eigen::VectorXd y = evaluate_all(X, [&](const Eigen::VectorXd& x) {
    return x(0) - x(1) * x(1) + 0.2 * (rng.uniform() - 0.5);
  });
  const QuadraticSurface s = fit_quadratic(X, y);
  EXPECT_LT(s.r_squared, 1.0);
  EXPECT_GT(s.r_squared, 0.5);
  EXPECT_LT(s.adjusted_r_squared, s.r_squared);
  EXPECT_EQ(s.term_names, (std::vector<std::string>{"1", "x1", "x2", "x1^2", "x2^2", "x1*x2"}));
}

TEST(FitQuadratic, RejectsDesignsThatCannotDetermineTheSurface) {
  const Eigen::MatrixXd two_level = full_factorial({2, 2, 2});
  const Eigen::VectorXd y8 = Eigen::VectorXd::Ones(8);
  EXPECT_THROW(fit_quadratic(two_level, y8), std::invalid_argument);  // n < p
  const Eigen::MatrixXd two_level_big(full_factorial({2, 2, 2, 2}));
  EXPECT_THROW(fit_quadratic(two_level_big, Eigen::VectorXd::Ones(16)),
               std::invalid_argument);  // squares aliased with the intercept
  Eigen::MatrixXd constant_column = latin_hypercube(20, 2, 1);
  constant_column.col(1).setConstant(0.3);
  EXPECT_THROW(fit_quadratic(constant_column, Eigen::VectorXd::Ones(20)),
               std::invalid_argument);
  EXPECT_THROW(fit_quadratic(latin_hypercube(20, 2, 1), Eigen::VectorXd::Ones(19)),
               std::invalid_argument);
}

// y = x1 + 2 x2^2 + x1 x3 on [0, 1]^3.  With t = x - 1/2, Var t = 1/12 and
// Var t^2 = 1/180:
//   f1 = (1 + 1/2) t1            V1 = 9/4 * 1/12            = 135/720
//   f2 = 2 (t2^2 - 1/12) + 2 t2  V2 = 4/12 + 4/180          = 256/720
//   f3 = t3 / 2                  V3 = 1/4 * 1/12            =  15/720
//   f13 = t1 t3                  V13 = 1/144                =   5/720
// so V = 411/720.
TEST(SobolIndices, AnalyticIndicesMatchHandDerivation) {
  const Eigen::MatrixXd X = full_factorial({3, 3, 3});
  const QuadraticSurface s = fit_quadratic(X, evaluate_all(X, hand_function));
  const SobolIndices idx = sobol_indices(s, {{0.0, 1.0}, {0.0, 1.0}, {0.0, 1.0}});
  EXPECT_NEAR(idx.variance, 411.0 / 720.0, 1e-12);
  EXPECT_NEAR(idx.first_order[0], 135.0 / 411.0, 1e-9);
  EXPECT_NEAR(idx.first_order[1], 256.0 / 411.0, 1e-9);
  EXPECT_NEAR(idx.first_order[2], 15.0 / 411.0, 1e-9);
  EXPECT_NEAR(idx.total[0], 140.0 / 411.0, 1e-9);
  EXPECT_NEAR(idx.total[1], 256.0 / 411.0, 1e-9);
  EXPECT_NEAR(idx.total[2], 20.0 / 411.0, 1e-9);
  EXPECT_NEAR(idx.second_order(0, 2), 5.0 / 411.0, 1e-9);
  EXPECT_NEAR(idx.second_order(2, 0), 5.0 / 411.0, 1e-9);
  EXPECT_NEAR(idx.second_order(0, 1), 0.0, 1e-9);
}

// Saltelli (2010) first-order and Jansen total estimators on a quasi-random
// sample of the true function over a non-unit box, against the analytic
// indices of the exactly fitted surface.
TEST(SobolIndices, AgreeWithSaltelliMonteCarlo) {
  const std::vector<std::pair<double, double>> bounds = {{-1.0, 2.0}, {0.0, 3.0}, {1.0, 2.0}};
  const std::vector<ParameterRange> ranges = {
      {"x1", -1.0, 2.0, false}, {"x2", 0.0, 3.0, false}, {"x3", 1.0, 2.0, false}};
  const Eigen::MatrixXd fit_points = scale_design(full_factorial({3, 3, 3}), ranges);
  const QuadraticSurface s = fit_quadratic(fit_points, evaluate_all(fit_points, hand_function));
  const SobolIndices analytic = sobol_indices(s, bounds);

  const int n = 1 << 14;
  const Design u = sobol(n, 6, 2024);
  const Eigen::MatrixXd A = scale_design(u.leftCols(3), ranges);
  const Eigen::MatrixXd B = scale_design(u.rightCols(3), ranges);
  const Eigen::VectorXd fa = evaluate_all(A, hand_function);
  const Eigen::VectorXd fb = evaluate_all(B, hand_function);
  Eigen::VectorXd all(2 * n);
  all << fa, fb;
  const double variance = (all.array() - all.mean()).square().mean();
  EXPECT_NEAR(variance, analytic.variance, 0.01 * analytic.variance);
  for (int i = 0; i < 3; ++i) {
    Eigen::MatrixXd ab = A;
    ab.col(i) = B.col(i);
    const Eigen::VectorXd fab = evaluate_all(ab, hand_function);
    const double first = (fb.array() * (fab - fa).array()).mean() / variance;
    const double total = 0.5 * (fa - fab).array().square().mean() / variance;
    EXPECT_NEAR(first, analytic.first_order[i], 0.01) << "input " << i;
    EXPECT_NEAR(total, analytic.total[i], 0.01) << "input " << i;
  }
}

TEST(SobolIndices, ConstantSurfaceHasZeroIndices) {
  const Eigen::MatrixXd X = full_factorial({3, 3});
  const QuadraticSurface s = fit_quadratic(X, Eigen::VectorXd::Constant(9, 4.0));
  EXPECT_NEAR(s.r_squared, 1.0, 0.0);
  const SobolIndices idx = sobol_indices(s, {{0.0, 1.0}, {0.0, 1.0}});
  EXPECT_NEAR(idx.variance, 0.0, 1e-20);
  EXPECT_EQ(idx.first_order, (std::vector<double>{0.0, 0.0}));
  EXPECT_THROW(sobol_indices(s, {{0.0, 1.0}}), std::invalid_argument);
  EXPECT_THROW(sobol_indices(s, {{0.0, 1.0}, {1.0, 1.0}}), std::invalid_argument);
}

TEST(MainEffects, TwoLevelDifferenceOfMeansIgnoringCentreRuns) {
  Eigen::MatrixXd X(5, 2);
  X << 0, 0, 1, 0, 0, 1, 1, 1, 0.5, 0.5;
  Eigen::VectorXd y = evaluate_all(X, [](const Eigen::VectorXd& x) {
    return 3.0 * x(0) - 2.0 * x(1) + x(0) * x(1);
  });
  y(4) = 1000.0;  // a centre run belongs to neither half
  const std::vector<ParameterRange> ranges = {{"a", 0.0, 1.0, false}, {"b", 0.0, 1.0, false}};
  const std::vector<double> effects = main_effects(X, y, ranges);
  ASSERT_EQ(effects.size(), 2U);
  EXPECT_NEAR(effects[0], 3.5, 1e-12);
  EXPECT_NEAR(effects[1], -1.5, 1e-12);
}

TEST(MainEffects, LogRangeSplitsAtGeometricMidpoint) {
  Eigen::MatrixXd X(3, 1);
  X << 2.0, 50.0, 10.0;  // 10 is the geometric midpoint of [1, 100]
  const Eigen::VectorXd y = Eigen::Vector3d(1.0, 5.0, 100.0);
  const std::vector<double> effects = main_effects(X, y, {{"k", 1.0, 100.0, true}});
  EXPECT_NEAR(effects[0], 4.0, 1e-12);
  EXPECT_THROW(main_effects(X, y, {{"k", 1.0, 100.0, false}, {"j", 0.0, 1.0, false}}),
               std::invalid_argument);
  EXPECT_THROW(main_effects(X.topRows(1), y.head(1), {{"k", 1.0, 100.0, true}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace demcal::doe
