#pragma once
// Ceres least squares over the unit box, with parameter uncertainty from ceres::Covariance.
//
// The residual vector is one entry per study target (see target_residual in
// calibration/campaign/optimizer_campaign.hpp): (mean - value) / tolerance for a value target, so that
// a tolerance given as the measurement's standard deviation makes 2 x Ceres' cost a chi-square and the
// covariance (J^T J)^-1 the parameters' covariance. Derivatives are central differences of step
// spec.relative_step in unit coordinates (a fraction of each range: DEM output is noisy, and a step
// well above the noise keeps the slope meaningful), one-sided next to a bound, each difference point a
// design point of its own, evaluated in one parallel batch.
#include <cstdint>

#include "calibration/optimizers/optimizer.hpp"
#include "calibration/study/study.hpp"

namespace demcal::calibration {

// Levenberg-Marquardt from the centre of [0, 1]^dims, bounds kept; when the centre fails, from the
// usable point that find_usable_start (usable_start.hpp) finds, the failures on the penalty path.
// `residuals` is the length of every Evaluation's residual vector. Of spec.max_evaluations distinct
// points, 2 x dims are kept back (when there are more than 2 x dims + 1) for the Jacobian at the
// solution that the covariance needs. A failed evaluation makes Ceres reject that step (it shrinks
// its trust region and goes on); a failed difference point makes that column one-sided. The
// covariance is in unit coordinates; it is not computed when the Jacobian is rank deficient or the
// run stopped, and result.uncertainty.message says why.
OptimizerResult least_squares_ceres(const OptimizerSpec& spec, int dims, int residuals, Evaluator& evaluator);

}  // namespace demcal::calibration
