#include "doe/discrepancy.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace demcal::doe {

double centered_l2_discrepancy(const Design& x) {
  const Eigen::Index n = x.rows();
  const Eigen::Index d = x.cols();
  if (n == 0 || d == 0) {
    throw std::invalid_argument(
        "centered_l2_discrepancy: expected at least one point and one dimension");
  }
  if (!((x.array() >= 0.0).all() && (x.array() <= 1.0).all())) {
    throw std::invalid_argument(
        "centered_l2_discrepancy: expected all values in [0, 1]");
  }

  const Eigen::ArrayXXd az = (x.array() - 0.5).abs();
  double single = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    double p = 1.0;
    for (Eigen::Index k = 0; k < d; ++k) {
      p *= 1.0 + 0.5 * az(i, k) - 0.5 * az(i, k) * az(i, k);
    }
    single += p;
  }
  double pairs = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      double p = 1.0;
      for (Eigen::Index k = 0; k < d; ++k) {
        p *= 1.0 + 0.5 * az(i, k) + 0.5 * az(j, k) - 0.5 * std::abs(x(i, k) - x(j, k));
      }
      pairs += p;
    }
  }
  const double nd = static_cast<double>(n);
  const double squared = std::pow(13.0 / 12.0, static_cast<double>(d)) -
                         2.0 / nd * single + pairs / (nd * nd);
  // Rounding can push a near-zero CD^2 slightly negative.
  return std::sqrt(std::max(squared, 0.0));
}

}  // namespace demcal::doe
