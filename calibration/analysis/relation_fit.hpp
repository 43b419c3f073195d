#pragma once
// A parameter's relation to a condition value (a soil's surface energy against its moisture), fitted
// to per-condition values by least squares, with the 95 % confidence band of the fitted mean:
//   linear     p = a + b x
//   quadratic  p = a + b x + c x^2
//   power      p = a x^b          (x > 0; Gauss-Newton from the straight line through ln p against ln x)
// Points may carry standard errors (weights 1 / se^2). The coefficients' covariance is the
// least-squares one scaled by the residual variance (the spread the points show, as a fit with
// unknown noise must), so the band is Student's t over n - k degrees of freedom times the standard
// error of the fitted mean at x. With as many points as coefficients the relation passes through
// them and has no band.
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace demcal::calibration {

struct RelationFit {
  std::string form;
  bool fitted = false;
  std::string note;                   // why not fitted, or why there is no band
  std::vector<double> coefficients;   // a, b (, c)
  std::vector<double> standard_errors;  // empty without a band
  Eigen::MatrixXd covariance;
  int points = 0;
  int dof = 0;                        // points - coefficients
  double residual_sd = 0;             // of the (weighted) residuals

  double value(double x) const;
  // Half-width of the 95 % confidence band of the fitted relation at x; NaN without a band.
  double band_95(double x) const;
};

// se: each point's standard error (all > 0), or empty for equal weights.
RelationFit fit_relation(const std::string& form, const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<double>& se = {});

// "p = 0.12 + 3.4 x" with the coefficients in 4 significant digits.
std::string relation_text(const RelationFit& fit, const std::string& x_name);

}  // namespace demcal::calibration
