#include "calibration/analysis/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iterator>
#include <limits>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "calibration/analysis/speed_error.hpp"
#include "db/store.hpp"
#include "doe/sensitivity.hpp"
#include "kernel/common/format.hpp"

namespace demcal::calibration {

namespace {

// A varying parameter as the analysis sees it: its input column's transform and bounds.
struct Input {
  std::string name;   // as shown
  std::string key;    // in the points' parameters
  bool log = false;   // analysed as log10(value)
  double low = 0, high = 0;  // bounds of the analysed value
  doe::ParameterRange range;  // for main effects, in analysed units
};

double analysed(const Input& in, double v) { return in.log ? std::log10(v) : v; }

// The quadratic's least-squares fit, or a linear one as a QuadraticSurface with zero
// second-order terms, so that sobol_indices serves both.
doe::QuadraticSurface fit_linear(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
  const int d = int(X.cols());
  const Eigen::Index n = X.rows();
  Eigen::MatrixXd A(n, d + 1);
  A.col(0).setOnes();
  A.rightCols(d) = X;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  if (qr.rank() < d + 1) throw std::invalid_argument("the points do not separate the parameters' linear terms");
  const Eigen::VectorXd b = qr.solve(y);
  doe::QuadraticSurface s;
  s.dimensions = d;
  s.coefficients = Eigen::VectorXd::Zero(doe::QuadraticSurface::term_count(d));
  s.coefficients.head(d + 1) = b;
  const double ss_res = (A * b - y).squaredNorm();
  const double ss_tot = (y.array() - y.mean()).matrix().squaredNorm();
  s.r_squared = ss_tot > 0 ? 1.0 - ss_res / ss_tot : 1.0;
  const double dof = double(n - (d + 1));
  s.adjusted_r_squared =
      dof > 0 ? 1.0 - (1.0 - s.r_squared) * double(n - 1) / dof : std::numeric_limits<double>::quiet_NaN();
  return s;
}

MeasurementSensitivity analyse_measurement(const std::string& name, const std::vector<Input>& inputs,
                                           const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
  MeasurementSensitivity m;
  m.measurement = name;
  m.points = int(X.rows());
  const int d = int(inputs.size());
  std::vector<std::string> names;
  for (const Input& in : inputs) names.push_back(in.name);
  std::optional<doe::QuadraticSurface> surface;
  const int quadratic_terms = doe::QuadraticSurface::term_count(d);
  if (m.points < quadratic_terms) {
    m.note = "too few points for a quadratic surface (" + std::to_string(m.points) + " < " +
             std::to_string(quadratic_terms) + " terms): linear fit";
  } else {
    try {
      surface = doe::fit_quadratic(X, y, names);
      m.surface = "quadratic";
    } catch (const std::invalid_argument& e) {
      m.note = std::string("no quadratic surface (") + e.what() + "): linear fit";
    }
  }
  if (!surface) {
    if (m.points < d + 1) {
      m.surface = "none";
      m.note = "too few points for even a linear fit (" + std::to_string(m.points) + " < " + std::to_string(d + 1) +
               "): main effects only";
    } else {
      try {
        surface = fit_linear(X, y);
        m.surface = "linear";
      } catch (const std::invalid_argument& e) {
        m.surface = "none";
        m.note = std::string("no linear fit either (") + e.what() + "): main effects only";
      }
    }
  }

  std::vector<doe::ParameterRange> ranges;
  std::vector<std::pair<double, double>> bounds;
  for (const Input& in : inputs) {
    ranges.push_back(in.range);
    bounds.emplace_back(in.low, in.high);
  }
  std::vector<std::optional<double>> effects(static_cast<std::size_t>(d));
  // main_effects needs both halves of every range populated; fall back one parameter at a time.
  for (int i = 0; i < d; ++i) try {
      effects[std::size_t(i)] = doe::main_effects(X.col(i), y, {ranges[std::size_t(i)]})[0];
    } catch (const std::invalid_argument&) {
    }
  std::optional<doe::SobolIndices> sobol;
  if (surface) {
    m.r_squared = surface->r_squared;
    if (std::isfinite(surface->adjusted_r_squared)) m.adjusted_r_squared = surface->adjusted_r_squared;
    sobol = doe::sobol_indices(*surface, bounds);
    m.variance = sobol->variance;
  }
  for (int i = 0; i < d; ++i) {
    ParameterSensitivity p;
    p.name = inputs[std::size_t(i)].name;
    p.main_effect = effects[std::size_t(i)];
    if (sobol) {
      p.first_order = sobol->first_order[std::size_t(i)];
      p.total = sobol->total[std::size_t(i)];
    }
    m.parameters.push_back(p);
  }
  // Most important first: total index, then the size of the main effect (all a "none" has).
  std::stable_sort(m.parameters.begin(), m.parameters.end(), [](const auto& a, const auto& b) {
    if (a.total != b.total) return a.total > b.total;
    return std::abs(a.main_effect.value_or(0.0)) > std::abs(b.main_effect.value_or(0.0));
  });
  return m;
}

CombinationAnalysis analyse_combination(const std::string& combination, const std::vector<const AnalysisPoint*>& points,
                                        const std::vector<doe::ParameterRange>& ranges) {
  CombinationAnalysis out;
  out.combination = combination;
  out.points = int(points.size());
  // Continuous parameters: numeric values that differ between the points.
  std::map<std::string, std::pair<double, double>> span;
  std::set<std::string> everywhere;
  for (const auto& [key, v] : points.front()->parameters) everywhere.insert(key);
  for (const AnalysisPoint* p : points) {
    std::set<std::string> here;
    for (const auto& [key, v] : p->parameters) {
      here.insert(key);
      auto [it, fresh] = span.try_emplace(key, v, v);
      it->second.first = std::min(it->second.first, v);
      it->second.second = std::max(it->second.second, v);
    }
    std::set<std::string> both;
    std::set_intersection(everywhere.begin(), everywhere.end(), here.begin(), here.end(),
                          std::inserter(both, both.begin()));
    everywhere = both;
  }
  std::vector<Input> inputs;
  for (const std::string& key : everywhere) {
    const auto [lo, hi] = span[key];
    if (!(hi > lo)) continue;
    Input in;
    in.key = key;
    in.name = key;
    in.low = lo;
    in.high = hi;
    const auto r = std::find_if(ranges.begin(), ranges.end(), [&](const auto& q) { return q.name == key; });
    if (r != ranges.end()) {
      in.log = r->log_scale;
      in.low = r->low;
      in.high = r->high;
    }
    if (in.log) {
      in.name = "log10(" + key + ")";
      in.low = std::log10(in.low);
      in.high = std::log10(in.high);
    }
    in.range = {in.name, in.low, in.high, false};
    inputs.push_back(in);
    out.parameters.push_back(in.name);
  }
  if (inputs.empty()) {
    out.note = "no parameter varies between the points: nothing to analyse";
    return out;
  }

  std::set<std::string> names;
  for (const AnalysisPoint* p : points)
    for (const auto& [name, v] : p->means) names.insert(name);
  for (const std::string& name : names) {
    std::vector<const AnalysisPoint*> with;
    for (const AnalysisPoint* p : points)
      if (const auto it = p->means.find(name); it != p->means.end() && std::isfinite(it->second)) with.push_back(p);
    if (with.empty()) continue;
    Eigen::MatrixXd X(Eigen::Index(with.size()), Eigen::Index(inputs.size()));
    Eigen::VectorXd y(Eigen::Index(with.size()));
    for (std::size_t r = 0; r < with.size(); ++r) {
      for (std::size_t k = 0; k < inputs.size(); ++k)
        X(Eigen::Index(r), Eigen::Index(k)) = analysed(inputs[k], with[r]->parameters.at(inputs[k].key));
      y[Eigen::Index(r)] = with[r]->means.at(name);
    }
    // A response that does not move (a particle count, the run time) says nothing about anything.
    const double spread = y.maxCoeff() - y.minCoeff();
    if (!(spread > 1e-12 * std::max(1.0, y.cwiseAbs().maxCoeff()))) {
      out.constant.push_back(name);
      continue;
    }
    out.measurements.push_back(analyse_measurement(name, inputs, X, y));
  }
  return out;
}

}  // namespace

Analysis analyze_points(const std::vector<AnalysisPoint>& points, const std::vector<doe::ParameterRange>& ranges) {
  std::map<std::pair<std::string, int>, std::vector<const AnalysisPoint*>> groups;
  for (const AnalysisPoint& p : points) groups[{p.combination, p.fidelity_level}].push_back(&p);
  Analysis a;
  for (const auto& [key, members] : groups) {
    a.combinations.push_back(analyse_combination(key.first, members, ranges));
    a.combinations.back().fidelity_level = key.second;
  }
  return a;
}

Analysis analyze_store(const db::Store& store) {
  std::map<std::int64_t, std::string> combination;
  {
    db::Statement q = store.connection().prepare("SELECT id, normal, tangential, adhesion, rolling FROM points");
    while (q.step())
      combination[q.column_int64(0)] =
          q.column_text(1) + " " + q.column_text(2) + " " + q.column_text(3) + " " + q.column_text(4);
  }
  // The study's ranges, as written: the stored JSON is the study itself, so its scene files need
  // not be where they were when the campaign ran.
  std::vector<doe::ParameterRange> ranges;
  {
    db::Statement q = store.connection().prepare("SELECT json FROM study ORDER BY id");
    while (q.step()) {
      const nlohmann::json study = nlohmann::json::parse(q.column_text(0));
      if (!study.contains("parameters") || !study["parameters"].is_object()) continue;
      for (const auto& [name, p] : study["parameters"].items())
        if (p.is_object() && p.contains("low") && p.contains("high") && p["low"].is_number() && p["high"].is_number())
          ranges.push_back({name, p["low"].get<double>(), p["high"].get<double>(), p.value("scale", "linear") == "log"});
    }
  }
  std::vector<AnalysisPoint> points;
  for (const db::PointMeasurements& m : store.point_measurement_means()) {
    AnalysisPoint p;
    p.combination = combination[m.point_id];
    for (const auto& [key, v] : m.parameters.items())
      if (v.is_number()) p.parameters[key] = v.get<double>();
    p.means = m.means;
    p.fidelity_level = m.fidelity_level;
    points.push_back(std::move(p));
  }
  Analysis a = analyze_points(points, ranges);
  a.level_names = fidelity_level_names(store);
  return a;
}

nlohmann::json to_json(const Analysis& analysis) {
  nlohmann::json out = nlohmann::json::array();
  for (const CombinationAnalysis& c : analysis.combinations) {
    nlohmann::json jc = {{"combination", c.combination}, {"fidelity_level", c.fidelity_level},
                         {"points", c.points}, {"parameters", c.parameters}, {"constant_measurements", c.constant}};
    if (c.fidelity_level < int(analysis.level_names.size()))
      jc["fidelity_name"] = analysis.level_names[std::size_t(c.fidelity_level)];
    if (!c.note.empty()) jc["note"] = c.note;
    nlohmann::json ms = nlohmann::json::array();
    for (const MeasurementSensitivity& m : c.measurements) {
      nlohmann::json jm = {{"measurement", m.measurement}, {"points", m.points}, {"surface", m.surface}};
      if (!m.note.empty()) jm["note"] = m.note;
      if (m.surface != "none") {
        jm["r_squared"] = m.r_squared;
        jm["adjusted_r_squared"] = m.adjusted_r_squared ? nlohmann::json(*m.adjusted_r_squared) : nlohmann::json();
        jm["variance"] = m.variance;
      }
      nlohmann::json ps = nlohmann::json::array();
      for (const ParameterSensitivity& p : m.parameters) {
        nlohmann::json jp = {{"name", p.name},
                             {"main_effect", p.main_effect ? nlohmann::json(*p.main_effect) : nlohmann::json()}};
        if (m.surface != "none") {
          jp["first_order"] = p.first_order;
          jp["total"] = p.total;
        }
        ps.push_back(jp);
      }
      jm["parameters"] = ps;
      ms.push_back(jm);
    }
    jc["measurements"] = ms;
    out.push_back(jc);
  }
  return out;
}

void print_analysis(std::ostream& out, const Analysis& analysis) {
  if (analysis.combinations.empty()) out << "no point has a complete trial yet: nothing to analyse\n";
  std::set<int> levels;
  for (const CombinationAnalysis& c : analysis.combinations) levels.insert(c.fidelity_level);
  // Only a store with several levels needs telling which one a block is.
  const bool several = levels.size() > 1 || analysis.level_names.size() > 1;
  if (several)
    out << "each fidelity level is analysed on its own (levels are never pooled); level 0 is the reference\n\n";
  for (const CombinationAnalysis& c : analysis.combinations) {
    out << "== " << c.combination;
    if (several) out << " at fidelity " << fidelity_level_label(analysis.level_names, c.fidelity_level);
    out << ": " << c.points << " point(s)";
    if (!c.parameters.empty()) {
      out << ", parameters:";
      for (const auto& p : c.parameters) out << ' ' << p;
    }
    out << '\n';
    if (!c.note.empty()) out << "   " << c.note << '\n';
    for (const MeasurementSensitivity& m : c.measurements) {
      out << "\n" << m.measurement << ": " << m.surface << " surface";
      if (m.surface != "none") {
        out << ", R^2 " << format_significant(m.r_squared, 4);
        if (m.adjusted_r_squared) out << " (adjusted " << format_significant(*m.adjusted_r_squared, 4) << ")";
      }
      out << ", " << m.points << " point(s)\n";
      if (!m.note.empty()) out << "  note: " << m.note << '\n';
      out << "  " << std::left << std::setw(4) << "#" << std::setw(28) << "parameter" << std::right << std::setw(14)
          << "main effect" << std::setw(10) << "S1" << std::setw(10) << "ST" << '\n';
      int rank = 0;
      for (const ParameterSensitivity& p : m.parameters) {
        out << "  " << std::left << std::setw(4) << ++rank << std::setw(28) << p.name << std::right << std::setw(14)
            << (p.main_effect ? format_significant(*p.main_effect, 4) : "-");
        if (m.surface != "none")
          out << std::setw(10) << format_significant(p.first_order, 3) << std::setw(10) << format_significant(p.total, 3);
        out << '\n';
      }
    }
    if (!c.constant.empty()) {
      out << "\nconstant over the points (not analysed):";
      for (const auto& n : c.constant) out << ' ' << n;
      out << '\n';
    }
    out << '\n';
  }
}

}  // namespace demcal::calibration
