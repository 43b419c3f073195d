#include "calibration/study/fidelity.hpp"

#include <stdexcept>

#include "calibration/study/scene_patch.hpp"
#include "kernel/json/json_reader.hpp"

namespace demcal::calibration {

using nlohmann::json;

namespace {

std::vector<std::string> pointer_list(JsonReader& r, const json& v, const std::string& at) {
  if (v.is_string()) return {v.get<std::string>()};
  std::vector<std::string> out;
  if (!v.is_array() || v.empty()) {
    r.error(at, "expected a JSON pointer or a non-empty array of them, got " +
                    (v.is_array() ? std::string("[]") : json_type_name(v)));
    return out;
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i].is_string())
      out.push_back(v[i].get<std::string>());
    else
      r.error(at + "/" + std::to_string(i), "expected a JSON pointer string, got " + json_type_name(v[i]));
  }
  return out;
}

std::optional<LevelPatch> read_patch(JsonReader& r, const json& p, const std::string& at) {
  if (!p.is_object()) {
    r.error(at, "expected {\"path\": \"/json/pointer\", \"set\": value} or {\"path\", \"multiply\": factor}, got " +
                    json_type_name(p));
    return std::nullopt;
  }
  r.known_keys(p, at, {"path", "set", "multiply", "test"});
  LevelPatch patch;
  if (!p.contains("path")) {
    r.error(at + "/path", "missing; expected a JSON pointer into the scene, e.g. \"/time_step/factor\"");
    return std::nullopt;
  }
  patch.paths = pointer_list(r, p["path"], at + "/path");
  const bool set = p.contains("set"), multiply = p.contains("multiply");
  if (set == multiply) {
    r.error(at, std::string("expected either \"set\" (a value) or \"multiply\" (a factor), got ") +
                    (set ? "both" : "neither"));
    return std::nullopt;
  }
  if (set) patch.set = p["set"];
  if (multiply) {
    const json& f = p["multiply"];
    if (!f.is_number() || !(f.get<double>() > 0)) {
      r.error(at + "/multiply", "expected a factor > 0, got " + (f.is_number() ? f.dump() : json_type_name(f)));
      return std::nullopt;
    }
    patch.multiply = f.get<double>();
  }
  if (p.contains("test")) patch.test = r.string(p, at, "test").value_or("");
  if (patch.paths.empty()) return std::nullopt;
  return patch;
}

}  // namespace

std::optional<FidelitySpec> read_fidelity(JsonReader& r, const json& root) {
  const json* f = r.member(root, "", "fidelity", json::value_t::object, false);
  if (!f) return std::nullopt;
  r.known_keys(*f, "/fidelity", {"mode", "levels", "screen"});
  FidelitySpec spec;
  const std::string mode = r.string(*f, "/fidelity", "mode", std::string("ladder")).value_or("ladder");
  if (mode == "screen")
    spec.mode = FidelityMode::screen;
  else if (mode != "ladder")
    r.error("/fidelity/mode", "expected \"ladder\" (every point at every level) or \"screen\" (all points at a coarse "
                              "level, the best at level 0), got \"" + mode + "\"");

  const json* levels = r.member(*f, "/fidelity", "levels", json::value_t::array, true);
  if (levels && levels->size() < 2)
    r.error("/fidelity/levels", "expected at least two levels (level 0, the reference, and a cheaper one), got " +
                                    std::to_string(levels->size()));
  for (std::size_t k = 0; levels && k < levels->size(); ++k) {
    const std::string at = "/fidelity/levels/" + std::to_string(k);
    const json& l = (*levels)[k];
    if (!l.is_object()) {
      r.error(at, "expected {\"name\": \"...\", \"patches\": [...]}, got " + json_type_name(l));
      continue;
    }
    r.known_keys(l, at, {"name", "patches"});
    FidelityLevel level;
    level.json = l;
    level.name = r.string(l, at, "name").value_or("");
    for (const FidelityLevel& other : spec.levels)
      if (!level.name.empty() && other.name == level.name) r.error(at + "/name", "duplicate level name '" + level.name + "'");
    if (const json* patches = r.member(l, at, "patches", json::value_t::array, false))
      for (std::size_t i = 0; i < patches->size(); ++i)
        if (auto p = read_patch(r, (*patches)[i], at + "/patches/" + std::to_string(i))) level.patches.push_back(*p);
    spec.levels.push_back(std::move(level));
  }

  const json* screen = r.member(*f, "/fidelity", "screen", json::value_t::object, false);
  if (spec.mode == FidelityMode::screen && !screen)
    r.error("/fidelity/screen", "missing; expected {\"level\": \"<coarse level name>\", \"promote\": {\"best\": k}}");
  if (spec.mode == FidelityMode::ladder && screen)
    r.error("/fidelity/screen", "only for \"mode\": \"screen\"; a ladder runs every level");
  if (spec.mode == FidelityMode::screen && screen) {
    r.known_keys(*screen, "/fidelity/screen", {"level", "promote"});
    const std::string name = r.string(*screen, "/fidelity/screen", "level").value_or("");
    std::string names;
    spec.screen_level = -1;
    for (std::size_t k = 0; k < spec.levels.size(); ++k) {
      names += (names.empty() ? "" : ", ") + spec.levels[k].name;
      if (spec.levels[k].name == name) spec.screen_level = int(k);
    }
    if (!name.empty() && spec.screen_level < 0)
      r.error("/fidelity/screen/level", "unknown level '" + name + "'; known: " + names);
    else if (spec.screen_level == 0)
      r.error("/fidelity/screen/level", "expected a level other than level 0 ('" + name +
                                            "', the reference the best points are promoted to)");
    const json* promote = r.member(*screen, "/fidelity/screen", "promote", json::value_t::object, true);
    if (promote) {
      r.known_keys(*promote, "/fidelity/screen/promote", {"best", "passing"});
      if (promote->contains("best")) {
        const json& b = (*promote)["best"];
        if (b.is_number_integer() && b.get<std::int64_t>() >= 1)
          spec.promote_best = b.get<int>();
        else
          r.error("/fidelity/screen/promote/best", "expected an integer >= 1, got " + (b.is_number() ? b.dump() : json_type_name(b)));
      }
      spec.promote_passing = r.boolean(*promote, "/fidelity/screen/promote", "passing", false);
      if (!promote->contains("best") && !spec.promote_passing)
        r.error("/fidelity/screen/promote", "expected \"best\": k and/or \"passing\": true, got neither");
    }
  }
  return spec;
}

std::string level_patch_problem(const json& scene, const LevelPatch& patch, const std::string& pointer) {
  if (std::string problem = pointer_problem(scene, pointer); !problem.empty()) return problem;
  if (!patch.multiply) return "";
  const json::json_pointer p(pointer);
  if (!scene.contains(p)) return "'" + pointer + "' does not exist in the scene; \"multiply\" needs a number there";
  if (!scene.at(p).is_number())
    return "'" + pointer + "' is " + json_type_name(scene.at(p)) + "; \"multiply\" needs a number there";
  return "";
}

json apply_level(const json& scene, const FidelityLevel& level, const std::string& test_name) {
  json out = scene;
  for (const LevelPatch& patch : level.patches) {
    if (!patch.test.empty() && patch.test != test_name) continue;
    for (const std::string& pointer : patch.paths) {
      if (const std::string problem = level_patch_problem(out, patch, pointer); !problem.empty())
        throw std::invalid_argument("fidelity level '" + level.name + "': " + problem);
      const json::json_pointer p(pointer);
      if (patch.set)
        out[p] = *patch.set;
      else
        out[p] = out[p].get<double>() * *patch.multiply;
    }
  }
  return out;
}

}  // namespace demcal::calibration
