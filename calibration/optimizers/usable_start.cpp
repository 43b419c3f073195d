#include "calibration/optimizers/usable_start.hpp"

#include <algorithm>
#include <sstream>

#include "doe/sobol.hpp"

namespace demcal::calibration {

namespace {

std::string point_text(const Eigen::VectorXd& u) {
  std::ostringstream o;
  o.precision(4);
  o << '(';
  for (Eigen::Index i = 0; i < u.size(); ++i) o << (i ? ", " : "") << u[i];
  o << ')';
  return o.str();
}

bool contains(const std::vector<Eigen::VectorXd>& points, const Eigen::VectorXd& x) {
  return std::any_of(points.begin(), points.end(), [&](const Eigen::VectorXd& p) { return p == x; });
}

}  // namespace

StartSearch find_usable_start(CountingEvaluator& counter, int dims, int residuals, double step,
                              const Eigen::VectorXd& first) {
  StartSearch s;
  const Eigen::VectorXd& centre = first;  // the centre of the box unless the optimizer has a "start"
  std::vector<Eigen::VectorXd> batch{centre};
  for (const Eigen::VectorXd& p : difference_points(centre, step)) batch.push_back(p);
  const int per_batch = 2 * dims + 1;
  // Row 0 of the unscrambled sequence is the centre, tried first with its difference points.
  const doe::Design sobol = dims <= doe::kSobolMaxDimensions ? doe::sobol(1 + 64 * per_batch, dims, 0, false)
                                                             : doe::Design(0, dims);
  Eigen::Index next = 1;
  auto usable = [&](const Evaluation& e) { return e.objective && e.residuals.size() == residuals; };
  for (;;) {
    const auto got = counter.evaluate(batch);
    if (!got) {
      s.stopped = !counter.exhausted();
      break;
    }
    std::optional<std::size_t> best;
    for (std::size_t k = 0; k < batch.size(); ++k)
      if (usable((*got)[k]) && (!best || *(*got)[k].objective < *(*got)[*best].objective)) best = k;
    // The fit asks for its start and the start's difference points itself, and records them then.
    std::vector<Eigen::VectorXd> asked_by_fit;
    if (best) {
      asked_by_fit = difference_points(batch[*best], step);
      asked_by_fit.push_back(batch[*best]);
    }
    for (std::size_t k = 0; k < batch.size(); ++k) {
      const Evaluation& e = (*got)[k];
      if (!usable(e)) {
        if (s.failed++ == 0) s.first_reason = e.reason.empty() ? "no reason given" : e.reason;
      }
      if (!contains(asked_by_fit, batch[k]))
        counter.record(batch[k], e, e.objective ? *e.objective : failure_penalty(counter.worst()));
    }
    if (best) {
      s.start = batch[*best];
      break;
    }
    batch.clear();
    for (; next < sobol.rows() && int(batch.size()) < std::min(per_batch, counter.remaining()); ++next)
      batch.push_back(sobol.row(next).transpose());
    if (batch.empty()) break;
  }
  // Difference points that fail round a usable centre only make a Jacobian column one-sided.
  if (s.failed == 0 || (s.start && *s.start == centre)) return s;
  std::ostringstream m;
  if (s.start) {
    m << "the starting point " << point_text(centre) << " failed (" << s.first_reason << ")";
    if (s.failed > 1) m << ", as did " << s.failed - 1 << " other point(s)";
    m << "; the fit starts from " << point_text(*s.start) << " (unit coordinates), the usable point of lowest "
      << "objective in the first batch that had one.";
  } else {
    m << "no usable starting point: all " << s.failed << " evaluated point(s) failed, the first at "
      << point_text(centre) << " (" << s.first_reason << "); each is stored with its reason and a penalty.";
  }
  s.message = m.str();
  return s;
}

}  // namespace demcal::calibration
