#include "doe/sensitivity.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace demcal::doe {
namespace {

int pair_index(int d, int i, int j) {  // i < j
  return i * (2 * d - i - 1) / 2 + (j - i - 1);
}

void check_index(const QuadraticSurface& s, int i) {
  if (i < 0 || i >= s.dimensions) {
    throw std::invalid_argument("QuadraticSurface: expected an input index in [0, " +
                                std::to_string(s.dimensions) + "), got " +
                                std::to_string(i));
  }
}

// Row of the model matrix for one (standardised) input vector, in term order.
Eigen::RowVectorXd model_row(const Eigen::VectorXd& z) {
  const int d = static_cast<int>(z.size());
  Eigen::RowVectorXd row(QuadraticSurface::term_count(d));
  row(0) = 1.0;
  for (int i = 0; i < d; ++i) {
    row(1 + i) = z(i);
    row(1 + d + i) = z(i) * z(i);
  }
  for (int i = 0; i < d; ++i) {
    for (int j = i + 1; j < d; ++j) row(1 + 2 * d + pair_index(d, i, j)) = z(i) * z(j);
  }
  return row;
}

std::vector<std::string> term_names(const std::vector<std::string>& names) {
  const int d = static_cast<int>(names.size());
  std::vector<std::string> terms{"1"};
  for (int i = 0; i < d; ++i) terms.push_back(names[i]);
  for (int i = 0; i < d; ++i) terms.push_back(names[i] + "^2");
  for (int i = 0; i < d; ++i) {
    for (int j = i + 1; j < d; ++j) terms.push_back(names[i] + "*" + names[j]);
  }
  return terms;
}

// Expands the polynomial in z = (x - m) / s into the polynomial in x.
Eigen::VectorXd to_original_units(const Eigen::VectorXd& beta, const Eigen::VectorXd& m,
                                  const Eigen::VectorXd& s) {
  const int d = static_cast<int>(m.size());
  Eigen::VectorXd c = Eigen::VectorXd::Zero(beta.size());
  c(0) = beta(0);
  for (int i = 0; i < d; ++i) {
    const double b = beta(1 + i) / s(i);
    c(1 + i) += b;
    c(0) -= b * m(i);
    const double a = beta(1 + d + i) / (s(i) * s(i));
    c(1 + d + i) += a;
    c(1 + i) -= 2.0 * a * m(i);
    c(0) += a * m(i) * m(i);
  }
  for (int i = 0; i < d; ++i) {
    for (int j = i + 1; j < d; ++j) {
      const int k = 1 + 2 * d + pair_index(d, i, j);
      const double a = beta(k) / (s(i) * s(j));
      c(k) += a;
      c(1 + i) -= a * m(j);
      c(1 + j) -= a * m(i);
      c(0) += a * m(i) * m(j);
    }
  }
  return c;
}

}  // namespace

double QuadraticSurface::intercept() const { return coefficients(0); }

double QuadraticSurface::linear(int i) const {
  check_index(*this, i);
  return coefficients(1 + i);
}

double QuadraticSurface::square(int i) const {
  check_index(*this, i);
  return coefficients(1 + dimensions + i);
}

double QuadraticSurface::interaction(int i, int j) const {
  check_index(*this, i);
  check_index(*this, j);
  if (i == j) {
    throw std::invalid_argument(
        "QuadraticSurface::interaction: expected two different inputs; use square()");
  }
  if (i > j) std::swap(i, j);
  return coefficients(1 + 2 * dimensions + pair_index(dimensions, i, j));
}

double QuadraticSurface::evaluate(const Eigen::VectorXd& x) const {
  if (x.size() != dimensions) {
    throw std::invalid_argument("QuadraticSurface::evaluate: expected " +
                                std::to_string(dimensions) + " inputs, got " +
                                std::to_string(x.size()));
  }
  return model_row(x).dot(coefficients);
}

QuadraticSurface fit_quadratic(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                               const std::vector<std::string>& names) {
  const Eigen::Index n = X.rows();
  const int d = static_cast<int>(X.cols());
  if (d < 1) throw std::invalid_argument("fit_quadratic: expected at least one input");
  if (y.size() != n) {
    throw std::invalid_argument("fit_quadratic: expected one response per sample (" +
                                std::to_string(n) + " samples, " +
                                std::to_string(y.size()) + " responses)");
  }
  if (!names.empty() && names.size() != static_cast<std::size_t>(d)) {
    throw std::invalid_argument("fit_quadratic: expected no names or one per input");
  }
  const int p = QuadraticSurface::term_count(d);
  if (n < p) {
    throw std::invalid_argument("fit_quadratic: expected at least " + std::to_string(p) +
                                " samples for a full quadratic in " + std::to_string(d) +
                                " inputs, got " + std::to_string(n));
  }

  QuadraticSurface s;
  s.dimensions = d;
  std::vector<std::string> labels = names;
  if (labels.empty()) {
    for (int i = 0; i < d; ++i) labels.push_back(std::string("x").append(std::to_string(i + 1)));
  }
  s.term_names = term_names(labels);

  s.input_mean = X.colwise().mean().transpose();
  s.input_scale.resize(d);
  for (int i = 0; i < d; ++i) {
    const double ss = (X.col(i).array() - s.input_mean(i)).square().sum();
    s.input_scale(i) = n > 1 ? std::sqrt(ss / static_cast<double>(n - 1)) : 0.0;
    if (!(s.input_scale(i) > 0.0)) {
      throw std::invalid_argument("fit_quadratic: input " + labels[i] +
                                  " is constant; expected it to vary across samples");
    }
  }

  Eigen::MatrixXd model(n, p);
  for (Eigen::Index r = 0; r < n; ++r) {
    const Eigen::VectorXd z =
        (X.row(r).transpose() - s.input_mean).cwiseQuotient(s.input_scale);
    model.row(r) = model_row(z);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(model);
  if (qr.rank() < p) {
    throw std::invalid_argument(
        "fit_quadratic: the samples determine only " + std::to_string(qr.rank()) +
        " of the " + std::to_string(p) +
        " quadratic terms; expected a design with at least three levels per input "
        "and no aliased terms");
  }
  s.standardized_coefficients = qr.solve(y);
  s.coefficients = to_original_units(s.standardized_coefficients, s.input_mean,
                                     s.input_scale);

  const double sse = (y - model * s.standardized_coefficients).squaredNorm();
  const double sst = (y.array() - y.mean()).square().sum();
  // A constant response is reproduced exactly by the intercept.
  s.r_squared = sst > 0.0 ? 1.0 - sse / sst : 1.0;
  s.adjusted_r_squared =
      n > p ? 1.0 - (1.0 - s.r_squared) * static_cast<double>(n - 1) /
                        static_cast<double>(n - p)
            : std::numeric_limits<double>::quiet_NaN();
  return s;
}

std::vector<double> main_effects(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                 const std::vector<ParameterRange>& ranges) {
  if (y.size() != X.rows()) {
    throw std::invalid_argument("main_effects: expected one response per sample");
  }
  if (static_cast<std::size_t>(X.cols()) != ranges.size()) {
    throw std::invalid_argument("main_effects: expected one ParameterRange per column");
  }
  // Tolerance for "exactly at the midpoint" after the round trip through
  // to_unit, well below any stratum of a practical design.
  constexpr double kMidTolerance = 1e-9;
  std::vector<double> effects;
  for (Eigen::Index k = 0; k < X.cols(); ++k) {
    const ParameterRange& r = ranges[static_cast<std::size_t>(k)];
    double upper = 0.0, lower = 0.0;
    int n_upper = 0, n_lower = 0;
    for (Eigen::Index i = 0; i < X.rows(); ++i) {
      const double u = r.to_unit(X(i, k)) - 0.5;
      if (u > kMidTolerance) {
        upper += y(i);
        ++n_upper;
      } else if (u < -kMidTolerance) {
        lower += y(i);
        ++n_lower;
      }
    }
    if (n_upper == 0 || n_lower == 0) {
      throw std::invalid_argument("main_effects: parameter '" + r.name +
                                  "' expected samples in both halves of its range");
    }
    effects.push_back(upper / n_upper - lower / n_lower);
  }
  return effects;
}

SobolIndices sobol_indices(const QuadraticSurface& surface,
                           const std::vector<std::pair<double, double>>& bounds) {
  const int d = surface.dimensions;
  if (bounds.size() != static_cast<std::size_t>(d)) {
    throw std::invalid_argument("sobol_indices: expected " + std::to_string(d) +
                                " bounds, got " + std::to_string(bounds.size()));
  }
  Eigen::VectorXd mu(d), w(d);
  for (int i = 0; i < d; ++i) {
    const auto [low, high] = bounds[static_cast<std::size_t>(i)];
    if (!std::isfinite(low) || !std::isfinite(high) || !(low < high)) {
      throw std::invalid_argument("sobol_indices: expected finite low < high for input " +
                                  std::to_string(i));
    }
    mu(i) = 0.5 * (low + high);
    w(i) = 0.5 * (high - low);
  }

  Eigen::VectorXd v_main(d);
  for (int i = 0; i < d; ++i) {
    double beta = surface.linear(i) + 2.0 * surface.square(i) * mu(i);
    for (int j = 0; j < d; ++j) {
      if (j != i) beta += surface.interaction(i, j) * mu(j);
    }
    const double w2 = w(i) * w(i);
    const double a = surface.square(i);
    v_main(i) = beta * beta * w2 / 3.0 + a * a * 4.0 * w2 * w2 / 45.0;
  }
  Eigen::MatrixXd v_pair = Eigen::MatrixXd::Zero(d, d);
  for (int i = 0; i < d; ++i) {
    for (int j = i + 1; j < d; ++j) {
      const double a = surface.interaction(i, j);
      v_pair(i, j) = v_pair(j, i) = a * a * w(i) * w(i) * w(j) * w(j) / 9.0;
    }
  }

  SobolIndices out;
  out.variance = v_main.sum() + 0.5 * v_pair.sum();
  out.first_order.assign(static_cast<std::size_t>(d), 0.0);
  out.total.assign(static_cast<std::size_t>(d), 0.0);
  out.second_order = Eigen::MatrixXd::Zero(d, d);
  // A surface fitted to a constant response carries rounding-level terms
  // whose variance decomposition is noise; below this relative spread the
  // surface counts as constant.
  double mean = surface.evaluate(mu);
  for (int i = 0; i < d; ++i) mean += surface.square(i) * w(i) * w(i) / 3.0;
  constexpr double kRelativeSpread = 1e-12;
  const double negligible =
      kRelativeSpread * kRelativeSpread * (mean * mean + out.variance);
  if (out.variance > negligible) {
    for (int i = 0; i < d; ++i) {
      out.first_order[i] = v_main(i) / out.variance;
      out.total[i] = (v_main(i) + v_pair.row(i).sum()) / out.variance;
    }
    out.second_order = v_pair / out.variance;
  }
  return out;
}

}  // namespace demcal::doe
