// The optimisers on analytic functions over the unit box: NLopt (a local and a global
// derivative-free algorithm, and a gradient-based one on central differences) and Ceres least
// squares find known minimisers; failed evaluations get penalties and the search goes on;
// max_evaluations holds; Ceres' covariance is (J^T J)^-1; a Ceres fit whose start fails searches
// for a usable one on the same penalty path instead of ending in a solver failure.
#include <gtest/gtest.h>

#include <cmath>

#include "calibration/optimizers/optimizer.hpp"
#include "calibration/optimizers/optimizer_ceres.hpp"
#include "calibration/optimizers/optimizer_nlopt.hpp"

namespace demcal::calibration {
namespace {

OptimizerSpec spec(const std::string& method, int max_evaluations, double xtol = 1e-10) {
  OptimizerSpec s;
  s.method = method;
  s.max_evaluations = max_evaluations;
  s.xtol_rel = xtol;
  return s;
}

// Rosenbrock on [-2, 2]^2 (u in [0, 1] maps to x = 4 u - 2): minimum 0 at x = (1, 1), i.e.
// u = (0.75, 0.75), at the bottom of a long curved valley.
double to_x(double u) { return 4.0 * u - 2.0; }
Evaluation rosenbrock(const Eigen::VectorXd& u) {
  const double x = to_x(u[0]), y = to_x(u[1]);
  Evaluation e;
  e.residuals = Eigen::Vector2d(10.0 * (y - x * x), 1.0 - x);
  e.objective = e.residuals.squaredNorm();
  return e;
}

TEST(NloptOptimizer, BobyqaFindsTheRosenbrockMinimum) {
  FunctionEvaluator f(rosenbrock);
  const OptimizerResult r = minimise_nlopt(spec("nlopt:LN_BOBYQA", 2000), 2, f, 1);
  EXPECT_EQ(r.status, "converged") << r.message;
  ASSERT_TRUE(r.best_unit);
  // 1e-4 in x: BOBYQA stops at xtol 1e-10 of the unit box; the valley is flat enough along its
  // floor that 1e-4 is a safe margin over where it stops.
  EXPECT_NEAR(to_x((*r.best_unit)[0]), 1.0, 1e-4);
  EXPECT_NEAR(to_x((*r.best_unit)[1]), 1.0, 1e-4);
  EXPECT_LT(*r.best_objective, 1e-8);
  EXPECT_LE(r.evaluations, 2000);
  EXPECT_EQ(int(r.history.size()), r.evaluations);  // each distinct point once in the history
}

// A bowl with ripples: 9 local minima per axis on [0, 1]; the global minimum is at c exactly.
Evaluation rippled(const Eigen::VectorXd& u) {
  const Eigen::Vector2d c(0.23, 0.71);
  double f = 0;
  for (int i = 0; i < 2; ++i) f += 4.0 * std::pow(u[i] - c[i], 2) + 0.2 * (1.0 - std::cos(18.0 * M_PI * (u[i] - c[i])));
  Evaluation e;
  e.objective = f;
  return e;
}

TEST(NloptOptimizer, GlobalDirectFindsTheGlobalMinimumAmongRipples) {
  // A local method from the centre stops in a ripple next to it.
  FunctionEvaluator f(rippled);
  const OptimizerResult local = minimise_nlopt(spec("nlopt:LN_BOBYQA", 500), 2, f, 1);
  ASSERT_TRUE(local.best_unit);
  EXPECT_GT((*local.best_unit - Eigen::Vector2d(0.23, 0.71)).norm(), 0.05);
  const OptimizerResult r = minimise_nlopt(spec("nlopt:GN_DIRECT_L", 600), 2, f, 1);
  ASSERT_TRUE(r.best_unit);
  // 0.01: the ripples are 0.11 apart, so this is the global basin, and DIRECT's boxes around the
  // best point are far below 0.01 across after 600 evaluations.
  EXPECT_NEAR((*r.best_unit)[0], 0.23, 0.01);
  EXPECT_NEAR((*r.best_unit)[1], 0.71, 0.01);
  EXPECT_LE(r.evaluations, 600);
}

TEST(NloptOptimizer, StochasticAlgorithmRetracesItsPathWithTheSameSeed) {
  FunctionEvaluator f(rippled);
  const OptimizerResult a = minimise_nlopt(spec("nlopt:GN_CRS2_LM", 300), 2, f, 42);
  const OptimizerResult b = minimise_nlopt(spec("nlopt:GN_CRS2_LM", 300), 2, f, 42);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t i = 0; i < a.history.size(); ++i) ASSERT_EQ(a.history[i].unit, b.history[i].unit) << i;
}

TEST(NloptOptimizer, GradientAlgorithmUsesCentralDifferences) {
  // A quadratic with minimiser (0.3, 0.6): central differences are exact for it.
  FunctionEvaluator f([](const Eigen::VectorXd& u) {
    Evaluation e;
    e.objective = std::pow(u[0] - 0.3, 2) + 3.0 * std::pow(u[1] - 0.6, 2);
    return e;
  });
  OptimizerSpec s = spec("nlopt:LD_LBFGS", 400, 1e-8);
  s.relative_step = 0.01;
  const OptimizerResult r = minimise_nlopt(s, 2, f, 1);
  ASSERT_TRUE(r.best_unit) << r.message;
  // 1e-5: exact gradients on a quadratic, stopped at xtol 1e-8.
  EXPECT_NEAR((*r.best_unit)[0], 0.3, 1e-5) << r.message;
  EXPECT_NEAR((*r.best_unit)[1], 0.6, 1e-5) << r.message;
}

TEST(NloptOptimizer, FailedEvaluationsGetAPenaltyAndTheSearchGoesOn) {
  // The minimum (0.5, 0.5) sits next to a region that fails (u0 > 0.6), as an unstable DEM run.
  FunctionEvaluator f([](const Eigen::VectorXd& u) {
    Evaluation e;
    if (u[0] > 0.6) {
      e.reason = "unstable: overlap beyond 50 % of the radius";
      return e;
    }
    e.objective = std::pow(u[0] - 0.5, 2) + std::pow(u[1] - 0.5, 2);
    return e;
  });
  const OptimizerResult r = minimise_nlopt(spec("nlopt:LN_COBYLA", 400, 1e-8), 2, f, 1);
  ASSERT_TRUE(r.best_unit);
  // 1e-3: COBYLA with xtol 1e-8 on a round bowl; the failures only bend its path.
  EXPECT_NEAR((*r.best_unit)[0], 0.5, 1e-3);
  EXPECT_NEAR((*r.best_unit)[1], 0.5, 1e-3);
  int penalties = 0;
  double worst_so_far = 0;
  for (const HistoryEntry& h : r.history) {
    if (h.penalty) {
      ++penalties;
      EXPECT_EQ(h.reason, "unstable: overlap beyond 50 % of the radius");
      EXPECT_GT(h.value, worst_so_far);  // worse than anything that worked before it
    } else {
      worst_so_far = std::max(worst_so_far, h.value);
    }
  }
  EXPECT_GT(penalties, 0) << "the search never stepped into the failing region; the test proves nothing";
}

TEST(NloptOptimizer, StopsAtMaxEvaluations) {
  FunctionEvaluator f(rosenbrock);
  const OptimizerResult r = minimise_nlopt(spec("nlopt:LN_NELDERMEAD", 25), 2, f, 1);
  EXPECT_EQ(r.status, "max_evaluations") << r.message;
  EXPECT_LE(r.evaluations, 25);
}

TEST(CeresOptimizer, FindsTheRosenbrockMinimum) {
  FunctionEvaluator f(rosenbrock);
  OptimizerSpec s = spec("ceres", 400, 1e-12);
  s.relative_step = 1e-4;  // no noise here: a small step gives accurate slopes
  s.ftol_rel = 1e-14;
  const OptimizerResult r = least_squares_ceres(s, 2, 2, f);
  EXPECT_EQ(r.status, "converged") << r.message;
  ASSERT_TRUE(r.best_unit);
  // 1e-4 in x: Levenberg-Marquardt on central differences of step 4e-4 in x converges to the
  // zero-residual minimum well inside this.
  EXPECT_NEAR(to_x((*r.best_unit)[0]), 1.0, 1e-4) << r.message;
  EXPECT_NEAR(to_x((*r.best_unit)[1]), 1.0, 1e-4) << r.message;
  EXPECT_LE(r.evaluations, 400);
}

TEST(CeresOptimizer, ABudgetLimitedFitReportsWhereItGotNotWhereItStarted) {
  // Stopped by max_evaluations, Ceres returns SOLVER_ABORT and leaves its parameter block alone: the
  // result must still be the last accepted iterate, with a lower objective than the start (0.5, 0.5),
  // whose objective is 1 (x = y = 0).
  FunctionEvaluator f(rosenbrock);
  OptimizerSpec s = spec("ceres", 25, 1e-12);
  s.relative_step = 1e-4;
  const OptimizerResult r = least_squares_ceres(s, 2, 2, f);
  EXPECT_EQ(r.status, "max_evaluations") << r.message;
  ASSERT_TRUE(r.best_unit);
  ASSERT_TRUE(r.best_objective);
  EXPECT_NE(*r.best_unit, Eigen::Vector2d(0.5, 0.5));
  EXPECT_LT(*r.best_objective, rosenbrock(Eigen::Vector2d(0.5, 0.5)).objective.value());
}

TEST(CeresOptimizer, CovarianceIsInverseOfJTJForALinearFit) {
  // Straight-line fit y = a t + b to 5 points with unit-variance residuals (y - data) / sigma;
  // a in [0, 4], b in [-1, 1]. The model is linear, so central differences give J exactly and
  // the covariance in unit coordinates is (J^T J)^-1 with J = A diag(4, 2) / sigma.
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(5, 0.0, 1.0);
  const Eigen::VectorXd data = (Eigen::VectorXd(5) << 0.1, 0.55, 1.02, 1.49, 2.1).finished();
  const double sigma = 0.05;
  FunctionEvaluator f([&](const Eigen::VectorXd& u) {
    const double a = 4.0 * u[0], b = -1.0 + 2.0 * u[1];
    Evaluation e;
    e.residuals = ((a * t.array() + b) - data.array()) / sigma;
    e.objective = e.residuals.squaredNorm();
    return e;
  });
  OptimizerSpec s = spec("ceres", 100, 1e-12);
  s.ftol_rel = 1e-14;
  const OptimizerResult r = least_squares_ceres(s, 2, 5, f);
  ASSERT_TRUE(r.uncertainty.computed) << r.uncertainty.message;
  Eigen::MatrixXd J(5, 2);
  J.col(0) = 4.0 * t / sigma;
  J.col(1) = Eigen::VectorXd::Constant(5, 2.0 / sigma);
  const Eigen::MatrixXd expected = (J.transpose() * J).inverse();
  // 1e-8 relative: both are the same linear algebra on an exact Jacobian.
  EXPECT_LT((r.uncertainty.unit_covariance - expected).norm(), 1e-8 * expected.norm());
  // And the fit is the linear least-squares solution.
  Eigen::MatrixXd A(5, 2);
  A.col(0) = t;
  A.col(1).setOnes();
  const Eigen::Vector2d ab = A.colPivHouseholderQr().solve(data);
  EXPECT_NEAR(4.0 * (*r.best_unit)[0], ab[0], 1e-6);
  EXPECT_NEAR(-1.0 + 2.0 * (*r.best_unit)[1], ab[1], 1e-6);
  // The scatter the fit actually has: the ordinary least-squares s^2 = SSR / (m - p) in sigma units,
  // which scales the covariance to the usual standard errors of a regression with unknown variance.
  EXPECT_EQ(r.uncertainty.degrees_of_freedom, 3);
  const double ssr = ((A * ab - data) / sigma).squaredNorm();
  EXPECT_NEAR(r.uncertainty.residual_variance, ssr / 3.0, 1e-6 * ssr);
}

TEST(CeresOptimizer, PackingNoiseIsTheReplicatesDeviationsCarriedThroughTheFit) {
  // The straight-line fit again, each evaluation with three replicates whose residuals differ from
  // their mean by fixed deviations: a common shift (a looser packing moving every marker one way)
  // and a tilt. One packing's covariance is then C J^T S J C with S their sample covariance,
  // exactly, since the model is linear; the scaled covariance (independent residuals) misses the
  // common shift's effect on the intercept.
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(5, 0.0, 1.0);
  const Eigen::VectorXd data = (Eigen::VectorXd(5) << 0.1, 0.55, 1.02, 1.49, 2.1).finished();
  const double sigma = 0.05;
  std::vector<Eigen::VectorXd> deviation{Eigen::VectorXd::Constant(5, 3.0), 2.0 * t.array() - 1.0,
                                         Eigen::VectorXd::Zero(5)};
  const Eigen::VectorXd centre = (deviation[0] + deviation[1] + deviation[2]) / 3.0;
  for (Eigen::VectorXd& d : deviation) d -= centre;
  FunctionEvaluator f([&](const Eigen::VectorXd& u) {
    const double a = 4.0 * u[0], b = -1.0 + 2.0 * u[1];
    Evaluation e;
    e.residuals = ((a * t.array() + b) - data.array()) / sigma;
    e.objective = e.residuals.squaredNorm();
    for (const Eigen::VectorXd& d : deviation) e.replicate_residuals.push_back(e.residuals + d);
    return e;
  });
  OptimizerSpec s = spec("ceres", 100, 1e-12);
  s.ftol_rel = 1e-14;
  const OptimizerResult r = least_squares_ceres(s, 2, 5, f);
  ASSERT_TRUE(r.uncertainty.computed) << r.uncertainty.message;
  ASSERT_EQ(r.uncertainty.replicates, 3);
  Eigen::MatrixXd J(5, 2);
  J.col(0) = 4.0 * t / sigma;
  J.col(1) = Eigen::VectorXd::Constant(5, 2.0 / sigma);
  const Eigen::MatrixXd C = (J.transpose() * J).inverse();
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(5, 5);
  for (const Eigen::VectorXd& d : deviation) S += d * d.transpose() / 2.0;  // R - 1 = 2
  const Eigen::MatrixXd expected = C * J.transpose() * S * J * C;
  EXPECT_LT((r.uncertainty.packing_covariance - expected).norm(), 1e-8 * expected.norm());
  // A shift of 3 tolerances at every target moves the intercept by 3 sigma in b: 0.15 in b = 0.075
  // in unit coordinates, in one of the three replicates; the slope does not see it.
  EXPECT_GT(r.uncertainty.packing_covariance(1, 1), r.uncertainty.unit_covariance(1, 1));
}

TEST(CeresOptimizer, RankDeficientJacobianSaysSo) {
  // The second parameter does not change the residual: nothing pins it down.
  FunctionEvaluator f([](const Eigen::VectorXd& u) {
    Evaluation e;
    e.residuals = Eigen::VectorXd::Constant(1, u[0] - 0.4);
    e.objective = e.residuals.squaredNorm();
    return e;
  });
  const OptimizerResult r = least_squares_ceres(spec("ceres", 100), 2, 1, f);
  ASSERT_TRUE(r.best_unit);
  EXPECT_NEAR((*r.best_unit)[0], 0.4, 1e-6);
  EXPECT_FALSE(r.uncertainty.computed);
  EXPECT_NE(r.uncertainty.message.find("rank deficient"), std::string::npos) << r.uncertainty.message;
}

// A least-squares bowl with its minimum at (0.8, 0.3), unusable (as an unstable DEM trial) for
// u0 < 0.65: the centre and its four difference points (step 0.1) all fail, so Ceres' first
// evaluation would fail and end the solve.
Evaluation unstable_left_of(double edge, const Eigen::VectorXd& u) {
  Evaluation e;
  if (u[0] < edge) {
    e.reason = "unstable: lining collapsed";
    return e;
  }
  e.residuals = Eigen::Vector2d(u[0] - 0.8, u[1] - 0.3);
  e.objective = e.residuals.squaredNorm();
  return e;
}

TEST(CeresOptimizer, UnstableStartGetsPenaltiesAndTheFitGoesOn) {
  int calls = 0;
  FunctionEvaluator f([&](const Eigen::VectorXd& u) {
    ++calls;
    return unstable_left_of(0.65, u);
  });
  OptimizerSpec s = spec("ceres", 100, 1e-12);
  s.relative_step = 0.1;
  s.ftol_rel = 1e-14;
  const OptimizerResult r = least_squares_ceres(s, 2, 2, f);
  EXPECT_EQ(r.status, "converged") << r.message;
  ASSERT_TRUE(r.best_unit) << r.message;
  // 1e-6: the residuals are linear where they exist, so the central differences are exact and
  // Levenberg-Marquardt lands on the minimum to its tolerances.
  EXPECT_NEAR((*r.best_unit)[0], 0.8, 1e-6) << r.message;
  EXPECT_NEAR((*r.best_unit)[1], 0.3, 1e-6) << r.message;
  // The centre batch fails whole; of the next batch, the Sobol points (0.75, 0.25), (0.25, 0.75),
  // (0.375, 0.375), (0.875, 0.625), (0.625, 0.125), three fail and (0.75, 0.25) is the better usable one.
  EXPECT_NE(r.message.find("the starting point (0.5, 0.5) failed (unstable: lining collapsed), as did 7 other "
                           "point(s); the fit starts from (0.75, 0.25)"),
            std::string::npos)
      << r.message;
  EXPECT_EQ(r.message.find("FAILURE"), std::string::npos) << r.message;
  int penalties = 0;
  for (const HistoryEntry& h : r.history)
    if (h.penalty) {
      ++penalties;
      EXPECT_EQ(h.reason, "unstable: lining collapsed");
      EXPECT_LT(h.unit[0], 0.65);
    }
  // At least the centre and its four difference points, each stored with its reason.
  EXPECT_GE(penalties, 5);
  EXPECT_LE(r.evaluations, 100);
  EXPECT_EQ(calls, r.evaluations);  // no point evaluated twice
}

TEST(CeresOptimizer, NoUsablePointWithinTheBudgetSaysWhyWithoutASolverFailure) {
  FunctionEvaluator f([](const Eigen::VectorXd& u) { return unstable_left_of(2.0, u); });
  OptimizerSpec s = spec("ceres", 12);
  s.relative_step = 0.1;
  const OptimizerResult r = least_squares_ceres(s, 2, 2, f);
  EXPECT_EQ(r.status, "max_evaluations") << r.message;
  EXPECT_FALSE(r.best_unit);
  // 12 evaluations, 4 of them kept back for the covariance: the centre batch and the next three
  // Sobol points are all that is tried.
  EXPECT_EQ(r.evaluations, 8);
  EXPECT_EQ(r.message,
            "Ceres not started: no usable starting point: all 8 evaluated point(s) failed, the first at (0.5, 0.5) "
            "(unstable: lining collapsed); each is stored with its reason and a penalty.");
  ASSERT_EQ(r.history.size(), 8u);
  for (const HistoryEntry& h : r.history) {
    EXPECT_TRUE(h.penalty);
    EXPECT_EQ(h.reason, "unstable: lining collapsed");
  }
}

TEST(DifferencePoints, OneSidedAtTheBounds) {
  const auto p = difference_points(Eigen::Vector2d(0.0, 0.98), 0.05);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0][0], 0.0);
  EXPECT_EQ(p[1][0], 0.05);
  EXPECT_NEAR(p[2][1], 0.93, 1e-15);
  EXPECT_EQ(p[3][1], 1.0);
}

}  // namespace
}  // namespace demcal::calibration
