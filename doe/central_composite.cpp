#include "doe/central_composite.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace demcal::doe {
namespace {

double rotatable_alpha(int d) { return std::pow(2.0, d / 4.0); }

}  // namespace

double ccd_alpha(int d, CcdKind kind) {
  if (d < 1 || d > 20) {
    throw std::invalid_argument("central_composite: expected 1 <= d <= 20, got " +
                                std::to_string(d));
  }
  return kind == CcdKind::circumscribed ? rotatable_alpha(d) : 1.0;
}

Eigen::MatrixXd central_composite_coded(int d, int center_points, CcdKind kind) {
  const double extent = ccd_alpha(d, kind);
  if (center_points < 0) {
    throw std::invalid_argument(
        "central_composite: expected center_points >= 0, got " +
        std::to_string(center_points));
  }
  const double corner = kind == CcdKind::inscribed ? 1.0 / rotatable_alpha(d) : 1.0;

  const Eigen::Index corners = Eigen::Index{1} << d;
  Eigen::MatrixXd coded = Eigen::MatrixXd::Zero(corners + 2 * d + center_points, d);
  for (Eigen::Index r = 0; r < corners; ++r) {
    for (int j = 0; j < d; ++j) coded(r, j) = ((r >> j) & 1) ? corner : -corner;
  }
  for (int j = 0; j < d; ++j) {
    coded(corners + 2 * j, j) = -extent;
    coded(corners + 2 * j + 1, j) = extent;
  }
  return coded;
}

Design central_composite(int d, int center_points, CcdKind kind) {
  return coded_to_unit(central_composite_coded(d, center_points, kind),
                       ccd_alpha(d, kind));
}

}  // namespace demcal::doe
