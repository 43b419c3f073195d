#include "calibration/analysis/condition_analysis.hpp"

#include <cmath>
#include <limits>
#include <ostream>
#include <set>

#include "calibration/scoring/scoring.hpp"
#include "calibration/study/study.hpp"
#include "db/store.hpp"
#include "kernel/common/format.hpp"

namespace demcal::calibration {

namespace {

using nlohmann::json;

struct StoredStudy {
  std::string name;
  StoredConditions conditions;
};

std::map<std::int64_t, StoredStudy> studies_with_conditions(const db::Store& store) {
  std::map<std::int64_t, StoredStudy> out;
  db::Statement q = store.connection().prepare("SELECT id, json FROM study ORDER BY id");
  while (q.step()) {
    const json study = json::parse(q.column_text(1));
    if (!study.is_object() || !study.contains("conditions")) continue;
    StoredStudy s;
    s.name = study.value("name", std::string("study"));
    s.conditions = stored_conditions(study);
    if (!s.conditions.conditions.empty()) out[q.column_int64(0)] = std::move(s);
  }
  return out;
}

// Sum of squared relative errors of `targets` (indices into all) at a point; nullopt when a mean is missing.
std::optional<double> objective(const std::vector<Target>& all, const std::vector<std::size_t>& targets,
                                const std::map<std::string, double>& means) {
  double sum = 0.0;
  for (std::size_t k : targets) {
    const auto m = means.find(all[k].measurement);
    if (m == means.end() || !std::isfinite(m->second)) return std::nullopt;
    const double e = relative_error(all[k], m->second);
    sum += e * e;
  }
  return sum;
}

// The point's numeric parameter values.
std::map<std::string, double> numbers_of(const json& point) {
  std::map<std::string, double> out;
  for (const auto& [k, v] : point.items())
    if (v.is_number()) out[k] = v.get<double>();
  return out;
}

// The parameter's value under condition c at a point: its own, or its relation's there.
std::optional<double> value_at(const Parameter& p, const std::map<std::string, double>& point, const Condition& c) {
  if (!p.relation) {
    const auto v = point.find(p.name);
    return v == point.end() ? std::nullopt : std::optional<double>(v->second);
  }
  for (const std::string& k : Relation::coefficients(p.relation->form))
    if (!point.count(p.name + "." + k)) return std::nullopt;
  if (!c.values.count(p.relation->of)) return std::nullopt;
  TestSpec under;
  under.condition_values = c.values;
  return p.value_under(under, point);
}

// A parameter the points vary and the scenes get: a range, or a relation with a coefficient range
// (its coefficients, which no scene gets and which have no path, are not fitted on their own).
bool searched(const Parameter& p, const std::vector<Parameter>& all) {
  if (p.paths.empty()) return false;
  if (!p.relation) return !p.value;
  for (const Parameter& q : all)
    if (q.name.starts_with(p.name + ".") && !q.value) return true;
  return false;
}

}  // namespace

std::vector<ConditionRelation> analyze_conditions(const db::Store& store) {
  std::vector<ConditionRelation> out;
  const auto studies = studies_with_conditions(store);
  if (studies.empty()) return out;
  // Points by study and combination.
  std::map<std::pair<std::int64_t, std::string>, std::vector<db::PointMeasurements>> groups;
  for (db::PointMeasurements& m : store.point_measurement_means()) {
    if (!studies.count(m.study_id) || m.complete_trials == 0) continue;
    const std::string combination = m.normal + " " + m.tangential + " " + m.adhesion + " " + m.rolling;
    groups[{m.study_id, combination}].push_back(std::move(m));
  }
  for (const auto& [key, points] : groups) {
    const StoredStudy& study = studies.at(key.first);
    const auto& conditions = study.conditions.conditions;
    const auto& targets = study.conditions.targets;
    // Each condition's best point, and the best by all the conditions' targets.
    std::vector<const db::PointMeasurements*> best(conditions.size(), nullptr);
    std::vector<double> best_objective(conditions.size(), std::numeric_limits<double>::infinity());
    const db::PointMeasurements* joint = nullptr;
    double joint_objective = std::numeric_limits<double>::infinity();
    for (const db::PointMeasurements& p : points) {
      double total = 0.0;
      bool all = true;
      for (std::size_t c = 0; c < conditions.size(); ++c) {
        const auto o = objective(targets, conditions[c].targets, p.means);
        if (!o) {
          all = false;
          continue;
        }
        total += *o;
        if (*o < best_objective[c]) best_objective[c] = *o, best[c] = &p;
      }
      if (all && total < joint_objective) joint_objective = total, joint = &p;
    }
    const std::vector<Parameter>& parameters = study.conditions.parameters;
    for (const Parameter& param : parameters) {
      if (!searched(param, parameters)) continue;
      // Against every value all conditions give (a relation: its own "of" only).
      std::set<std::string> xs;
      for (const auto& [k, v] : conditions.front().values) {
        bool everywhere = true;
        for (const Condition& c : conditions) everywhere = everywhere && c.values.count(k);
        if (everywhere) xs.insert(k);
      }
      if (param.relation) xs = {param.relation->of};
      for (const std::string& of : xs) {
        ConditionRelation rel;
        rel.study = study.name;
        rel.combination = key.second;
        rel.parameter = param.name;
        rel.of = of;
        std::vector<double> x, y;
        for (std::size_t c = 0; c < conditions.size(); ++c) {
          if (!best[c] || !conditions[c].values.count(of)) {
            rel.note += (rel.note.empty() ? "" : "; ") + conditions[c].name + ": no point with every target measured";
            continue;
          }
          const auto v = value_at(param, numbers_of(best[c]->parameters), conditions[c]);
          if (!v) continue;
          rel.best.push_back({conditions[c].name, conditions[c].values.at(of), *v, best_objective[c], best[c]->point_id});
          x.push_back(conditions[c].values.at(of));
          y.push_back(*v);
        }
        rel.fits.push_back(fit_relation("linear", x, y));
        if (x.size() >= 4) rel.fits.push_back(fit_relation("quadratic", x, y));
        bool positive = !x.empty();
        for (std::size_t i = 0; i < x.size(); ++i) positive = positive && x[i] > 0 && y[i] > 0;
        if (positive) rel.fits.push_back(fit_relation("power", x, y));
        if (param.relation && joint) {
          rel.joint_form = param.relation->form;
          const std::map<std::string, double> values = numbers_of(joint->parameters);
          for (const std::string& k : Relation::coefficients(rel.joint_form))
            if (const auto v = values.find(param.name + "." + k); v != values.end()) rel.joint_coefficients[k] = v->second;
        }
        out.push_back(std::move(rel));
      }
    }
  }
  return out;
}

json to_json(const std::vector<ConditionRelation>& relations) {
  json out = json::array();
  for (const ConditionRelation& r : relations) {
    json j = {{"study", r.study}, {"combination", r.combination}, {"parameter", r.parameter}, {"of", r.of}};
    j["per_condition"] = json::array();
    for (const ConditionBest& b : r.best)
      j["per_condition"].push_back({{"condition", b.condition}, {"x", b.x}, {"value", b.value},
                                    {"objective", b.objective}, {"point_id", b.point_id}});
    j["fits"] = json::array();
    for (const RelationFit& f : r.fits) {
      json jf = {{"form", f.form}, {"fitted", f.fitted}, {"coefficients", f.coefficients},
                 {"standard_errors", f.standard_errors}, {"dof", f.dof}, {"residual_sd", f.residual_sd}};
      if (!f.note.empty()) jf["note"] = f.note;
      j["fits"].push_back(jf);
    }
    if (!r.joint_form.empty()) j["joint"] = {{"form", r.joint_form}, {"coefficients", r.joint_coefficients}};
    if (!r.note.empty()) j["note"] = r.note;
    out.push_back(j);
  }
  return out;
}

void print_condition_relations(std::ostream& out, const std::vector<ConditionRelation>& relations) {
  if (relations.empty()) return;
  out << "\nPer condition (each condition's best point by its own targets) and the relation across them:\n";
  for (const ConditionRelation& r : relations) {
    out << "\n" << r.combination << ": " << r.parameter << " against " << r.of << " (" << r.study << ")\n";
    for (const ConditionBest& b : r.best)
      out << "  " << b.condition << "  " << r.of << " " << format_g(b.x) << "  " << r.parameter << " " << format_g(b.value)
          << "  objective " << format_g(b.objective) << "  point " << b.point_id << "\n";
    if (!r.note.empty()) out << "  " << r.note << "\n";
    for (const RelationFit& f : r.fits) {
      out << "  " << f.form << ": ";
      if (!f.fitted) {
        out << f.note << "\n";
        continue;
      }
      out << r.parameter << " = " << relation_text(f, r.of);
      if (f.dof > 0) {
        out << "  (se";
        for (double se : f.standard_errors) out << " " << format_g(se);
        out << "; residual sd " << format_g(f.residual_sd) << "; 95 % band";
        for (const ConditionBest& b : r.best) out << " " << format_g(f.band_95(b.x));
        out << " at the conditions)";
      } else {
        out << "  (" << f.note << ")";
      }
      out << "\n";
    }
    if (!r.joint_form.empty()) {
      out << "  jointly calibrated " << r.joint_form << " relation at the best point by all targets:";
      for (const auto& [k, v] : r.joint_coefficients) out << " " << k << " = " << format_g(v);
      out << "\n";
    }
  }
}

}  // namespace demcal::calibration
