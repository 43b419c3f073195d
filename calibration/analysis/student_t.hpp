#pragma once
// Student's t distribution, for confidence intervals over a few replicates: with 2 or 3 replicates
// the 95 % interval is 12.7 or 4.3 standard errors wide on each side, not the normal 1.96.

namespace demcal::calibration {

// P(T <= t) for T with `dof` > 0 degrees of freedom (not necessarily whole: Welch's dof is not).
double student_t_cdf(double t, double dof);

// The t with P(T <= t) = p, for 0 < p < 1 (e.g. p = 0.975 for a two-sided 95 % interval).
double student_t_quantile(double p, double dof);

}  // namespace demcal::calibration
