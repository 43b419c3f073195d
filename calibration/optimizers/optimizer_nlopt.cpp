#include "calibration/optimizers/optimizer_nlopt.hpp"

#include <nlopt.h>

#include <cmath>
#include <memory>
#include <stdexcept>

namespace demcal::calibration {

namespace {

struct Context {
  CountingEvaluator* counter = nullptr;
  nlopt_opt opt = nullptr;
  double step = 0.05;
  bool stopped = false;
};

// NLopt's C callback: one point, or the point and its difference points when a gradient is asked.
double objective(unsigned n, const double* x, double* grad, void* data) {
  Context& c = *static_cast<Context*>(data);
  // Algorithms without bound support (NEWUOA, PRAXIS) may step outside the box: clip, so no
  // physical value outside the study's ranges is ever simulated.
  Eigen::VectorXd u = Eigen::Map<const Eigen::VectorXd>(x, n).cwiseMax(0.0).cwiseMin(1.0);
  std::vector<Eigen::VectorXd> points{u};
  if (grad) {
    const auto diff = difference_points(u, c.step);
    points.insert(points.end(), diff.begin(), diff.end());
  }
  const auto got = c.counter->evaluate(points);
  if (!got) {
    c.stopped = true;
    nlopt_force_stop(c.opt);
    return HUGE_VAL;
  }
  std::vector<double> values;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Evaluation& e = (*got)[k];
    const double v = e.objective ? *e.objective : failure_penalty(c.counter->worst());
    c.counter->record(points[k], e, v);
    values.push_back(v);
  }
  if (grad)
    for (unsigned i = 0; i < n; ++i) {
      const Eigen::VectorXd& lo = points[1 + 2 * i];
      const Eigen::VectorXd& hi = points[2 + 2 * i];
      const double width = hi[i] - lo[i];
      grad[i] = width > 0 ? (values[2 + 2 * i] - values[1 + 2 * i]) / width : 0.0;
    }
  return values[0];
}

bool needs_local_optimizer(const std::string& name) {
  return name.find("MLSL") != std::string::npos || name.find("AUGLAG") != std::string::npos;
}

using OptPtr = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, decltype(&nlopt_destroy)>;

}  // namespace

OptimizerResult minimise_nlopt(const OptimizerSpec& spec, int dims, Evaluator& evaluator, std::uint64_t seed) {
  if (!spec.method.starts_with("nlopt:")) throw std::invalid_argument("not an NLopt method: " + spec.method);
  const std::string name = spec.method.substr(6);
  const int algorithm = nlopt_algorithm_from_string(name.c_str());
  if (algorithm < 0) throw std::invalid_argument("unknown NLopt algorithm '" + name + "'");

  OptPtr opt(nlopt_create(nlopt_algorithm(algorithm), unsigned(dims)), &nlopt_destroy);
  if (!opt) throw std::runtime_error("nlopt_create failed for " + name);
  CountingEvaluator counter(evaluator, spec.max_evaluations);
  Context context{&counter, opt.get(), spec.relative_step};
  nlopt_set_min_objective(opt.get(), &objective, &context);
  nlopt_set_lower_bounds1(opt.get(), 0.0);
  nlopt_set_upper_bounds1(opt.get(), 1.0);
  nlopt_set_maxeval(opt.get(), spec.max_evaluations);
  if (spec.xtol_rel) nlopt_set_xtol_rel(opt.get(), *spec.xtol_rel);
  if (spec.ftol_rel) nlopt_set_ftol_rel(opt.get(), *spec.ftol_rel);
  OptPtr local(nullptr, &nlopt_destroy);
  if (needs_local_optimizer(name)) {
    local.reset(nlopt_create(NLOPT_LN_BOBYQA, unsigned(dims)));
    if (spec.xtol_rel) nlopt_set_xtol_rel(local.get(), *spec.xtol_rel);
    if (spec.ftol_rel) nlopt_set_ftol_rel(local.get(), *spec.ftol_rel);
    nlopt_set_local_optimizer(opt.get(), local.get());
  }
  nlopt_srand(static_cast<unsigned long>(seed));

  std::vector<double> x = spec.start_unit.empty() ? std::vector<double>(std::size_t(dims), 0.5) : spec.start_unit;
  double minf = HUGE_VAL;
  const nlopt_result code = nlopt_optimize(opt.get(), x.data(), &minf);

  OptimizerResult result;
  counter.fill(result);
  result.message = std::string("NLopt ") + nlopt_result_to_string(code);
  if (const char* why = nlopt_get_errmsg(opt.get()); why && code < 0) result.message += std::string(": ") + why;
  if (counter.exhausted() || code == NLOPT_MAXEVAL_REACHED || code == NLOPT_MAXTIME_REACHED) {
    result.status = "max_evaluations";
  } else if (context.stopped || code == NLOPT_FORCED_STOP) {
    result.status = "stopped";
    result.message = counter.stop_reason();
  } else if (code > 0 || code == NLOPT_ROUNDOFF_LIMITED) {
    // Roundoff-limited: no further progress is possible at this precision, which for a noisy DEM
    // objective is as converged as it gets.
    result.status = "converged";
  } else {
    result.status = "failed";
  }
  return result;
}

}  // namespace demcal::calibration
