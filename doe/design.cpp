#include "doe/design.hpp"

#include <cmath>
#include <stdexcept>

namespace demcal::doe {
namespace {

void check_range(const ParameterRange& r) {
  if (!std::isfinite(r.low) || !std::isfinite(r.high) || !(r.low < r.high)) {
    throw std::invalid_argument("ParameterRange '" + r.name +
                                "': expected finite low < high");
  }
  if (r.log_scale && !(r.low > 0.0)) {
    throw std::invalid_argument("ParameterRange '" + r.name +
                                "': log scale expects low > 0");
  }
}

void check_extent(double extent) {
  if (!std::isfinite(extent) || !(extent > 0.0)) {
    throw std::invalid_argument("coded extent: expected a finite value > 0");
  }
}

}  // namespace

double ParameterRange::to_value(double unit) const {
  check_range(*this);
  if (log_scale) return low * std::pow(high / low, unit);
  return low + unit * (high - low);
}

double ParameterRange::to_unit(double value) const {
  check_range(*this);
  if (log_scale) {
    if (!(value > 0.0)) {
      throw std::invalid_argument("ParameterRange '" + name +
                                  "': log scale expects a value > 0");
    }
    return std::log(value / low) / std::log(high / low);
  }
  return (value - low) / (high - low);
}

Eigen::MatrixXd scale_design(const Design& design,
                             const std::vector<ParameterRange>& ranges) {
  if (static_cast<std::size_t>(design.cols()) != ranges.size()) {
    throw std::invalid_argument(
        "scale_design: expected one ParameterRange per design column (" +
        std::to_string(design.cols()) + " columns, " +
        std::to_string(ranges.size()) + " ranges)");
  }
  Eigen::MatrixXd values(design.rows(), design.cols());
  for (Eigen::Index j = 0; j < design.cols(); ++j) {
    const ParameterRange& r = ranges[static_cast<std::size_t>(j)];
    check_range(r);
    for (Eigen::Index i = 0; i < design.rows(); ++i) {
      values(i, j) = r.to_value(design(i, j));
    }
  }
  return values;
}

Design coded_to_unit(const Eigen::MatrixXd& coded, double extent) {
  check_extent(extent);
  return ((coded.array() + extent) / (2.0 * extent)).matrix();
}

Eigen::MatrixXd unit_to_coded(const Design& design, double extent) {
  check_extent(extent);
  return ((2.0 * design.array() - 1.0) * extent).matrix();
}

}  // namespace demcal::doe
