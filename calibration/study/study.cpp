#include "calibration/study/study.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <filesystem>
#include <set>
#include <stdexcept>

#include <nlopt.h>

#include "calibration/study/content_hash.hpp"
#include "calibration/study/displacement_csv.hpp"
#include "calibration/study/fidelity.hpp"
#include "calibration/study/plan.hpp"
#include "calibration/study/scene_patch.hpp"
#include "calibration/study/scene_runner.hpp"
#include "doe/combinations.hpp"
#include "kernel/common/input_error.hpp"
#include "kernel/contact/registry.hpp"
#include "kernel/json/json_reader.hpp"
#include "kernel/scenes/draft_angles.hpp"

namespace demcal::calibration {

using nlohmann::json;
namespace fs = std::filesystem;

nlohmann::json ModelCombination::to_json() const {
  return {{"normal", normal}, {"tangential", tangential}, {"adhesion", adhesion}, {"rolling", rolling}};
}

std::string ModelCombination::text() const { return normal + " " + tangential + " " + adhesion + " " + rolling; }

bool Parameter::patches(const std::string& test) const {
  return tests.empty() || std::find(tests.begin(), tests.end(), test) != tests.end();
}

const std::vector<std::string>& Relation::coefficients(const std::string& form) {
  static const std::vector<std::string> linear{"a", "b"}, quadratic{"a", "b", "c"}, none;
  if (form == "linear" || form == "power") return linear;
  return form == "quadratic" ? quadratic : none;
}

double Relation::value(const std::map<std::string, double>& c, double x) const {
  if (form == "power") return c.at("a") * std::pow(x, c.at("b"));
  const double linear = c.at("a") + c.at("b") * x;
  return form == "quadratic" ? linear + c.at("c") * x * x : linear;
}

double Parameter::value_under(const TestSpec& test, const std::map<std::string, double>& values) const {
  std::map<std::string, double> c;
  for (const std::string& k : Relation::coefficients(relation->form)) c[k] = values.at(name + "." + k);
  return relation->value(c, test.condition_values.at(relation->of));
}

std::vector<const Parameter*> Study::range_parameters() const {
  std::vector<const Parameter*> out;
  for (const Parameter& p : parameters)
    if (!p.value && !p.relation) out.push_back(&p);
  return out;
}

namespace {

// Why the combination cannot run, or "": the kernel's rule (kernel/contact/registry.hpp).
std::string combination_problem(const ModelCombination& c) {
  contact::ModelChoice m;
  const std::string* names[] = {&c.normal, &c.tangential, &c.adhesion, &c.rolling};
  for (contact::Slot slot : contact::all_slots())
    contact::set_model(m, slot, contact::find_model(slot, *names[int(slot)])->index);
  return contact::invalid_combination_reason(m);
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

// JSON pointers escape '/' and '~' inside keys.
// "/i" for entry i of a list of several, "" for a lone entry (its path is the list's own).
std::string list_index(std::size_t size, std::size_t i) {
  if (size <= 1) return "";
  std::string out = "/";
  out += std::to_string(i);
  return out;
}

std::string key_path(const std::string& path, const std::string& key) {
  std::string k;
  for (char c : key) k += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
  return path + "/" + k;
}

std::optional<std::int64_t> integer(JsonReader& r, const json& obj, const std::string& path, const std::string& key,
                                    std::optional<std::int64_t> fallback, std::int64_t min) {
  if (!obj.is_object() || !obj.contains(key)) {
    if (!fallback) r.error(path + "/" + key, "missing; expected an integer >= " + std::to_string(min));
    return fallback;
  }
  const json& v = obj.at(key);
  if (!v.is_number() || std::floor(v.get<double>()) != v.get<double>() || v.get<double>() < double(min)) {
    r.error(path + "/" + key, "expected an integer >= " + std::to_string(min) + ", got " + json_type_name(v));
    return fallback;
  }
  return v.get<std::int64_t>();
}

// [low, high] as two numbers with low <= high.
std::optional<std::pair<double, double>> band(JsonReader& r, const json& v, const std::string& at) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
    r.error(at, "expected [low, high] (two numbers), got " + (v.is_array() ? v.dump() : json_type_name(v)));
    return std::nullopt;
  }
  const double lo = v[0].get<double>(), hi = v[1].get<double>();
  if (!(lo <= hi)) {
    r.error(at, "expected low <= high, got [" + num(lo) + ", " + num(hi) + "]");
    return std::nullopt;
  }
  return std::make_pair(lo, hi);
}

std::vector<std::string> string_list(JsonReader& r, const json& v, const std::string& at) {
  std::vector<std::string> out;
  if (v.is_string()) return {v.get<std::string>()};
  if (!v.is_array() || v.empty()) {
    r.error(at, "expected a non-empty array of strings, got " + (v.is_array() ? std::string("[]") : json_type_name(v)));
    return out;
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i].is_string())
      out.push_back(v[i].get<std::string>());
    else
      r.error(at + "/" + std::to_string(i), "expected a string, got " + json_type_name(v[i]));
  }
  return out;
}

void read_tests(JsonReader& r, const json& root, const std::string& file, Study& s) {
  const json* tests = r.member(root, "", "tests", json::value_t::array, true);
  if (!tests) return;
  if (tests->empty()) r.error("/tests", "expected at least one test scene, got []");
  const fs::path dir = fs::path(file).parent_path();
  for (std::size_t k = 0; k < tests->size(); ++k) {
    const std::string at = "/tests/" + std::to_string(k);
    const json& t = (*tests)[k];
    if (!t.is_object()) {
      r.error(at, "expected a scene object or {\"scene\": \"FILE.json\"}, got " + json_type_name(t));
      continue;
    }
    TestSpec spec;
    spec.name = tests->size() > 1 ? "t" + std::to_string(k) : "";
    spec.file = file;
    if (t.contains("scene")) {
      r.known_keys(t, at, {"scene", "name"});
      if (t.contains("name")) spec.name = r.string(t, at, "name").value_or(spec.name);
      spec.base = spec.name;
      const json& scene = t["scene"];
      if (scene.is_string()) {
        const fs::path p = dir / scene.get<std::string>();
        spec.file = p.lexically_normal().string();
        try {
          spec.scene = JsonReader::parse_file(spec.file);
        } catch (const InputError& e) {
          r.error(at + "/scene", std::string("cannot read the scene: ") + e.what());
          continue;
        }
      } else if (scene.is_object()) {
        spec.scene = scene;
      } else {
        r.error(at + "/scene", "expected a file name or a scene object, got " + json_type_name(scene));
        continue;
      }
    } else {
      spec.scene = t;
    }
    spec.base = spec.name;
    const auto test = spec.scene.find("test");
    if (test == spec.scene.end() || !test->is_string())
      r.error(spec.file == file ? at + "/test" : at + "/scene",
              (spec.file == file ? "" : spec.file + " has no \"test\": ") +
                  std::string("expected a string naming the test; known: ") + join(known_tests()));
    else if (!is_known_test(test->get<std::string>()))
      r.error(at + "/test", "unknown test '" + test->get<std::string>() + "'; known: " + join(known_tests()));
    else
      s.tests.push_back(std::move(spec));
  }
}

void read_models(JsonReader& r, const json& root, Study& s) {
  const json* m = root.contains("models") ? &root["models"] : nullptr;
  if (!m) {
    r.error("/models", "missing; expected {\"normal\": [...], \"tangential\": [...], ...} or a list of combinations");
    return;
  }
  auto check = [&](contact::Slot slot, const std::string& name, const std::string& at) {
    if (contact::find_model(slot, name)) return true;
    const std::string key(contact::slot_name(slot));
    r.error(at, "unknown " + key + " model '" + name + "'; known: " + contact::known_models(slot));
    return false;
  };
  if (m->is_object()) {
    r.known_keys(*m, "/models", contact::slot_names());
    std::vector<std::vector<std::string>> slots;
    bool ok = true;
    for (contact::Slot slot_id : contact::all_slots()) {
      const std::string slot(contact::slot_name(slot_id));
      const std::string at = "/models/" + slot;
      std::vector<std::string> names;
      if (!m->contains(slot)) {
        if (slot == "normal" || slot == "tangential") {
          r.error(at, "missing; expected a list of " + slot + " models from: " + contact::known_models(slot_id));
          ok = false;
        } else {
          names = {"none"};
        }
      } else {
        names = string_list(r, (*m)[slot], at);
        for (std::size_t i = 0; i < names.size(); ++i)
          ok = check(slot_id, names[i], (*m)[slot].is_string() ? at : at + "/" + std::to_string(i)) && ok;
        ok = ok && !names.empty();
      }
      slots.push_back(names);
    }
    if (!ok) return;
    for (const auto& c : doe::cross_product(slots)) {
      const ModelCombination combo{c[0], c[1], c[2], c[3]};
      const std::string why = combination_problem(combo);
      if (why.empty())
        s.combinations.push_back(combo);
      else
        s.skipped_combinations.push_back(c[0] + " " + c[1] + " " + c[2] + " " + c[3] + ": " + why);
    }
    if (s.combinations.empty())
      r.error("/models", "expected at least one valid combination, got none: " + join(s.skipped_combinations));
  } else if (m->is_array() && !m->empty()) {
    for (std::size_t i = 0; i < m->size(); ++i) {
      const std::string at = "/models/" + std::to_string(i);
      const json& c = (*m)[i];
      if (!c.is_object()) {
        r.error(at, "expected a combination object {\"normal\": ..., \"tangential\": ...}, got " + json_type_name(c));
        continue;
      }
      r.known_keys(c, at, contact::slot_names());
      ModelCombination combo;
      std::string* fields[] = {&combo.normal, &combo.tangential, &combo.adhesion, &combo.rolling};
      bool ok = true;
      for (std::size_t k = 0; k < 4; ++k) {
        const contact::Slot slot_id = contact::all_slots()[k];
        const std::string slot(contact::slot_name(slot_id));
        const auto v = r.string(c, at, slot, k >= 2 ? std::optional<std::string>("none") : std::nullopt);
        ok = v && check(slot_id, *v, at + "/" + slot) && ok;
        if (v) *fields[k] = *v;
      }
      if (!ok) continue;
      if (const std::string why = combination_problem(combo); !why.empty())
        r.error(at, "invalid combination: " + why);
      else
        s.combinations.push_back(combo);
    }
  } else {
    r.error("/models", "expected an object of per-slot lists or a non-empty list of combinations, got " +
                           (m->is_array() ? std::string("[]") : json_type_name(*m)));
  }
}

// A fixed value or a low/high range (with its scale) of parameter `name` from `p` at `at`, or nothing
// after reporting what is wrong.
std::optional<Parameter> value_or_range(JsonReader& r, const json& p, const std::string& at, const std::string& name) {
  Parameter q;
  q.name = name;
  const bool fixed = p.contains("value");
  const bool ranged = p.contains("low") || p.contains("high");
  if (fixed && ranged) {
    r.error(at, "expected either \"value\" or \"low\" and \"high\", got both");
    return std::nullopt;
  }
  if (!fixed && !ranged) {
    r.error(at, "expected \"value\" (fixed) or \"low\" and \"high\" (a range), got neither");
    return std::nullopt;
  }
  if (fixed) {
    q.value = r.number(p, at, "value");
    if (!q.value) return std::nullopt;
    return q;
  }
  const auto lo = r.number(p, at, "low");
  const auto hi = r.number(p, at, "high");
  const std::string scale = r.string(p, at, "scale", "linear").value_or("linear");
  if (scale != "linear" && scale != "log") r.error(at + "/scale", "expected \"linear\" or \"log\", got \"" + scale + "\"");
  if (!lo || !hi) return std::nullopt;
  if (!(*lo < *hi)) {
    r.error(at, "expected low < high, got low " + num(*lo) + ", high " + num(*hi));
    return std::nullopt;
  }
  if (scale == "log" && !(*lo > 0)) {
    r.error(at + "/low", "a log-scale range needs low > 0, got " + num(*lo));
    return std::nullopt;
  }
  q.range = {name, *lo, *hi, scale == "log"};
  return q;
}

// "relation": {"form", "of", "coefficients": {"a": {"low", "high"} or {"value"}, ...}} of parameter
// q: each coefficient becomes a parameter "NAME.a" of its own (with no path: q is what is written).
void read_relation(JsonReader& r, const json& rel, const std::string& at, Parameter& q, Study& s) {
  if (!rel.is_object()) {
    r.error(at, "expected {\"form\": \"linear\", \"of\": \"CONDITION_VALUE\", \"coefficients\": {...}}, got " +
                    json_type_name(rel));
    return;
  }
  r.known_keys(rel, at, {"form", "of", "coefficients"});
  Relation relation;
  relation.form = r.string(rel, at, "form").value_or("");
  relation.of = r.string(rel, at, "of").value_or("");
  const std::vector<std::string>& names = Relation::coefficients(relation.form);
  if (!relation.form.empty() && names.empty())
    r.error(at + "/form", "unknown form '" + relation.form + "'; known: linear (a + b x), quadratic (a + b x + c x^2), "
                          "power (a x^b)");
  const json* coefficients = r.member(rel, at, "coefficients", json::value_t::object, true);
  q.relation = relation;
  if (!coefficients || names.empty()) return;
  r.known_keys(*coefficients, at + "/coefficients", names);
  for (const std::string& k : names) {
    const std::string c_at = at + "/coefficients/" + k;
    if (!coefficients->contains(k)) {
      r.error(c_at, "missing; a " + relation.form + " relation takes coefficients " + join(names));
      continue;
    }
    if (!(*coefficients)[k].is_object()) {
      r.error(c_at, "expected {\"low\", \"high\"} or {\"value\"}, got " + json_type_name((*coefficients)[k]));
      continue;
    }
    r.known_keys((*coefficients)[k], c_at, {"value", "low", "high", "scale"});
    if (auto c = value_or_range(r, (*coefficients)[k], c_at, q.name + "." + k)) s.parameters.push_back(std::move(*c));
  }
}

void read_parameters(JsonReader& r, const json& root, Study& s) {
  const json* params = r.member(root, "", "parameters", json::value_t::object, false);
  if (!params) return;
  for (const auto& [name, p] : params->items()) {
    const std::string at = key_path("/parameters", name);
    if (!p.is_object()) {
      r.error(at, "expected {\"path\": \"/json/pointer\", \"value\": v} or {\"path\", \"low\", \"high\"}, got " +
                      json_type_name(p));
      continue;
    }
    r.known_keys(p, at, {"path", "value", "low", "high", "scale", "test", "relation"});
    Parameter q;
    q.name = name;
    if (!p.contains("path"))
      r.error(at + "/path", "missing; expected a JSON pointer into the scene, e.g. \"/interactions/0/friction\"");
    else
      q.paths = string_list(r, p["path"], at + "/path");
    if (p.contains("test")) q.tests = string_list(r, p["test"], at + "/test");
    if (p.contains("relation")) {
      if (p.contains("value") || p.contains("low") || p.contains("high") || p.contains("scale"))
        r.error(at, "a parameter with a \"relation\" takes its values from the relation's coefficients: drop "
                    "\"value\", \"low\", \"high\" and \"scale\"");
      read_relation(r, p["relation"], at + "/relation", q, s);
      s.parameters.push_back(std::move(q));
      continue;
    }
    const auto v = value_or_range(r, p, at, name);
    if (!v) continue;
    q.value = v->value;
    q.range = v->range;
    s.parameters.push_back(std::move(q));
  }
}

void read_design(JsonReader& r, const json& root, Study& s) {
  const json* d = r.member(root, "", "design", json::value_t::object, false);
  if (!d) return;
  DesignSpec spec;
  spec.type = r.string(*d, "/design", "type").value_or("");
  const std::size_t dims = s.range_parameters().size();
  const std::vector<std::string> known{"full_factorial", "lhs",   "sobol", "ccd", "box_behnken",
                                       "plackett_burman", "list"};
  if (spec.type == "full_factorial") {
    r.known_keys(*d, "/design", {"type", "levels"});
    if (!d->contains("levels")) {
      r.error("/design/levels", "missing; expected a level count (>= 1) or one per range parameter");
    } else if ((*d)["levels"].is_array()) {
      const json& l = (*d)["levels"];
      if (l.size() != dims)
        r.error("/design/levels", "expected " + std::to_string(dims) + " level counts (one per range parameter), got " +
                                      std::to_string(l.size()));
      for (std::size_t i = 0; i < l.size(); ++i) {
        if (l[i].is_number_integer() && l[i].get<std::int64_t>() >= 1)
          spec.levels.push_back(l[i].get<int>());
        else
          r.error("/design/levels/" + std::to_string(i), "expected an integer >= 1, got " + json_type_name(l[i]));
      }
    } else if (const auto v = integer(r, *d, "/design", "levels", std::nullopt, 1)) {
      spec.levels.assign(dims, int(*v));
    }
  } else if (spec.type == "lhs" || spec.type == "sobol") {
    if (spec.type == "lhs")
      r.known_keys(*d, "/design", {"type", "points", "seed", "iterations"});
    else
      r.known_keys(*d, "/design", {"type", "points", "seed", "scramble"});
    spec.points = int(integer(r, *d, "/design", "points", std::nullopt, 1).value_or(1));
    spec.seed = std::uint64_t(integer(r, *d, "/design", "seed", 1, 0).value_or(1));
    spec.iterations = int(integer(r, *d, "/design", "iterations", 2000, 0).value_or(2000));
    spec.scramble = r.boolean(*d, "/design", "scramble", true);
  } else if (spec.type == "ccd" || spec.type == "box_behnken") {
    if (spec.type == "ccd") {
      r.known_keys(*d, "/design", {"type", "kind", "center_points"});
      spec.ccd_kind = r.string(*d, "/design", "kind", "circumscribed").value_or("circumscribed");
      if (spec.ccd_kind != "circumscribed" && spec.ccd_kind != "inscribed" && spec.ccd_kind != "face_centred")
        r.error("/design/kind", "expected circumscribed, inscribed or face_centred, got \"" + spec.ccd_kind + "\"");
    } else {
      r.known_keys(*d, "/design", {"type", "center_points"});
    }
    spec.center_points = int(integer(r, *d, "/design", "center_points", 1, 0).value_or(1));
  } else if (spec.type == "plackett_burman") {
    r.known_keys(*d, "/design", {"type"});
  } else if (spec.type == "list") {
    r.known_keys(*d, "/design", {"type", "points"});
    const json* pts = r.member(*d, "/design", "points", json::value_t::array, true);
    if (pts && pts->empty()) r.error("/design/points", "expected at least one point, got []");
    for (std::size_t i = 0; pts && i < pts->size(); ++i) {
      const std::string at = "/design/points/" + std::to_string(i);
      const json& pt = (*pts)[i];
      if (!pt.is_object()) {
        r.error(at, "expected an object of range-parameter values, got " + json_type_name(pt));
        continue;
      }
      std::map<std::string, double> values;
      std::vector<std::string> names;
      for (const Parameter* p : s.range_parameters()) names.push_back(p->name);
      r.known_keys(pt, at, names);
      for (const Parameter* p : s.range_parameters()) {
        const auto v = r.number(pt, at, p->name);
        if (!v) continue;
        if (*v < p->range.low || *v > p->range.high)
          r.error(key_path(at, p->name), "expected a value in [" + num(p->range.low) + ", " + num(p->range.high) +
                                             "] (the parameter's range), got " + num(*v));
        values[p->name] = *v;
      }
      spec.list.push_back(values);
    }
  } else if (!spec.type.empty()) {
    r.error("/design/type", "unknown design '" + spec.type + "'; known: " + join(known));
  }
  bool ranges_written = false;  // a range with a mistake is reported where it is written
  if (root.contains("parameters") && root["parameters"].is_object())
    for (const auto& [name, p] : root["parameters"].items())
      ranges_written = ranges_written || (p.is_object() && (p.contains("low") || p.contains("high")));
  if (dims == 0 && !ranges_written)
    r.error("/design", "no parameter has a range (low, high), so there is nothing to design; remove \"design\"");
  s.design = spec;
}

std::string nlopt_algorithms() {
  std::vector<std::string> names;
  for (int a = 0; a < NLOPT_NUM_ALGORITHMS; ++a) names.push_back(nlopt_algorithm_to_string(nlopt_algorithm(a)));
  return join(names);
}

// "start": {"NAME": value}: each a range parameter's value inside its range, in unit coordinates.
std::vector<double> start_point(JsonReader& r, const json& start, const Study& s) {
  const std::vector<const Parameter*> ranges = s.range_parameters();
  std::vector<double> unit(ranges.size(), 0.5);
  std::string names;
  for (const Parameter* p : ranges) names += (names.empty() ? "" : ", ") + p->name;
  for (const auto& [name, v] : start.items()) {
    const std::string at = "/optimizer/start/" + name;
    const auto it = std::find_if(ranges.begin(), ranges.end(), [&](const Parameter* p) { return p->name == name; });
    if (it == ranges.end()) {
      r.error(at, "expected the name of a parameter with a range (" + names + "), got '" + name + "'");
      continue;
    }
    const doe::ParameterRange& range = (*it)->range;
    const double value = r.in_range(start, "/optimizer/start", name, range.low, range.high, false, false, range.low);
    unit[std::size_t(it - ranges.begin())] = range.to_unit(value);
  }
  return unit;
}

void read_optimizer(JsonReader& r, const json& root, Study& s) {
  const json* o = r.member(root, "", "optimizer", json::value_t::object, false);
  if (!o) return;
  r.known_keys(*o, "/optimizer", {"method", "max_evaluations", "xtol_rel", "ftol_rel", "relative_step", "start"});
  OptimizerSpec spec;
  spec.method = r.string(*o, "/optimizer", "method").value_or("");
  if (spec.method.starts_with("nlopt:")) {
    const std::string algorithm = spec.method.substr(6);
    if (nlopt_algorithm_from_string(algorithm.c_str()) < 0)
      r.error("/optimizer/method", "unknown NLopt algorithm '" + algorithm + "'; known: " + nlopt_algorithms());
  } else if (spec.method != "ceres" && !spec.method.empty()) {
    r.error("/optimizer/method", "expected \"nlopt:<ALGORITHM>\" (e.g. \"nlopt:LN_BOBYQA\") or \"ceres\", got \"" +
                                     spec.method + "\"");
  }
  spec.max_evaluations = int(integer(r, *o, "/optimizer", "max_evaluations", 100, 1).value_or(100));
  if (o->contains("xtol_rel")) spec.xtol_rel = r.positive(*o, "/optimizer", "xtol_rel");
  if (o->contains("ftol_rel")) spec.ftol_rel = r.positive(*o, "/optimizer", "ftol_rel");
  spec.relative_step = r.in_range(*o, "/optimizer", "relative_step", 0, 1, true, false, 0.05);
  if (s.range_parameters().empty())
    r.error("/optimizer", "an optimizer needs at least one parameter with a range (low, high)");
  if (const json* start = r.member(*o, "/optimizer", "start", json::value_t::object, false))
    spec.start_unit = start_point(r, *start, s);
  if (root.contains("design")) r.error("/optimizer", "expected either \"design\" or \"optimizer\", got both");
  // The criterion's bands pass or fail; only targets give an optimiser a value to minimise.
  if (!root.contains("targets") || !root["targets"].is_array() || root["targets"].empty())
    r.error("/optimizer", "an optimizer needs at least one target (\"targets\") to minimise, got none");
  s.optimizer = spec;
}

// {"csv": file, "measurement_prefix": "markers", "tolerance": 0}: measured marker displacements
// (displacement_csv.hpp), the file relative to the study's folder.
void read_csv_targets(JsonReader& r, const json& t, const std::string& at, Study& s) {
  r.known_keys(t, at, {"csv", "measurement_prefix", "tolerance"});
  const std::string csv = r.string(t, at, "csv").value_or("");
  const std::string prefix = r.string(t, at, "measurement_prefix", std::string("markers")).value_or("markers");
  const double tolerance = r.in_range(t, at, "tolerance", 0.0, 1e300, false, true, 0.0);
  if (csv.empty()) return;
  const fs::path path = fs::path(csv).is_absolute() ? fs::path(csv) : fs::path(s.file).parent_path() / csv;
  try {
    for (Target& target : marker_targets(read_marker_csv(path.string()), prefix, tolerance)) {
      target.json_path = at + "/csv";
      s.targets.push_back(target);
    }
  } catch (const InputError& e) {
    r.error(at + "/csv", e.what());
  }
}

// "objective": what points rank by among the targets (calibration/scoring/scoring.cpp reads it from
// Study::json): squared_relative (default), sum_relative_errors (seed 002 eq. 20), sum_squared_errors
// (eq. 21).
void read_objective(JsonReader& r, const json& root) {
  if (!root.contains("objective")) return;
  const std::string o = r.string(root, "", "objective").value_or("");
  if (o != "squared_relative" && o != "sum_relative_errors" && o != "sum_squared_errors" && !o.empty())
    r.error("/objective", "unknown objective '" + o + "'; known: squared_relative, sum_relative_errors (seed 002 eq. 20), "
                          "sum_squared_errors (seed 002 eq. 21)");
}

// One {"measurement", "value", "tolerance"} or {"measurement", "range"} target at `at`.
Target read_target(JsonReader& r, const json& t, const std::string& at) {
  r.known_keys(t, at, {"name", "measurement", "value", "tolerance", "range"});
  Target target;
  target.json_path = at + "/measurement";
  target.measurement = r.string(t, at, "measurement").value_or("");
  target.name = r.string(t, at, "name", target.measurement).value_or(target.measurement);
  const bool has_value = t.contains("value"), has_range = t.contains("range");
  if (has_value == has_range) {
    r.error(at, std::string("expected either \"value\" with \"tolerance\" or \"range\": [low, high], got ") +
                    (has_value ? "both" : "neither"));
  } else if (has_value) {
    target.value = r.number(t, at, "value");
    target.tolerance = r.number(t, at, "tolerance");
    if (target.tolerance && !(*target.tolerance >= 0))
      r.error(at + "/tolerance", "expected a number >= 0, got " + num(*target.tolerance));
  } else if (const auto b = band(r, t["range"], at + "/range")) {
    target.low = b->first;
    target.high = b->second;
  }
  return target;
}

void read_targets(JsonReader& r, const json& root, Study& s) {
  const json* targets = r.member(root, "", "targets", json::value_t::array, false);
  for (std::size_t i = 0; targets && i < targets->size(); ++i) {
    const std::string at = "/targets/" + std::to_string(i);
    const json& t = (*targets)[i];
    if (!t.is_object()) {
      r.error(at, "expected {\"measurement\", \"value\", \"tolerance\"} or {\"measurement\", \"range\"}, got " +
                      json_type_name(t));
      continue;
    }
    if (t.contains("csv")) {
      read_csv_targets(r, t, at, s);
      continue;
    }
    s.targets.push_back(read_target(r, t, at));
  }
}

// Target names must be unique over the study's and its conditions' targets.
void check_target_names(JsonReader& r, const Study& s) {
  std::set<std::string> names;
  for (const Target& t : s.targets)
    if (!t.name.empty() && !names.insert(t.name).second) r.error("/targets", "duplicate target name '" + t.name + "'");
}

// "conditions": [{"name", "values": {"moisture": 0.21}, "targets": [...]}, ...]. Every test runs once
// per condition, named CONDITION (a lone test) or CONDITION.TEST, so its measurements read
// "CONDITION.NAME"; a condition's targets name the measurements as without conditions and are
// prefixed with the condition. A relation's "of" must be a value of every condition.
void read_conditions(JsonReader& r, const json& root, Study& s) {
  const json* list = r.member(root, "", "conditions", json::value_t::array, false);
  if (list) {
    if (list->empty()) r.error("/conditions", "expected at least one condition, got []");
    std::set<std::string> names;
    for (std::size_t i = 0; i < list->size(); ++i) {
      const std::string at = "/conditions/" + std::to_string(i);
      const json& c = (*list)[i];
      if (!c.is_object()) {
        r.error(at, "expected {\"name\", \"values\": {...}, \"targets\": [...]}, got " + json_type_name(c));
        continue;
      }
      r.known_keys(c, at, {"name", "values", "targets"});
      Condition condition;
      condition.name = r.string(c, at, "name").value_or("");
      if (!condition.name.empty() && (condition.name.find('.') != std::string::npos || !names.insert(condition.name).second))
        r.error(at + "/name", condition.name.find('.') != std::string::npos
                                  ? "expected a name without '.' (it prefixes measurement names), got '" + condition.name + "'"
                                  : "duplicate condition name '" + condition.name + "'");
      if (const json* values = r.member(c, at, "values", json::value_t::object, true))
        for (const auto& [key, v] : values->items()) {
          if (const auto x = r.number(*values, at + "/values", key)) condition.values[key] = *x;
        }
      if (const json* targets = r.member(c, at, "targets", json::value_t::array, false))
        for (std::size_t k = 0; k < targets->size(); ++k) {
          const std::string t_at = at + "/targets/" + std::to_string(k);
          if (!(*targets)[k].is_object() || (*targets)[k].contains("csv")) {
            r.error(t_at, "expected {\"measurement\", \"value\", \"tolerance\"} or {\"measurement\", \"range\"}, got " +
                              ((*targets)[k].is_object() ? std::string("a csv target (not taken under conditions)")
                                                         : json_type_name((*targets)[k])));
            continue;
          }
          Target t = read_target(r, (*targets)[k], t_at);
          t.measurement = condition.name + "." + t.measurement;
          t.name = condition.name + "." + t.name;
          condition.targets.push_back(s.targets.size());
          s.targets.push_back(t);
        }
      s.conditions.push_back(condition);
    }
  }
  for (const Parameter& p : s.parameters) {
    if (!p.relation || p.relation->of.empty()) continue;
    const std::string at = key_path("/parameters", p.name) + "/relation/of";
    if (s.conditions.empty()) r.error(at, "a relation needs \"conditions\" whose values give '" + p.relation->of + "'");
    std::size_t lacking = 0;
    for (const Condition& c : s.conditions) lacking += c.values.count(p.relation->of) ? 0 : 1;
    if (lacking > 1 && lacking == s.conditions.size()) {
      // A misspelt value: one message, not one per condition.
      std::string known;
      for (const auto& [k, v] : s.conditions.front().values) known += (known.empty() ? "" : ", ") + k;
      r.error(at, "no condition has a value '" + p.relation->of + "'; the first has: " + (known.empty() ? "none" : known));
      continue;
    }
    for (std::size_t i = 0; i < s.conditions.size(); ++i) {
      const Condition& c = s.conditions[i];
      if (c.values.count(p.relation->of)) continue;
      std::string known;
      for (const auto& [k, v] : c.values) known += (known.empty() ? "" : ", ") + k;
      r.error(at, "condition '" + c.name + "' (/conditions/" + std::to_string(i) + ") has no value '" + p.relation->of +
                      "'; it has: " + (known.empty() ? "none" : known));
    }
  }
  // Each test once per condition (only when every test read: a missing one would misname the rest).
  const json* tests = root.contains("tests") && root["tests"].is_array() ? &root["tests"] : nullptr;
  if (s.conditions.empty() || !tests || s.tests.size() != tests->size()) return;
  std::vector<TestSpec> expanded;
  for (const Condition& c : s.conditions)
    for (const TestSpec& t : s.tests) {
      TestSpec copy = t;
      copy.name = t.base.empty() ? c.name : c.name + "." + t.base;
      copy.condition = c.name;
      copy.condition_values = c.values;
      expanded.push_back(std::move(copy));
    }
  s.tests = std::move(expanded);
}

void read_criterion(JsonReader& r, const json& root, Study& s) {
  const json* c = r.member(root, "", "criterion", json::value_t::object, false);
  if (!c) return;
  r.known_keys(*c, "/criterion", {"forces", "signs", "ranges"});
  CriterionSpec spec;
  const json* forces = r.member(*c, "/criterion", "forces", json::value_t::array, true);
  if (forces && forces->size() != 3)
    r.error("/criterion/forces", "expected three measurement names [Rx, Ry, Rz], got " + std::to_string(forces->size()));
  else if (forces)
    for (int k = 0; k < 3; ++k) {
      if ((*forces)[k].is_string())
        spec.forces[k] = (*forces)[k].get<std::string>();
      else
        r.error("/criterion/forces/" + std::to_string(k), "expected a measurement name, got " + json_type_name((*forces)[k]));
    }
  if (const json* signs = r.member(*c, "/criterion", "signs", json::value_t::array, false)) {
    if (signs->size() != 3)
      r.error("/criterion/signs", "expected three numbers, got " + std::to_string(signs->size()));
    else
      for (int k = 0; k < 3; ++k) {
        const json& v = (*signs)[k];
        if (v.is_number() && (v.get<double>() == 1 || v.get<double>() == -1))
          spec.signs[k] = v.get<double>();
        else
          r.error("/criterion/signs/" + std::to_string(k), "expected 1 or -1, got " + json_type_name(v));
      }
  }
  const std::vector<std::string> known(kDraftAngleNames.begin(), kDraftAngleNames.end());
  if (const json* ranges = r.member(*c, "/criterion", "ranges", json::value_t::object, true)) {
    r.known_keys(*ranges, "/criterion/ranges", known);
    if (ranges->empty()) r.error("/criterion/ranges", "expected at least one of: " + join(known));
    for (const std::string& name : known)
      if (ranges->contains(name))
        if (const auto b = band(r, (*ranges)[name], "/criterion/ranges/" + name))
          spec.ranges.push_back({name, b->first, b->second});
  }
  s.criterion = spec;
}

void read_budget(JsonReader& r, const json& root, Study& s) {
  const json* b = r.member(root, "", "budget", json::value_t::object, false);
  if (!b) return;
  r.known_keys(*b, "/budget", {"max_trials", "max_hours", "stop_at"});
  if (b->contains("max_trials")) s.budget.max_trials = integer(r, *b, "/budget", "max_trials", std::nullopt, 1);
  if (b->contains("max_hours")) s.budget.max_hours = r.positive(*b, "/budget", "max_hours");
  if (b->contains("stop_at")) {
    const std::string t = r.string(*b, "/budget", "stop_at").value_or("");
    const bool shape = t.size() == 5 && t[2] == ':' && std::isdigit(static_cast<unsigned char>(t[0])) &&
                       std::isdigit(static_cast<unsigned char>(t[1])) && std::isdigit(static_cast<unsigned char>(t[3])) &&
                       std::isdigit(static_cast<unsigned char>(t[4]));
    const int h = shape ? std::stoi(t.substr(0, 2)) : -1, m = shape ? std::stoi(t.substr(3, 2)) : -1;
    if (h < 0 || h > 23 || m < 0 || m > 59)
      r.error("/budget/stop_at", "expected a local clock time \"HH:MM\" (00:00 to 23:59), got \"" + t + "\"");
    else
      s.budget.stop_at_minute = h * 60 + m;
  }
}

// The known name nearest to a misspelt one, ignoring case, when it is within a tenth of its length
// (at least one edit) of it: "" otherwise.
std::string nearest_name(const std::string& name, const std::set<std::string>& known) {
  auto lower = [](std::string t) {
    for (char& c : t) c = char(std::tolower(static_cast<unsigned char>(c)));
    return t;
  };
  const std::string a = lower(name);
  const size_t limit = std::max<size_t>(1, a.size() / 10);
  std::string best;
  size_t best_distance = limit + 1;
  for (const std::string& k : known) {
    const std::string b = lower(k);
    // Levenshtein distance, one row at a time.
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
      size_t diagonal = row[0];
      row[0] = i;
      for (size_t j = 1; j <= b.size(); ++j) {
        const size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
        diagonal = up;
      }
    }
    if (row[b.size()] < best_distance) {
      best_distance = row[b.size()];
      best = k;
    }
  }
  return best;
}

// Every measurement a target or the criterion names must be one the tests report (the scene table
// declares each scene's names, so a misspelt one is refused here, not left without a value by every trial).
void check_measurements(JsonReader& r, Study& s) {
  // A test that did not read would make every name of it look unknown.
  const std::size_t copies = std::max<std::size_t>(1, s.conditions.size());
  if (!s.json["tests"].is_array() || s.tests.size() != s.json["tests"].size() * copies) return;
  std::set<std::string> known;
  for (const TestSpec& t : s.tests)
    for (const std::string& m : measurement_names(t.scene)) known.insert(t.name.empty() ? m : t.name + "." + m);
  auto check = [&](const std::string& m, const std::string& at) {
    if (m.empty() || known.count(m)) return;
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    const std::string near = nearest_name(m, known);
    r.error(at, "unknown measurement '" + m + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                    "; known: " + list);
  };
  for (const Target& t : s.targets) check(t.measurement, t.json_path);
  if (s.criterion)
    for (int k = 0; k < 3; ++k) check(s.criterion->forces[k], "/criterion/forces/" + std::to_string(k));
}

// Parameter pointers must land in every scene, and every scene must read cleanly with every
// combination and with the parameters at both ends of their ranges: what the campaign will run.
void check_scenes(JsonReader& r, const Study& s) {
  bool pointers_ok = true;
  std::vector<std::string> names;
  for (const TestSpec& t : s.tests)
    if (std::find(names.begin(), names.end(), t.base) == names.end()) names.push_back(t.base);
  for (const Parameter& p : s.parameters)
    for (std::size_t i = 0; i < p.tests.size(); ++i)
      if (std::find(names.begin(), names.end(), p.tests[i]) == names.end()) {
        pointers_ok = false;
        r.error(key_path("/parameters", p.name) + "/test" + list_index(p.tests.size(), i),
                "unknown test '" + p.tests[i] + "'; known: " + join(names));
      }
  for (const Parameter& p : s.parameters)
    for (std::size_t i = 0; i < p.paths.size(); ++i)
      for (const TestSpec& t : s.tests) {
        if (!p.patches(t.base)) continue;
        const std::string problem = pointer_problem(t.scene, p.paths[i]);
        if (problem.empty()) continue;
        pointers_ok = false;
        const std::string at =
            key_path("/parameters", p.name) + "/path" + list_index(p.paths.size(), i);
        r.error(at, problem + (s.tests.size() > 1 || t.file != s.file ? " (" + t.file + ")" : ""));
      }
  if (!pointers_ok || !r.ok() || s.combinations.empty()) return;
  std::map<std::string, double> low, high;
  for (const Parameter& p : s.parameters) {
    if (p.relation) continue;  // from its coefficients'
    low[p.name] = p.value ? *p.value : p.range.low;
    high[p.name] = p.value ? *p.value : p.range.high;
  }
  std::set<std::string> reported;
  auto try_scene = [&](const TestSpec& t, const ModelCombination& c, const std::map<std::string, double>& v) {
    try {
      check_scene(patched_scene(t, c, s.parameters, v, 0), t.file);
    } catch (const InputError& e) {
      std::istringstream lines(e.what());
      for (std::string line; std::getline(lines, line);)
        if (reported.insert(line).second) r.error("/tests", "the scene does not read: " + line);
    }
  };
  for (const TestSpec& t : s.tests) {
    for (const ModelCombination& c : s.combinations) try_scene(t, c, low);
    try_scene(t, s.combinations.front(), high);
  }
}

// A fidelity study needs a design (an optimiser's path would mix levels), targets or a criterion
// to rank a screen by, and patches whose tests exist.
void check_fidelity(JsonReader& r, const json& root, const Study& s) {
  if (!s.fidelity) return;
  if (root.contains("optimizer"))
    r.error("/fidelity", "fidelity levels need a \"design\" (or no ranges); an optimizer's path would mix levels");
  const bool scored = (root.contains("targets") && root["targets"].is_array() && !root["targets"].empty()) ||
                      root.contains("criterion");
  if (s.fidelity->mode == FidelityMode::screen && !scored)
    r.error("/fidelity/screen", "a screen promotes the best points, so the study needs \"targets\" or a \"criterion\" "
                                "to rank them by, got neither");
  std::vector<std::string> names;
  for (const TestSpec& t : s.tests)
    if (std::find(names.begin(), names.end(), t.base) == names.end()) names.push_back(t.base);
  for (std::size_t k = 0; k < s.fidelity->levels.size(); ++k)
    for (std::size_t i = 0; i < s.fidelity->levels[k].patches.size(); ++i) {
      const LevelPatch& patch = s.fidelity->levels[k].patches[i];
      if (!patch.test.empty() && std::find(names.begin(), names.end(), patch.test) == names.end())
        r.error("/fidelity/levels/" + std::to_string(k) + "/patches/" + std::to_string(i) + "/test",
                "unknown test '" + patch.test + "'; known: " + join(names));
    }
}

// Every level's patches must apply to every scene they are meant for (after the parameters are
// written in, as a trial applies them), and the patched scene must still read.
void check_level_scenes(JsonReader& r, const Study& s) {
  if (!s.fidelity || s.combinations.empty()) return;
  std::map<std::string, double> low;
  for (const Parameter& p : s.parameters)
    if (!p.relation) low[p.name] = p.value ? *p.value : p.range.low;
  std::set<std::string> reported;
  for (std::size_t k = 0; k < s.fidelity->levels.size(); ++k) {
    const FidelityLevel& level = s.fidelity->levels[k];
    const std::string at = "/fidelity/levels/" + std::to_string(k);
    bool applies = true;
    for (const TestSpec& t : s.tests) {
      const json scene = patched_scene(t, s.combinations.front(), s.parameters, low, 0);
      for (std::size_t i = 0; i < level.patches.size(); ++i) {
        const LevelPatch& patch = level.patches[i];
        if (!patch.test.empty() && patch.test != t.base) continue;
        for (std::size_t j = 0; j < patch.paths.size(); ++j) {
          const std::string problem = level_patch_problem(scene, patch, patch.paths[j]);
          if (problem.empty()) continue;
          applies = false;
          r.error(at + "/patches/" + std::to_string(i) + "/path" + list_index(patch.paths.size(), j),
                  problem + (s.tests.size() > 1 || t.file != s.file ? " (" + t.file + ")" : ""));
        }
      }
      if (!applies) continue;
      try {
        check_scene(apply_level(scene, level, t.base), t.file);
      } catch (const InputError& e) {
        std::istringstream lines(e.what());
        for (std::string line; std::getline(lines, line);)
          if (reported.insert(line).second) r.error(at, "the scene at this level does not read: " + line);
      } catch (const std::invalid_argument& e) {
        r.error(at, e.what());
      }
    }
  }
}

}  // namespace

Study read_study(const json& root, const std::string& file) {
  JsonReader r(file);
  Study s;
  s.file = file;
  s.json = root;
  if (!root.is_object()) {
    r.error("", "expected a study object, got " + json_type_name(root));
    r.throw_if_errors();
  }
  r.known_keys(root, "", {"name", "description", "tests", "models", "parameters", "design", "optimizer", "replicates",
                          "common_random_numbers", "targets", "objective", "criterion", "ranking", "budget", "jobs", "fidelity",
                          "conditions"});
  s.name = r.string(root, "", "name", fs::path(file).stem().string()).value_or("study");
  if (root.contains("description")) r.string(root, "", "description");
  read_tests(r, root, file, s);
  read_models(r, root, s);
  read_parameters(r, root, s);
  read_design(r, root, s);
  read_optimizer(r, root, s);
  if (!s.range_parameters().empty() && !s.design && !s.optimizer && r.ok())
    r.error("/design", "missing; parameters with ranges need a \"design\" or an \"optimizer\"");
  s.replicates = int(integer(r, root, "", "replicates", 1, 1).value_or(1));
  s.common_random_numbers = r.boolean(root, "", "common_random_numbers", s.optimizer.has_value());
  read_targets(r, root, s);
  read_conditions(r, root, s);
  check_target_names(r, s);
  read_objective(r, root);
  read_criterion(r, root, s);
  if (const json* rank = r.member(root, "", "ranking", json::value_t::object, false)) {
    r.known_keys(*rank, "/ranking", {"top"});
    s.ranking_top = int(integer(r, *rank, "/ranking", "top", 10, 1).value_or(10));
  }
  read_budget(r, root, s);
  s.fidelity = read_fidelity(r, root);
  check_fidelity(r, root, s);
  s.jobs = int(integer(r, root, "", "jobs", 0, 1).value_or(0));
  check_measurements(r, s);
  if (s.design && r.ok()) {
    try {
      design_values(s);
    } catch (const std::invalid_argument& e) {
      r.error("/design", std::string("cannot build this design for ") + std::to_string(s.range_parameters().size()) +
                             " range parameters: " + e.what());
    }
  }
  if (r.ok()) check_scenes(r, s);
  if (r.ok()) check_level_scenes(r, s);
  r.throw_if_errors();

  json tests = json::array();
  for (const TestSpec& t : s.tests) tests.push_back({{"name", t.name}, {"scene", t.scene}});
  // How long and how wide a campaign runs is not part of what it computes: raising the budget or
  // the job count must resume the same campaign, not start another.
  json identity = root;
  for (const char* key : {"budget", "jobs", "ranking", "description", "comment"}) identity.erase(key);
  // An optimiser's path does not depend on how far it may go: a replay with a larger
  // max_evaluations retraces the stored evaluations and continues.
  if (identity.contains("optimizer") && identity["optimizer"].is_object()) identity["optimizer"].erase("max_evaluations");
  s.hash = content_hash({{"study", identity}, {"tests", tests}});
  return s;
}

Study load_study(const std::string& file) { return read_study(JsonReader::parse_file(file), file); }

StoredConditions stored_conditions(const json& study) {
  JsonReader r("the stored study");
  Study s;
  if (study.is_object()) {
    read_parameters(r, study, s);
    read_conditions(r, study, s);
  }
  r.throw_if_errors();
  return {s.conditions, s.targets, s.parameters};
}

}  // namespace demcal::calibration
