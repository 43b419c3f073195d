#include "calibration/analysis/parameter_uncertainty.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "db/sqlite_handle.hpp"

namespace demcal::calibration {
namespace {

// The coordinate a parameter is fitted in: ln p for a log-scaled one.
double coordinate(const FreeParameter& p, double value) { return p.log_scale ? std::log(value) : value; }
double from_coordinate(const FreeParameter& p, double x) { return p.log_scale ? std::exp(x) : x; }

// Slopes d y / d x of one measurement over the points, per parameter index; absent for a parameter
// the points do not vary or when there are fewer points than unknowns.
struct Fit {
  std::map<std::size_t, double> slope;
  std::string problem;  // why there is no fit at all
};

Fit fit_measurement(const std::vector<FreeParameter>& free, const std::vector<ResponsePoint>& points,
                    const std::string& measurement) {
  Fit fit;
  std::vector<const ResponsePoint*> rows;
  for (const ResponsePoint& p : points) {
    if (!p.means.count(measurement)) continue;
    const bool all = std::all_of(free.begin(), free.end(), [&](const FreeParameter& f) { return p.parameters.count(f.name); });
    if (all) rows.push_back(&p);
  }
  std::vector<std::size_t> varied;
  for (std::size_t i = 0; i < free.size(); ++i) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const ResponsePoint* p : rows) {
      const double x = coordinate(free[i], p->parameters.at(free[i].name));
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    const double width = std::abs(coordinate(free[i], free[i].high) - coordinate(free[i], free[i].low));
    if (!rows.empty() && hi - lo > 1e-9 * std::max(width, 1e-300)) varied.push_back(i);
  }
  const Eigen::Index n = Eigen::Index(rows.size()), m = Eigen::Index(varied.size()) + 1;
  if (varied.empty()) {
    fit.problem = "the points do not vary it";
    return fit;
  }
  if (n < m) {
    fit.problem = std::to_string(n) + " point(s) with " + measurement + " for " + std::to_string(m) + " unknowns";
    return fit;
  }
  Eigen::MatrixXd a(n, m);
  Eigen::VectorXd y(n);
  for (Eigen::Index r = 0; r < n; ++r) {
    a(r, 0) = 1.0;
    for (std::size_t c = 0; c < varied.size(); ++c)
      a(r, Eigen::Index(c) + 1) = coordinate(free[varied[c]], rows[std::size_t(r)]->parameters.at(free[varied[c]].name));
    y(r) = rows[std::size_t(r)]->means.at(measurement);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < m) {
    fit.problem = "the points vary the parameters together (a rank-deficient fit)";
    return fit;
  }
  const Eigen::VectorXd coefficients = qr.solve(y);
  for (std::size_t c = 0; c < varied.size(); ++c) fit.slope[varied[c]] = coefficients(Eigen::Index(c) + 1);
  return fit;
}

}  // namespace

std::vector<ParameterUncertainty> parameter_uncertainty(const std::vector<FreeParameter>& free,
                                                        const std::vector<TargetBound>& targets,
                                                        const std::vector<ResponsePoint>& points, std::size_t best,
                                                        const std::map<std::string, double>& noise) {
  std::vector<Fit> fits;
  for (const TargetBound& t : targets) fits.push_back(fit_measurement(free, points, t.measurement));
  const ResponsePoint& at = points.at(best);
  std::vector<ParameterUncertainty> out;
  for (std::size_t i = 0; i < free.size(); ++i) {
    const FreeParameter& f = free[i];
    ParameterUncertainty u;
    u.name = f.name;
    u.value = at.parameters.count(f.name) ? at.parameters.at(f.name) : std::nan("");
    const double x_best = coordinate(f, u.value);
    double information = 0.0;  // sum (g / s)^2 over the value targets [1 / x^2]
    bool any_range = false, out_of_reach = false;
    double dx_low = -std::numeric_limits<double>::infinity(), dx_high = -dx_low;
    for (std::size_t k = 0; k < targets.size(); ++k) {
      const TargetBound& t = targets[k];
      const auto slope = fits[k].slope.find(i);
      if (slope == fits[k].slope.end()) {
        u.notes.push_back(t.measurement + ": " + (fits[k].problem.empty() ? "the points do not vary it" : fits[k].problem));
        continue;
      }
      const double g = slope->second;
      if (t.value) {
        const auto s = noise.find(t.measurement);
        if (s == noise.end() || !(s->second > 0.0)) {
          u.notes.push_back(t.measurement + ": no replicate spread measured to scale it");
          continue;
        }
        information += (g / s->second) * (g / s->second);
      } else if (t.low && t.high) {
        if (!at.means.count(t.measurement)) continue;
        any_range = true;
        const double y = at.means.at(t.measurement);
        // No response: what the slope moves it by over the whole of the bounds is rounding (a
        // fit of constant values leaves a slope of a few ulps, not 0).
        const double width = std::abs(coordinate(f, f.high) - coordinate(f, f.low));
        if (std::abs(g) * width <= 1e-12 * std::max(1.0, std::abs(y))) {
          if (y < *t.low || y > *t.high) {
            u.notes.push_back(t.measurement + " is out of its range and does not respond to it at these points");
            any_range = false;
            out_of_reach = true;
          }
          continue;
        }
        const double a = (*t.low - y) / g, b = (*t.high - y) / g;
        dx_low = std::max(dx_low, std::min(a, b));
        dx_high = std::min(dx_high, std::max(a, b));
      }
    }
    if (information > 0.0) {
      const double sx = 1.0 / std::sqrt(information);
      u.standard_error = f.log_scale ? u.value * sx : sx;
    }
    if (any_range && !out_of_reach) {
      const double x_lo = std::min(coordinate(f, f.low), coordinate(f, f.high));
      const double x_hi = std::max(coordinate(f, f.low), coordinate(f, f.high));
      const double lo = std::max(x_lo, x_best + dx_low), hi = std::min(x_hi, x_best + dx_high);
      if (lo <= hi) {
        u.admissible_low = from_coordinate(f, lo);
        u.admissible_high = from_coordinate(f, hi);
      } else {
        u.notes.push_back("no value within its bounds puts every range target in range (the others held)");
      }
    }
    out.push_back(std::move(u));
  }
  return out;
}

namespace {

struct StoredStudy {
  std::int64_t id = 0;
  std::string name;
  std::vector<FreeParameter> free;
  std::vector<TargetBound> targets;
};

// Free parameters and targets as a stored study JSON writes them (the study file's own keys).
StoredStudy read_stored_study(std::int64_t id, const std::string& name, const nlohmann::json& j) {
  StoredStudy s{id, name, {}, {}};
  if (j.contains("parameters") && j["parameters"].is_object())
    for (const auto& [key, p] : j["parameters"].items())
      if (p.is_object() && p.contains("low") && p.contains("high") && p["low"].is_number() && p["high"].is_number())
        s.free.push_back({key, p["low"].get<double>(), p["high"].get<double>(), p.value("scale", "") == "log"});
  if (j.contains("targets") && j["targets"].is_array())
    for (const auto& t : j["targets"]) {
      if (!t.is_object() || !t.contains("measurement") || !t["measurement"].is_string()) continue;
      TargetBound b;
      b.measurement = t["measurement"].get<std::string>();
      if (t.contains("value") && t["value"].is_number()) b.value = t["value"].get<double>();
      if (t.contains("range") && t["range"].is_array() && t["range"].size() == 2 && t["range"][0].is_number() &&
          t["range"][1].is_number()) {
        b.low = t["range"][0].get<double>();
        b.high = t["range"][1].get<double>();
      }
      if (b.value || b.low) s.targets.push_back(b);
    }
  return s;
}

std::vector<StoredStudy> stored_studies(const db::Store& store) {
  std::vector<StoredStudy> out;
  db::Statement q = store.connection().prepare("SELECT id, name, json FROM study ORDER BY id");
  while (q.step()) {
    const auto j = nlohmann::json::parse(q.column_text(2), nullptr, false);
    if (!j.is_discarded()) out.push_back(read_stored_study(q.column_int64(0), q.column_text(1), j));
  }
  return out;
}

std::map<std::string, double> numeric_parameters(const nlohmann::json& j) {
  std::map<std::string, double> out;
  if (j.is_object())
    for (const auto& [key, v] : j.items())
      if (v.is_number()) out[key] = v.get<double>();
  return out;
}

bool same_value(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max({1.0, std::abs(a), std::abs(b)}); }

// One ranked point's figures, against the store's studies read once by the caller.
std::vector<StageUncertainty> row_uncertainty(const std::vector<StoredStudy>& studies, const db::RankingRow& row,
                                              const std::vector<db::PointMeasurements>& means) {
  std::vector<StageUncertainty> out;
  const auto own = std::find_if(means.begin(), means.end(), [&](const db::PointMeasurements& m) { return m.point_id == row.point_id; });
  if (own == means.end()) return out;
  const std::map<std::string, double> row_values = numeric_parameters(row.parameters);
  for (const StoredStudy& study : studies) {
    if (study.free.empty() || study.targets.empty()) continue;
    std::vector<ResponsePoint> points;
    std::vector<const db::PointMeasurements*> sources;
    for (const db::PointMeasurements& m : means)
      if (m.study_id == study.id && m.normal == row.normal && m.tangential == row.tangential &&
          m.adhesion == row.adhesion && m.rolling == row.rolling) {
        points.push_back({numeric_parameters(m.parameters), m.means});
        sources.push_back(&m);
      }
    // The row's own point in its own study; in another study, the point whose free values the row
    // carries (the stage's best, which the row's stage inherited). None: the study did not fit the row's values.
    std::optional<std::size_t> best;
    for (std::size_t k = 0; k < sources.size() && !best; ++k) {
      if (study.id == own->study_id) {
        if (sources[k]->point_id == row.point_id) best = k;
        continue;
      }
      const bool carries = std::all_of(study.free.begin(), study.free.end(), [&](const FreeParameter& f) {
        return row_values.count(f.name) && points[k].parameters.count(f.name) &&
               same_value(row_values.at(f.name), points[k].parameters.at(f.name));
      });
      if (carries) best = k;
    }
    if (!best) continue;
    std::map<std::string, double> noise = sources[*best]->standard_deviations;
    for (const auto& [name, sd] : own->standard_deviations) noise[name] = sd;  // the row's own replicates first
    StageUncertainty s;
    s.study = study.name;
    s.best_point_id = sources[*best]->point_id;
    s.points = int(points.size());
    s.parameters = parameter_uncertainty(study.free, study.targets, points, *best, noise);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace

std::vector<std::vector<StageUncertainty>> calibrated_parameters(const db::Store& store,
                                                                 const std::vector<db::RankingRow>& rows,
                                                                 const std::vector<db::PointMeasurements>& means) {
  const std::vector<StoredStudy> studies = stored_studies(store);
  std::vector<std::vector<StageUncertainty>> out;
  for (const db::RankingRow& row : rows) out.push_back(row_uncertainty(studies, row, means));
  return out;
}

}  // namespace demcal::calibration
