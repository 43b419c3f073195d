#pragma once
// Where a least-squares fit can start. Ceres ends a solve with FAILURE ("Residual and Jacobian
// evaluation failed") when its very first evaluation fails, so a study whose centre is unstable (a
// DEM trial whose lining collapses, a watchdog stop) would end before it searched anything. The
// start is found first, on the NLopt methods' penalty path: every failed point is recorded with
// failure_penalty() and its reason, and the search goes on.
//
// Candidates, in order: the first point (the centre of the unit box, or the optimizer's "start") with
// its difference points (the batch Ceres asks for first, so nothing is evaluated twice), then the unscrambled Sobol sequence after its first
// point (the centre), in batches of 2 x dims + 1 points (one parallel batch, as Ceres' own). Of a
// batch the usable point of lowest objective is the start; the first batch with one ends the search.
#include <optional>
#include <string>

#include "calibration/optimizers/optimizer.hpp"

namespace demcal::calibration {

struct StartSearch {
  std::optional<Eigen::VectorXd> start;  // empty: no usable point within the budget, or stopped
  bool stopped = false;  // the evaluator stopped (a signal, the campaign's budget); else max_evaluations
  int failed = 0;                         // points that failed before the start was found
  std::string first_reason;               // the first failed point's reason
  // For people: why the start is not the centre, or why there is none; empty when the centre worked.
  std::string message;
};

// `residuals` is the length a usable Evaluation's residual vector has; `step` the difference step in
// unit coordinates; `first` the point tried first. The chosen start is not recorded in `counter` (the
// fit records it when it asks for it); every other evaluated point is.
StartSearch find_usable_start(CountingEvaluator& counter, int dims, int residuals, double step,
                              const Eigen::VectorXd& first);

}  // namespace demcal::calibration
