#include "calibration/study/plan.hpp"

#include <stdexcept>

#include "calibration/study/content_hash.hpp"
#include "doe/box_behnken.hpp"
#include "doe/central_composite.hpp"
#include "doe/full_factorial.hpp"
#include "doe/latin_hypercube.hpp"
#include "doe/plackett_burman.hpp"
#include "doe/sobol.hpp"

namespace demcal::calibration {

nlohmann::json PlannedPoint::parameters_json() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, v] : values) j[name] = v;
  return j;
}

namespace {

doe::Design unit_design(const DesignSpec& d, int dims) {
  if (d.type == "full_factorial") return doe::full_factorial(d.levels);
  if (d.type == "lhs") return doe::latin_hypercube(d.points, dims, d.seed, d.iterations);
  if (d.type == "sobol") return doe::sobol(d.points, dims, d.seed, d.scramble);
  if (d.type == "ccd") {
    const doe::CcdKind kind = d.ccd_kind == "inscribed"      ? doe::CcdKind::inscribed
                              : d.ccd_kind == "face_centred" ? doe::CcdKind::face_centred
                                                             : doe::CcdKind::circumscribed;
    return doe::central_composite(dims, d.center_points, kind);
  }
  if (d.type == "box_behnken") return doe::box_behnken(dims, d.center_points);
  if (d.type == "plackett_burman") return doe::plackett_burman(dims);
  throw std::invalid_argument("unknown design type '" + d.type + "'");
}

}  // namespace

Eigen::MatrixXd design_values(const Study& study) {
  const auto ranges = study.range_parameters();
  const int dims = static_cast<int>(ranges.size());
  if (dims == 0 || !study.design) return Eigen::MatrixXd(1, 0);
  const DesignSpec& d = *study.design;
  if (d.type == "list") {
    Eigen::MatrixXd values(static_cast<Eigen::Index>(d.list.size()), dims);
    for (std::size_t i = 0; i < d.list.size(); ++i)
      for (int k = 0; k < dims; ++k) values(Eigen::Index(i), k) = d.list[i].at(ranges[k]->name);
    return values;
  }
  std::vector<doe::ParameterRange> r;
  for (const Parameter* p : ranges) r.push_back(p->range);
  return doe::scale_design(unit_design(d, dims), r);
}

nlohmann::json written_tests(const Study& study) {
  nlohmann::json tests = nlohmann::json::array();
  for (const TestSpec& t : study.tests) tests.push_back({{"name", t.name}, {"scene", t.scene}});
  return tests;
}

std::string tests_hash(const Study& study) {
  const nlohmann::json tests = written_tests(study);
  if (!study.staged_hash.empty()) return content_hash({{"tests", tests}, {"staged", study.staged_hash}, {"stage", study.name}});
  return content_hash(tests);
}

PlannedPoint plan_point(const Study& study, const ModelCombination& combo, const Eigen::VectorXd& range_values,
                        const std::string& tests_hash) {
  const auto ranges = study.range_parameters();
  PlannedPoint p;
  p.models = combo;
  for (const Parameter& q : study.parameters)
    if (q.value) p.values[q.name] = *q.value;
  for (std::size_t k = 0; k < ranges.size(); ++k) p.values[ranges[k]->name] = range_values[Eigen::Index(k)];
  p.hash = content_hash({{"models", combo.to_json()}, {"parameters", p.parameters_json()}, {"tests", tests_hash}});
  return p;
}

std::string common_seed_key(const std::string& tests_hash, const ModelCombination& combo) {
  return content_hash({{"tests", tests_hash}, {"models", combo.to_json()}});
}

std::vector<PlannedTrial> plan_trials(const Study& study, const PlannedPoint& p, std::size_t point,
                                      const std::string& seed_key) {
  std::vector<PlannedTrial> trials;
  for (int r = 0; r < study.replicates; ++r) {
    PlannedTrial t;
    t.point = point;
    t.replicate = r + 1;
    const std::string& key = !seed_key.empty() ? seed_key : !p.seed_hash.empty() ? p.seed_hash : p.hash;
    t.seed = seed_from_hash(content_hash({{"point", key}, {"replicate", r}}));
    t.hash = content_hash({{"point", p.hash}, {"replicate", r}, {"fidelity", p.fidelity_level}, {"seed", t.seed}});
    trials.push_back(std::move(t));
  }
  return trials;
}

std::vector<PlannedPoint> design_points(const Study& study) {
  const Eigen::MatrixXd rows = design_values(study);
  const std::string tests = tests_hash(study);
  std::vector<PlannedPoint> points;
  for (const ModelCombination& combo : study.combinations)
    for (Eigen::Index i = 0; i < rows.rows(); ++i) points.push_back(plan_point(study, combo, rows.row(i).transpose(), tests));
  return points;
}

PlannedPoint at_level(const Study& study, const PlannedPoint& base, int level) {
  PlannedPoint p = base;
  p.fidelity_level = level;
  p.seed_hash = base.hash;
  const nlohmann::json& written = study.fidelity ? study.fidelity->levels.at(std::size_t(level)).json : nlohmann::json();
  p.hash = content_hash({{"point", base.hash}, {"fidelity", {{"level", level}, {"as_written", written}}}});
  return p;
}

void add_trials(const Study& study, Plan& plan) {
  const std::string tests = study.common_random_numbers ? tests_hash(study) : std::string();
  for (std::size_t i = 0; i < plan.points.size(); ++i) {
    const std::string key = study.common_random_numbers ? common_seed_key(tests, plan.points[i].models) : std::string();
    for (PlannedTrial& t : plan_trials(study, plan.points[i], i, key)) plan.trials.push_back(std::move(t));
  }
}

Plan plan_campaign(const Study& study) {
  if (study.optimizer) throw std::invalid_argument("an optimizer study has no fixed design to enumerate");
  Plan plan;
  for (const PlannedPoint& base : design_points(study)) {
    if (!study.fidelity) {
      plan.points.push_back(base);
    } else if (study.fidelity->mode == FidelityMode::screen) {
      plan.points.push_back(at_level(study, base, study.fidelity->screen_level));
    } else {
      for (std::size_t k = 0; k < study.fidelity->levels.size(); ++k) plan.points.push_back(at_level(study, base, int(k)));
    }
  }
  add_trials(study, plan);
  return plan;
}

}  // namespace demcal::calibration
