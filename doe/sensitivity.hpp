#pragma once
// Sensitivity analysis of simulation responses over a sampled design: a full
// quadratic response surface, two-level main effects, and the Sobol indices
// of the fitted surface.

#include "doe/design.hpp"

#include <Eigen/Dense>

#include <string>
#include <utility>
#include <vector>

namespace demcal::doe {

// y = c0 + sum_i b_i x_i + sum_i a_ii x_i^2 + sum_{i<j} a_ij x_i x_j in the
// original input units.  Terms are ordered intercept, the d linear terms, the
// d pure squares, then the d(d-1)/2 interactions (0,1), (0,2), ..., (d-2,d-1).
struct QuadraticSurface {
  int dimensions = 0;
  std::vector<std::string> term_names;  // "1", "x1", "x1^2", "x1*x2", ...
  Eigen::VectorXd coefficients;         // in original units, term order
  // The same terms fitted in standardised inputs z = (x - mean) / scale:
  // unit-free, so their magnitudes compare importance across parameters.
  Eigen::VectorXd standardized_coefficients;
  Eigen::VectorXd input_mean;
  Eigen::VectorXd input_scale;  // sample standard deviation per input
  double r_squared = 0.0;
  // 1 - (1 - R^2)(n - 1)/(n - p); NaN when n equals the term count p.
  double adjusted_r_squared = 0.0;

  static int term_count(int d) { return 1 + 2 * d + d * (d - 1) / 2; }

  double intercept() const;
  double linear(int i) const;
  double square(int i) const;
  // Symmetric in i, j; requires i != j.
  double interaction(int i, int j) const;
  double evaluate(const Eigen::VectorXd& x) const;
};

// Least-squares fit of the full quadratic to samples X (n x d, real values)
// and responses y, solved by column-pivoting Householder QR on standardised
// inputs, where the model matrix is far better conditioned than in raw units.
// names label the inputs in term_names (default x1..xd).
// Throws std::invalid_argument when sizes disagree, an input column is
// constant, n is below the term count, or the design cannot separate all
// terms (rank deficiency; e.g. two-level designs alias the pure squares).
QuadraticSurface fit_quadratic(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                               const std::vector<std::string>& names = {});

// Classical main effect of each parameter (Box, Hunter & Hunter, ch. 5): the
// mean response over runs in the upper half of the parameter's range minus
// the mean over runs in the lower half.  The halves are split at the range's
// unit midpoint (the geometric mean for log-scale ranges), and runs exactly
// at the midpoint, such as centre points, belong to neither half.  For a
// two-level design this is the textbook ybar(+) - ybar(-).
// Throws std::invalid_argument when sizes disagree or a half is empty.
std::vector<double> main_effects(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                 const std::vector<ParameterRange>& ranges);

struct SobolIndices {
  std::vector<double> first_order;  // S_i = V_i / V
  std::vector<double> total;        // S_Ti = (V_i + sum_j V_ij) / V
  Eigen::MatrixXd second_order;     // S_ij = V_ij / V, symmetric, zero diagonal
  double variance = 0.0;            // V, the output variance
};

// Sobol indices of the surface for independent inputs uniform on
// bounds[i] = (low, high), computed exactly.  With x_i = mu_i + t_i,
// t_i ~ U(-w_i, w_i), the surface is a constant plus the orthogonal terms
//   f_i  = beta_i t_i + a_ii (t_i^2 - w_i^2 / 3),
//          beta_i = b_i + 2 a_ii mu_i + sum_{j != i} a_ij mu_j,
//   f_ij = a_ij t_i t_j,
// so V_i = beta_i^2 w_i^2 / 3 + a_ii^2 4 w_i^4 / 45 and
// V_ij = a_ij^2 w_i^2 w_j^2 / 9 (E t^2 = w^2/3, Var t^2 = 4 w^4/45, and odd
// moments vanish).  A surface whose standard deviation is below 1e-12 of its
// root-mean-square value (a fit to a constant response leaves rounding-level
// terms) counts as constant: all indices are 0.  Throws std::invalid_argument unless bounds has one finite
// low < high pair per input.
SobolIndices sobol_indices(const QuadraticSurface& surface,
                           const std::vector<std::pair<double, double>>& bounds);

}  // namespace demcal::doe
