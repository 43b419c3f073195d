#pragma once
// Common vocabulary of the design-of-experiments library: a design is a point
// set in the unit hypercube, and parameter ranges map unit coordinates to the
// physical values a simulation is run with.

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace demcal::doe {

// Rows are points, columns are dimensions, values lie in [0, 1].
using Design = Eigen::MatrixXd;

struct ParameterRange {
  std::string name;
  double low = 0.0;
  double high = 1.0;
  // Log-scale ranges spread points evenly in decades, which is what stiffness
  // or damping parameters spanning orders of magnitude need.
  bool log_scale = false;

  // Linear: low + u (high - low).  Log: low (high / low)^u, requiring low > 0.
  // Throws std::invalid_argument for a non-finite or empty range.
  double to_value(double unit) const;
  // Inverse of to_value.
  double to_unit(double value) const;
};

// Maps every column of a unit design through the matching range.  The result
// holds physical values, so it is a plain matrix rather than a Design.
Eigen::MatrixXd scale_design(const Design& design,
                             const std::vector<ParameterRange>& ranges);

// Classical response-surface designs are written in coded levels symmetric
// about zero; extent is the largest coded magnitude (1 for factorial levels,
// alpha for a circumscribed composite design).  coded_to_unit maps
// [-extent, extent] onto [0, 1]; unit_to_coded is its inverse.
Design coded_to_unit(const Eigen::MatrixXd& coded, double extent = 1.0);
Eigen::MatrixXd unit_to_coded(const Design& design, double extent = 1.0);

}  // namespace demcal::doe
