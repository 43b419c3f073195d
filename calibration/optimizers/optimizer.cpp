#include "calibration/optimizers/optimizer.hpp"

#include <algorithm>
#include <cmath>

namespace demcal::calibration {

namespace {

std::vector<double> key_of(const Eigen::VectorXd& x) {
  std::vector<double> key(static_cast<std::size_t>(x.size()));
  for (Eigen::Index i = 0; i < x.size(); ++i) key[static_cast<std::size_t>(i)] = x[i];
  return key;
}

}  // namespace

std::optional<std::vector<Evaluation>> CountingEvaluator::evaluate(const std::vector<Eigen::VectorXd>& points) {
  std::vector<Eigen::VectorXd> fresh;
  for (const auto& x : points) {
    const auto key = key_of(x);
    if (seen_.count(key)) continue;
    if (std::none_of(fresh.begin(), fresh.end(), [&](const Eigen::VectorXd& f) { return key_of(f) == key; }))
      fresh.push_back(x);
  }
  if (int(seen_.size() + fresh.size()) > max_) {
    exhausted_ = true;
    return std::nullopt;
  }
  if (!fresh.empty()) {
    auto got = inner_.evaluate(fresh);
    if (!got) return std::nullopt;
    for (std::size_t i = 0; i < fresh.size(); ++i) seen_[key_of(fresh[i])] = (*got)[i];
  }
  std::vector<Evaluation> out;
  for (const auto& x : points) out.push_back(seen_.at(key_of(x)));
  return out;
}

bool uses_gradient(const std::string& method) {
  return method == "ceres" || method.starts_with("nlopt:LD_") || method.starts_with("nlopt:GD_");
}

const Evaluation* CountingEvaluator::find(const Eigen::VectorXd& unit) const {
  const auto it = seen_.find(key_of(unit));
  return it == seen_.end() ? nullptr : &it->second;
}

void CountingEvaluator::record(const Eigen::VectorXd& unit, const Evaluation& e, double value) {
  HistoryEntry h;
  h.unit = unit;
  h.value = value;
  h.penalty = !e.objective;
  h.reason = e.reason;
  h.point_id = e.point_id;
  history_.push_back(h);
  if (!e.objective || !std::isfinite(*e.objective)) return;
  if (!worst_ || *e.objective > *worst_) worst_ = *e.objective;
  // Strictly better only: the first of equal points stays best, as the ranking's tie rule keeps
  // the lower point id first.
  if (!best_ || *e.objective < *best_) {
    best_ = *e.objective;
    best_unit_ = unit;
    best_point_ = e.point_id;
  }
}

void CountingEvaluator::fill(OptimizerResult& result) const {
  result.evaluations = int(seen_.size());
  result.history = history_;
  result.best_objective = best_;
  if (best_) result.best_unit = best_unit_;
  result.best_point_id = best_point_;
}

double failure_penalty(std::optional<double> worst_so_far) {
  return 1.0 + 10.0 * std::max(0.0, worst_so_far.value_or(0.0));
}

std::vector<Eigen::VectorXd> difference_points(const Eigen::VectorXd& x, double h) {
  std::vector<Eigen::VectorXd> out;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    Eigen::VectorXd lo = x, hi = x;
    lo[i] = std::max(0.0, x[i] - h);
    hi[i] = std::min(1.0, x[i] + h);
    out.push_back(lo);
    out.push_back(hi);
  }
  return out;
}

}  // namespace demcal::calibration
