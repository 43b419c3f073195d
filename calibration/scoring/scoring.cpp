#include "calibration/scoring/scoring.hpp"

#include <cmath>

#include "calibration/scoring/angle_ratio_criterion.hpp"

namespace demcal::calibration {

bool target_passed(const Target& t, double mean) {
  if (!std::isfinite(mean)) return false;
  if (t.value) return std::abs(mean - *t.value) <= t.tolerance.value_or(0.0);
  return mean >= *t.low && mean <= *t.high;
}

double relative_error(const Target& t, double mean) {
  if (t.value) {
    double scale = std::abs(*t.value);
    if (scale == 0) scale = t.tolerance.value_or(0.0) > 0 ? *t.tolerance : 1.0;
    return (mean - *t.value) / scale;
  }
  if (mean >= *t.low && mean <= *t.high) return 0.0;
  const double edge = mean < *t.low ? *t.low : *t.high;
  double scale = std::abs(edge);
  if (scale == 0) scale = *t.high - *t.low > 0 ? *t.high - *t.low : 1.0;
  return (mean - edge) / scale;
}

std::map<std::string, double> replicate_means(const std::vector<TrialMeasurements>& trials) {
  std::map<std::string, std::pair<double, int>> sums;
  for (const TrialMeasurements& t : trials) {
    if (t.status != db::TrialStatus::complete) continue;
    for (const auto& [name, v] : t.values) {
      if (!std::isfinite(v)) continue;
      auto& s = sums[name];
      s.first += v;
      s.second += 1;
    }
  }
  std::map<std::string, double> means;
  for (const auto& [name, s] : sums) means[name] = s.first / s.second;
  return means;
}

PointScores score_point(const Study& study, const std::vector<TrialMeasurements>& trials) {
  PointScores out;
  const auto means = replicate_means(trials);
  auto mean_of = [&](const std::string& name) -> std::optional<double> {
    const auto it = means.find(name);
    return it == means.end() ? std::nullopt : std::optional<double>(it->second);
  };

  std::optional<double> objective = 0.0;
  // Seed 002's two errors over the value targets (eq. 20: sum |mean - value| / |value|, |value| replaced
  // as for the relative error when 0; eq. 21: sum (mean - value)^2), when the study's "objective"
  // (checked by read_study) ranks by one of them; both are then reported as scores
  // error.sum_relative_eq20 and error.sum_squared_eq21, passed whenever they can be computed.
  const std::string ranked_by = study.json.is_object() ? study.json.value("objective", std::string()) : std::string();
  const bool seed002 = ranked_by == "sum_relative_errors" || ranked_by == "sum_squared_errors";
  std::optional<double> eq20 = 0.0, eq21 = 0.0;
  for (const Target& t : study.targets) {
    db::CriterionScore s;
    s.name = "target." + t.name;
    s.value = mean_of(t.measurement);
    s.low = t.value ? *t.value - t.tolerance.value_or(0.0) : *t.low;
    s.high = t.value ? *t.value + t.tolerance.value_or(0.0) : *t.high;
    s.passed = s.value && target_passed(t, *s.value);
    if (s.value && objective) {
      const double e = relative_error(t, *s.value);
      *objective += e * e;
    } else {
      objective.reset();
    }
    if (s.value && t.value && eq20) {
      *eq20 += std::abs(relative_error(t, *s.value));
      *eq21 += (*s.value - *t.value) * (*s.value - *t.value);
    } else {
      eq20.reset();
      eq21.reset();
    }
    out.scores.push_back(s);
  }
  if (seed002) {
    objective = ranked_by == "sum_relative_errors" ? eq20 : eq21;
    // Reported for every point, and "passed" whenever they can be computed (every target measured by a
    // stable run): seed 002 kept only the runs without loss of stability, so those rank first.
    for (const auto& [name, v] : {std::pair{"error.sum_relative_eq20", eq20}, std::pair{"error.sum_squared_eq21", eq21}}) {
      db::CriterionScore e;
      e.name = name;
      e.value = v;
      e.low = 0.0;
      e.passed = v.has_value();
      out.scores.push_back(e);
    }
  }

  if (study.criterion) {
    const CriterionSpec& c = *study.criterion;
    const auto rx = mean_of(c.forces[0]), ry = mean_of(c.forces[1]), rz = mean_of(c.forces[2]);
    std::vector<CriterionValue> values;
    if (rx && ry && rz)
      values = score_angle_ratios(angle_ratios({c.signs[0] * *rx, c.signs[1] * *ry, c.signs[2] * *rz}), c.ranges);
    for (std::size_t i = 0; i < c.ranges.size(); ++i) {
      db::CriterionScore s;
      s.name = "criterion." + c.ranges[i].name;
      s.low = c.ranges[i].low;
      s.high = c.ranges[i].high;
      if (!values.empty()) {
        if (std::isfinite(values[i].value)) s.value = values[i].value;
        s.passed = values[i].passed;
      }
      out.scores.push_back(s);
    }
  }

  for (const auto& s : out.scores) out.summary.criteria_passed += s.passed ? 1 : 0;
  out.summary.criteria_total = int(out.scores.size());
  out.summary.objective = study.targets.empty() ? std::nullopt : objective;
  for (const TrialMeasurements& t : trials) {
    if (t.status == db::TrialStatus::complete) ++out.summary.replicates;
    if (std::isfinite(t.wall_seconds)) out.summary.wall_seconds += t.wall_seconds;
  }
  return out;
}

}  // namespace demcal::calibration
