#include "calibration/optimizers/optimizer_ceres.hpp"

#include "calibration/optimizers/usable_start.hpp"

#include <ceres/ceres.h>
#include <ceres/covariance.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace demcal::calibration {

namespace {

// The whole residual vector and its Jacobian from one batch: the centre and its 2 x dims
// difference points, so that the campaign runs them in parallel.
class BatchCost : public ceres::CostFunction {
 public:
  BatchCost(CountingEvaluator& counter, int dims, int residuals, double step, bool& stopped)
      : counter_(counter), dims_(dims), step_(step), stopped_(stopped) {
    set_num_residuals(residuals);
    mutable_parameter_block_sizes()->push_back(dims);
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const Eigen::VectorXd u = Eigen::Map<const Eigen::VectorXd>(parameters[0], dims_).cwiseMax(0.0).cwiseMin(1.0);
    const bool want_jacobian = jacobians && jacobians[0];
    std::vector<Eigen::VectorXd> points{u};
    if (want_jacobian) {
      const auto diff = difference_points(u, step_);
      points.insert(points.end(), diff.begin(), diff.end());
    }
    const auto got = counter_.evaluate(points);
    if (!got) {
      stopped_ = true;
      return false;
    }
    const int m = num_residuals();
    auto usable = [&](const Evaluation& e) { return e.objective && e.residuals.size() == m; };
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Evaluation& e = (*got)[k];
      counter_.record(points[k], e, e.objective ? *e.objective : failure_penalty(counter_.worst()));
    }
    const Evaluation& centre = (*got)[0];
    if (!usable(centre)) return false;
    Eigen::Map<Eigen::VectorXd>(residuals, m) = centre.residuals;
    if (!want_jacobian) return true;
    // Row-major num_residuals x dims, as Ceres lays out a parameter block's Jacobian.
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(jacobians[0], m, dims_);
    for (int i = 0; i < dims_; ++i) {
      const Evaluation* lo = &(*got)[1 + 2 * i];
      const Evaluation* hi = &(*got)[2 + 2 * i];
      double a = points[1 + 2 * i][i], b = points[2 + 2 * i][i];
      if (!usable(*lo)) lo = &centre, a = u[i];
      if (!usable(*hi)) hi = &centre, b = u[i];
      J.col(i) = b > a ? Eigen::VectorXd((hi->residuals - lo->residuals) / (b - a)) : Eigen::VectorXd::Zero(m);
    }
    return true;
  }

 private:
  CountingEvaluator& counter_;
  int dims_;
  double step_;
  bool& stopped_;
};

// Stops the solve once the evaluator has stopped, and keeps the last accepted iterate: a solve ended
// by SOLVER_ABORT returns without writing its iterate to the parameter block.
class StopCallback : public ceres::IterationCallback {
 public:
  StopCallback(const bool& stopped, const std::vector<double>& x) : stopped_(stopped), x_(x), accepted_(x) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    // With update_state_every_iteration the block holds this iteration's point when we are called.
    if (summary.iteration == 0 || summary.step_is_successful) accepted_ = x_;
    return stopped_ ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }
  const std::vector<double>& accepted() const { return accepted_; }

 private:
  const bool& stopped_;
  const std::vector<double>& x_;
  std::vector<double> accepted_;
};

// The packing's share of the uncertainty (Uncertainty::packing_covariance) from the replicates'
// residuals at the solution, J the Jacobian there and `u` already holding C.
void add_packing_noise(const Evaluation& at, const Eigen::MatrixXd& J, Uncertainty& u) {
  const auto& reps = at.replicate_residuals;
  if (reps.size() < 2 || std::any_of(reps.begin(), reps.end(), [&](const Eigen::VectorXd& r) { return r.size() != J.rows(); }))
    return;
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(J.rows());
  for (const Eigen::VectorXd& r : reps) mean += r;
  mean /= double(reps.size());
  // Each replicate's deviation carried into parameter space by the fit's linear map C J^T: the
  // covariance of those d-vectors is C J^T S J C, without forming the m x m matrix S.
  const Eigen::MatrixXd map = u.unit_covariance * J.transpose();
  Eigen::MatrixXd moved(J.cols(), Eigen::Index(reps.size()));
  for (std::size_t k = 0; k < reps.size(); ++k) moved.col(Eigen::Index(k)) = map * (reps[k] - mean);
  u.replicates = int(reps.size());
  u.packing_covariance = moved * moved.transpose() / double(reps.size() - 1);
}

}  // namespace

OptimizerResult least_squares_ceres(const OptimizerSpec& spec, int dims, int residuals, Evaluator& evaluator) {
  const int reserve = spec.max_evaluations > 2 * dims + 1 ? 2 * dims : 0;
  CountingEvaluator solve_counter(evaluator, spec.max_evaluations - reserve);
  const Eigen::VectorXd first = spec.start_unit.empty()
                                    ? Eigen::VectorXd::Constant(dims, 0.5)
                                    : Eigen::Map<const Eigen::VectorXd>(spec.start_unit.data(), dims).eval();
  const StartSearch found = find_usable_start(solve_counter, dims, residuals, spec.relative_step, first);
  if (!found.start) {
    OptimizerResult result;
    solve_counter.fill(result);
    // Stopped, the message is the evaluator's reason, as for a fit stopped later.
    result.status = found.stopped ? "stopped" : "max_evaluations";
    result.message = found.stopped ? solve_counter.stop_reason() : "Ceres not started: " + found.message;
    result.uncertainty.message = "not computed: the fit did not start";
    return result;
  }
  bool stopped = false;
  std::vector<double> x(found.start->data(), found.start->data() + dims);

  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  BatchCost cost(solve_counter, dims, residuals, spec.relative_step, stopped);
  problem.AddResidualBlock(&cost, nullptr, x.data());
  for (int i = 0; i < dims; ++i) {
    problem.SetParameterLowerBound(x.data(), i, 0.0);
    problem.SetParameterUpperBound(x.data(), i, 1.0);
  }

  StopCallback callback(stopped, x);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  options.num_threads = 1;  // parallelism is in the batch of difference points
  options.max_num_iterations = spec.max_evaluations;  // the evaluation count stops it first
  options.function_tolerance = spec.ftol_rel.value_or(1e-6);
  options.parameter_tolerance = spec.xtol_rel.value_or(1e-8);
  options.callbacks.push_back(&callback);
  // The callback reads the iterate from the block (a budget-limited fit ends by SOLVER_ABORT, which
  // would otherwise report the starting point however far the fit got).
  options.update_state_every_iteration = true;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (summary.termination_type == ceres::USER_FAILURE || summary.termination_type == ceres::USER_SUCCESS)
    x = callback.accepted();

  OptimizerResult result;
  solve_counter.fill(result);
  result.message = "Ceres " + std::string(ceres::TerminationTypeToString(summary.termination_type)) + ": " +
                   summary.message;
  if (!found.message.empty()) result.message = found.message + " " + result.message;
  if (solve_counter.exhausted() || summary.termination_type == ceres::NO_CONVERGENCE) {
    result.status = "max_evaluations";
  } else if (stopped) {
    result.status = "stopped";
    result.message = solve_counter.stop_reason();
  } else if (summary.termination_type == ceres::CONVERGENCE) {
    result.status = "converged";
  } else {
    result.status = "failed";
  }
  if (result.status == "stopped" || result.status == "failed" || !result.best_unit) {
    result.uncertainty.message = "not computed: the fit did not finish";
    return result;
  }

  // A fit stopped by its budget has not converged: of everything it evaluated (its accepted iterates and
  // the difference points around them) the point of lowest cost is the better estimate, the more so on
  // a noisy DEM response, and the uncertainty is computed there.
  if (result.status == "max_evaluations" && result.best_unit) {
    Eigen::Map<Eigen::VectorXd>(x.data(), dims) = *result.best_unit;
    result.message += " Stopped by max_evaluations before convergence: the result is the evaluated point of lowest cost.";
  }
  // Ceres' solution is the least-squares optimum, which with several targets weighted by their
  // tolerances need not be the point of lowest ranking objective: report that one as the best.
  const Eigen::VectorXd solution = Eigen::Map<const Eigen::VectorXd>(x.data(), dims);
  for (const HistoryEntry& h : result.history)
    if (!h.penalty && h.unit == solution) {
      result.best_unit = solution;
      result.best_objective = h.value;
      result.best_point_id = h.point_id;
      break;
    }
  // The covariance there, with the points kept back for its Jacobian; points already evaluated
  // are answered from the counter. Those Jacobian points count as evaluations too, while the
  // best point stays Ceres' solution.
  solve_counter.set_limit(spec.max_evaluations);
  const OptimizerResult solved = result;
  auto unavailable = [&](const std::string& why) {
    solve_counter.fill(result);
    result.best_unit = solved.best_unit;
    result.best_objective = solved.best_objective;
    result.best_point_id = solved.best_point_id;
    result.uncertainty.message = "not computed: " + (stopped ? solve_counter.stop_reason()
                                                     : solve_counter.exhausted() ? "max_evaluations reached" : why);
    return result;
  };
  // Ceres' DENSE_SVD quietly gives a zero variance to a direction with no information instead of
  // refusing, so the Jacobian's conditioning is checked here, against Ceres' own default
  // threshold (smallest / largest singular value >= sqrt(1e-14)).
  ceres::CRSMatrix crs;
  double final_cost = 0;
  if (!problem.Evaluate(ceres::Problem::EvaluateOptions(), &final_cost, nullptr, nullptr, &crs))
    return unavailable("the Jacobian at the solution could not be evaluated");
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r)
    for (int k = crs.rows[std::size_t(r)]; k < crs.rows[std::size_t(r) + 1]; ++k)
      J(r, crs.cols[std::size_t(k)]) = crs.values[std::size_t(k)];
  const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues();
  const double smallest = J.rows() < J.cols() ? 0.0 : sigma.minCoeff();
  if (!(sigma.size() > 0 && smallest > std::sqrt(1e-14) * sigma.maxCoeff()))
    return unavailable("the Jacobian at the solution is rank deficient (a parameter, or a combination of them, "
                       "that the targets do not pin down)");

  ceres::Covariance::Options cov_options;
  cov_options.algorithm_type = ceres::DENSE_SVD;
  cov_options.num_threads = 1;
  ceres::Covariance covariance(cov_options);
  const std::vector<std::pair<const double*, const double*>> blocks{{x.data(), x.data()}};
  if (!covariance.Compute(blocks, &problem)) return unavailable("ceres::Covariance refused the Jacobian");
  unavailable("");
  result.uncertainty.message.clear();
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c(dims, dims);
  covariance.GetCovarianceBlock(x.data(), x.data(), c.data());
  result.uncertainty.computed = true;
  result.uncertainty.unit_covariance = c;
  result.uncertainty.degrees_of_freedom = std::max(0, crs.num_rows - dims);
  if (result.uncertainty.degrees_of_freedom > 0)
    result.uncertainty.residual_variance = 2.0 * final_cost / result.uncertainty.degrees_of_freedom;  // cost = sum r^2 / 2
  if (const Evaluation* at = solve_counter.find(solution)) add_packing_noise(*at, J, result.uncertainty);
  return result;
}

}  // namespace demcal::calibration
