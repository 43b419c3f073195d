#include "calibration/campaign/trial_wire.hpp"

#include <cmath>
#include <limits>

#include "kernel/common/input_error.hpp"

namespace demcal::calibration {

using nlohmann::json;

namespace {

json number(double v) {
  if (std::isfinite(v)) return v;
  return std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf";
}

double number_of(const json& j, const std::string& where) {
  if (j.is_number()) return j.get<double>();
  if (j == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (j == "inf") return std::numeric_limits<double>::infinity();
  if (j == "-inf") return -std::numeric_limits<double>::infinity();
  throw InputError(where + ": expected a number or \"nan\", \"inf\", \"-inf\", got " + j.dump());
}

const json& member(const json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw InputError(where + ": missing \"" + key + "\"");
  return j[key];
}

}  // namespace

json request_to_json(const TrialRequest& r) {
  json tests = json::array();
  for (const TrialTest& t : r.tests) {
    json e = {{"name", t.name}, {"file", t.file}, {"scene", t.scene}};
    if (!t.error.empty()) e["error"] = t.error;
    tests.push_back(std::move(e));
  }
  return {{"threads", r.threads}, {"tests", std::move(tests)}};
}

TrialRequest request_from_json(const json& j) {
  TrialRequest r;
  try {
    r.threads = member(j, "threads", "trial request").get<int>();
    for (const json& t : member(j, "tests", "trial request"))
      r.tests.push_back({member(t, "name", "trial request test").get<std::string>(),
                         member(t, "file", "trial request test").get<std::string>(), member(t, "scene", "trial request test"),
                         t.value("error", std::string())});
  } catch (const json::exception& e) {
    throw InputError(std::string("trial request: ") + e.what());
  }
  if (r.threads < 1) throw InputError("trial request: /threads: must be >= 1, got " + std::to_string(r.threads));
  return r;
}

json outcome_to_json(const TrialOutcome& o) {
  json measurements = json::object();
  for (const auto& [name, v] : o.measurements) measurements[name] = number(v);
  json series = json::array();
  for (const db::SeriesRecord& s : o.series) series.push_back({{"name", s.name}, {"json", s.json}});
  json j = {{"status", std::string(db::to_string(o.status))},
            {"reason", o.reason},
            {"wall_seconds", o.wall_seconds},
            {"particles", o.particles},
            {"steps", o.steps},
            {"particle_steps", o.particle_steps},
            {"cpu_seconds", o.cpu_seconds ? json(*o.cpu_seconds) : json(nullptr)},
            {"measurements", std::move(measurements)},
            {"series", std::move(series)}};
  return j;
}

TrialOutcome outcome_from_json(const json& j) {
  TrialOutcome o;
  try {
    o.status = db::parse_trial_status(member(j, "status", "trial outcome").get<std::string>());
    o.reason = member(j, "reason", "trial outcome").get<std::string>();
    o.wall_seconds = member(j, "wall_seconds", "trial outcome").get<double>();
    o.particles = member(j, "particles", "trial outcome").get<std::int64_t>();
    o.steps = member(j, "steps", "trial outcome").get<std::int64_t>();
    o.particle_steps = member(j, "particle_steps", "trial outcome").get<std::int64_t>();
    if (const json& cpu = member(j, "cpu_seconds", "trial outcome"); !cpu.is_null()) o.cpu_seconds = cpu.get<double>();
    for (const auto& [name, v] : member(j, "measurements", "trial outcome").items())
      o.measurements[name] = number_of(v, "trial outcome: /measurements/" + name);
    for (const json& s : member(j, "series", "trial outcome"))
      o.series.push_back({member(s, "name", "trial outcome series").get<std::string>(), member(s, "json", "trial outcome series")});
  } catch (const json::exception& e) {
    throw InputError(std::string("trial outcome: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("trial outcome: /status: ") + e.what());
  }
  return o;
}

}  // namespace demcal::calibration
