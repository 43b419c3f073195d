#include "calibration/analysis/relation_fit.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "calibration/analysis/student_t.hpp"

namespace demcal::calibration {

namespace {

int coefficient_count(const std::string& form) { return form == "quadratic" ? 3 : 2; }

// The relation at x and its gradient with respect to the coefficients.
double evaluate(const std::string& form, const Eigen::VectorXd& c, double x, Eigen::VectorXd* gradient) {
  if (form == "power") {
    const double xb = std::pow(x, c[1]);
    if (gradient) *gradient = Eigen::Vector2d(xb, c[0] * xb * std::log(x));
    return c[0] * xb;
  }
  const int k = coefficient_count(form);
  Eigen::VectorXd g(k);
  for (int i = 0; i < k; ++i) g[i] = std::pow(x, i);
  if (gradient) *gradient = g;
  return c.dot(g);
}

}  // namespace

double RelationFit::value(double x) const {
  const Eigen::VectorXd c = Eigen::Map<const Eigen::VectorXd>(coefficients.data(), Eigen::Index(coefficients.size()));
  return evaluate(form, c, x, nullptr);
}

double RelationFit::band_95(double x) const {
  if (!fitted || dof < 1) return std::numeric_limits<double>::quiet_NaN();
  const Eigen::VectorXd c = Eigen::Map<const Eigen::VectorXd>(coefficients.data(), Eigen::Index(coefficients.size()));
  Eigen::VectorXd g;
  evaluate(form, c, x, &g);
  return student_t_quantile(0.975, dof) * std::sqrt(std::max(0.0, g.dot(covariance * g)));
}

RelationFit fit_relation(const std::string& form, const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<double>& se) {
  RelationFit fit;
  fit.form = form;
  const int n = int(x.size()), k = coefficient_count(form);
  fit.points = n;
  if (form != "linear" && form != "quadratic" && form != "power") {
    fit.note = "unknown form '" + form + "'";
    return fit;
  }
  if (n < k) {
    fit.note = "a " + form + " relation needs at least " + std::to_string(k) + " conditions, got " + std::to_string(n);
    return fit;
  }
  Eigen::VectorXd w = Eigen::VectorXd::Ones(n);
  if (!se.empty())
    for (int i = 0; i < n; ++i) w[i] = 1.0 / (se[i] * se[i]);
  if (form == "power")
    for (int i = 0; i < n; ++i)
      if (!(x[i] > 0.0) || !(y[i] > 0.0)) {
        fit.note = "a power relation needs positive condition values and parameter values";
        return fit;
      }
  // Start: linear least squares (exact for linear and quadratic); power from ln y = ln a + b ln x.
  Eigen::VectorXd c(k);
  {
    Eigen::MatrixXd a(n, k);
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) {
      const double xi = form == "power" ? std::log(x[i]) : x[i];
      for (int j = 0; j < k; ++j) a(i, j) = std::pow(xi, j) * std::sqrt(w[i]);
      b[i] = (form == "power" ? std::log(y[i]) : y[i]) * std::sqrt(w[i]);
    }
    c = a.colPivHouseholderQr().solve(b);
    if (form == "power") c[0] = std::exp(c[0]);
  }
  // Gauss-Newton on the weighted residuals (one step for the linear forms, which it leaves as they are).
  Eigen::MatrixXd jac(n, k);
  for (int it = 0; it < (form == "power" ? 50 : 1); ++it) {
    Eigen::VectorXd r(n);
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd g;
      r[i] = (y[i] - evaluate(form, c, x[i], &g)) * std::sqrt(w[i]);
      jac.row(i) = g.transpose() * std::sqrt(w[i]);
    }
    if (form != "power") break;
    const Eigen::VectorXd step = jac.colPivHouseholderQr().solve(r);
    c += step;
    if (step.norm() <= 1e-14 * (1.0 + c.norm())) break;
  }
  double ss = 0.0;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd g;
    const double r = y[i] - evaluate(form, c, x[i], &g);
    jac.row(i) = g.transpose() * std::sqrt(w[i]);
    ss += w[i] * r * r;
  }
  fit.coefficients.assign(c.data(), c.data() + k);
  fit.fitted = true;
  fit.dof = n - k;
  if (fit.dof < 1) {
    fit.note = "as many conditions as coefficients: the relation passes through them and has no band";
    return fit;
  }
  const double s2 = ss / fit.dof;
  fit.residual_sd = std::sqrt(s2);
  fit.covariance = s2 * (jac.transpose() * jac).inverse();
  for (int j = 0; j < k; ++j) fit.standard_errors.push_back(std::sqrt(fit.covariance(j, j)));
  return fit;
}

std::string relation_text(const RelationFit& fit, const std::string& x_name) {
  std::ostringstream o;
  o.precision(4);
  const auto& c = fit.coefficients;
  if (!fit.fitted) return "not fitted: " + fit.note;
  if (fit.form == "power") {
    o << c[0] << " " << x_name << "^" << c[1];
    return o.str();
  }
  o << c[0];
  for (std::size_t j = 1; j < c.size(); ++j) {
    o << (c[j] < 0 ? " - " : " + ") << std::abs(c[j]) << " " << x_name;
    if (j == 2) o << "^2";
  }
  return o.str();
}

}  // namespace demcal::calibration
