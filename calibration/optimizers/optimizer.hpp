#pragma once
// The optimisers of an optimizer study, apart from DEM and the store: they minimise over the unit
// box [0, 1]^d (each range parameter mapped through its ParameterRange, so a log range is searched
// evenly in decades) and ask an Evaluator for objective values in batches. The campaign's
// evaluator turns each point into a design point with its replicate trials; tests hand in
// analytic functions.
#include <algorithm>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "calibration/study/study.hpp"

namespace demcal::calibration {

// What one evaluation at a point returned.
struct Evaluation {
  std::optional<double> objective;  // empty: failed (every replicate failed or went unstable)
  Eigen::VectorXd residuals;        // ceres: one per target; empty when failed
  // ceres: the residuals of each complete replicate on its own (same scaling; their mean is
  // `residuals` for value targets), from which the fit measures the packing noise; empty with fewer
  // than two replicates.
  std::vector<Eigen::VectorXd> replicate_residuals;
  std::string reason;               // why it failed
  std::int64_t point_id = 0;        // the design point in the store; 0 outside a campaign
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // One Evaluation per point (unit coordinates), or nullopt when the campaign must stop now
  // (a signal, the budget): the optimiser then ends with status "stopped".
  virtual std::optional<std::vector<Evaluation>> evaluate(const std::vector<Eigen::VectorXd>& points) = 0;
  // Why evaluate returned nullopt, for people.
  virtual std::string stop_reason() const { return "stopped"; }
};

// An evaluator from a plain function, for analytic objectives.
class FunctionEvaluator : public Evaluator {
 public:
  explicit FunctionEvaluator(std::function<Evaluation(const Eigen::VectorXd&)> f) : f_(std::move(f)) {}
  std::optional<std::vector<Evaluation>> evaluate(const std::vector<Eigen::VectorXd>& points) override {
    std::vector<Evaluation> out;
    for (const auto& x : points) out.push_back(f_(x));
    return out;
  }

 private:
  std::function<Evaluation(const Eigen::VectorXd&)> f_;
};

// One step of an optimiser's path, in the order it asked.
struct HistoryEntry {
  Eigen::VectorXd unit;       // where
  double value = 0;           // what the optimiser was given (the penalty for a failure)
  bool penalty = false;       // the evaluation failed and `value` is the penalty
  std::string reason;         // why it failed
  std::int64_t point_id = 0;
};

// Parameter uncertainty from a least-squares fit (ceres::Covariance of the unit coordinates).
// The covariance takes each residual's tolerance as its standard deviation. Where the residuals at
// the solution are not the tolerances' size (a target measured on another packing than the trials',
// a tolerance chosen loosely), residual_variance scales it to the scatter the fit actually has:
// s^2 = sum r^2 / (m - d), residuals in tolerance units, m residuals, d parameters.
struct Uncertainty {
  bool computed = false;
  std::string message;              // why it could not be computed
  Eigen::MatrixXd unit_covariance;  // d x d, in unit coordinates
  int degrees_of_freedom = 0;       // m - d; 0: no scatter estimate
  double residual_variance = 0;     // s^2 (dimensionless)
  // What the packing alone does to the estimate, from the replicates at the solution: with S the
  // covariance of one replicate's residuals about their mean (R replicates, R - 1 degrees of
  // freedom), one packing moves the parameters by C J^T S J C (unit coordinates, C the covariance
  // above). This holds for noise correlated across targets (a looser packing moves every marker the
  // same way), which the scaled covariance cannot see. The mean of R replicates has 1/R of it.
  int replicates = 0;                  // 0: not computed (fewer than two replicates)
  Eigen::MatrixXd packing_covariance;  // d x d, one packing's, unit coordinates
};

struct OptimizerResult {
  std::string status;    // converged | max_evaluations | stopped | failed
  std::string message;   // the library's own words
  int evaluations = 0;   // distinct points evaluated (what max_evaluations counts)
  std::optional<Eigen::VectorXd> best_unit;  // the best point evaluated without failure
  std::optional<double> best_objective;
  std::int64_t best_point_id = 0;
  std::vector<HistoryEntry> history;
  Uncertainty uncertainty;  // ceres only
};

// Evaluates through `inner`, each distinct point once (an optimiser that asks for a point again
// gets the first answer), counting distinct points against max_evaluations and keeping the
// history and the best point. Returns nullopt, like an Evaluator, when the inner one stops or a
// batch would pass max_evaluations (then `exhausted()` is true).
class CountingEvaluator {
 public:
  CountingEvaluator(Evaluator& inner, int max_evaluations) : inner_(inner), max_(max_evaluations) {}
  std::optional<std::vector<Evaluation>> evaluate(const std::vector<Eigen::VectorXd>& points);
  // Records what the optimiser was given for `unit` (its objective, or a penalty).
  void record(const Eigen::VectorXd& unit, const Evaluation& e, double value);
  bool exhausted() const { return exhausted_; }
  // Distinct points that may still be evaluated.
  int remaining() const { return std::max(0, max_ - int(seen_.size())); }
  // A new limit on distinct points (e.g. points kept back for a covariance); clears exhausted().
  void set_limit(int max_evaluations) {
    max_ = max_evaluations;
    exhausted_ = false;
  }
  std::string stop_reason() const { return inner_.stop_reason(); }
  // What `unit` gave, or nullptr if it was not evaluated.
  const Evaluation* find(const Eigen::VectorXd& unit) const;
  // Moves the count, history and best point into `result`.
  void fill(OptimizerResult& result) const;
  // The largest finite objective recorded so far, for penalties.
  std::optional<double> worst() const { return worst_; }

 private:
  Evaluator& inner_;
  int max_;
  bool exhausted_ = false;
  std::map<std::vector<double>, Evaluation> seen_;
  std::vector<HistoryEntry> history_;
  std::optional<double> best_, worst_;
  Eigen::VectorXd best_unit_;
  std::int64_t best_point_ = 0;
};

// Whether an optimiser method asks for gradients ("ceres", "nlopt:LD_*", "nlopt:GD_*"): each of its
// batches then holds a point's 2 x dims difference points beside it.
bool uses_gradient(const std::string& method);

// The value handed to an optimiser for a failed evaluation: 1 + 10 x the worst objective seen so
// far in this optimisation (1 before any), so a failed point always looks worse than every point
// that worked, without a huge constant wrecking a model-based method's interpolation. It depends
// only on the history, so a replayed campaign hands over the same penalties.
double failure_penalty(std::optional<double> worst_so_far);

// Points where central differences of step h (in unit coordinates) are taken around x: for each
// dimension i, x - h e_i and x + h e_i, clipped into [0, 1] (one-sided next to a bound).
std::vector<Eigen::VectorXd> difference_points(const Eigen::VectorXd& x, double h);

}  // namespace demcal::calibration
