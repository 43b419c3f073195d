#include "calibration/study/stages.hpp"

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include "calibration/study/content_hash.hpp"
#include "kernel/common/input_error.hpp"
#include "kernel/json/json_reader.hpp"

namespace demcal::calibration {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// Keys of a stage that are about the chain, not a study key.
const std::vector<std::string> kStageKeys{"name", "from", "fix", "start"};

// read_study's messages name paths in the merged stage study; those under a key the stage itself
// gives are the stage's ("/stages/1/targets/0"), the others the top level's defaults.
std::string stage_message(const std::string& message, const std::string& file, const json& stage, std::size_t k) {
  std::istringstream in(message);
  std::string line, out;
  const std::string head = (file.empty() ? std::string("<input>") : file) + ": /";
  while (std::getline(in, line)) {
    if (line.starts_with(head)) {
      const std::string rest = line.substr(head.size());
      const std::string key = rest.substr(0, rest.find_first_of("/:"));
      if (stage.contains(key)) line = head + "stages/" + std::to_string(k) + "/" + rest;
    }
    out += (out.empty() ? "" : "\n") + line;
  }
  return out;
}

std::vector<std::string> name_list(JsonReader& r, const json& stage, const std::string& at, const std::string& key) {
  std::vector<std::string> out;
  if (!stage.contains(key)) return out;
  const json& list = stage[key];
  if (!list.is_array()) {
    r.error(at + "/" + key, "expected a list of parameter names, got " + json_type_name(list));
    return out;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (list[i].is_string())
      out.push_back(list[i].get<std::string>());
    else
      r.error(at + "/" + key + "/" + std::to_string(i), "expected a parameter name, got " + json_type_name(list[i]));
  }
  return out;
}

const Parameter* find_parameter(const Study& s, const std::string& name) {
  for (const Parameter& p : s.parameters)
    if (p.name == name) return &p;
  return nullptr;
}

// The stage's study JSON: the defaults, the stage's own keys over them, `fix` parameters held at
// `values` and, for `start`, the optimiser's start at them.
json stage_json(const StagedStudy& staged, const json& defaults, const StageSpec& spec, const json& stage,
                const std::map<std::string, double>& values, const ModelCombination* combo) {
  json out = defaults;
  for (const auto& [key, v] : stage.items())
    if (std::find(kStageKeys.begin(), kStageKeys.end(), key) == kStageKeys.end()) out[key] = v;
  out["name"] = staged.name + "/" + spec.name;
  if (combo) out["models"] = json::array({combo->to_json()});
  for (const std::string& name : spec.fix) {
    const auto v = values.find(name);
    if (v == values.end() || !out.contains("parameters") || !out["parameters"].contains(name)) continue;
    json& p = out["parameters"][name];
    if (!p.is_object()) continue;  // the stage's study reader names what is wrong with it
    for (const char* key : {"low", "high", "scale"}) p.erase(key);
    p["value"] = v->second;
  }
  if (!spec.start.empty() && out.contains("optimizer") && out["optimizer"].is_object()) {
    json start = json::object();
    for (const std::string& name : spec.start)
      if (const auto v = values.find(name); v != values.end()) start[name] = v->second;
    out["optimizer"]["start"] = start;
  }
  return out;
}

json defaults_of(const json& root) {
  json d = root;
  for (const char* key : {"stages", "name", "comment", "description"}) d.erase(key);
  return d;
}

// A value each inherited parameter may take, to check a later stage before the earlier one has run:
// the fixed value, or the low end of the range, in the stage it comes from.
std::map<std::string, double> stand_in_values(const Study& from) {
  std::map<std::string, double> out;
  for (const Parameter& p : from.parameters) out[p.name] = p.value ? *p.value : p.range.low;
  return out;
}


// "from": one earlier stage's name, or a list of them; each with the JSON path of its mistakes.
std::vector<std::pair<std::string, std::string>> from_names(JsonReader& r, const json& stage, const std::string& at) {
  std::vector<std::pair<std::string, std::string>> out;
  const json& from = stage["from"];
  if (from.is_string()) {
    out.push_back({from.get<std::string>(), at + "/from"});
  } else if (from.is_array() && !from.empty()) {
    for (std::size_t i = 0; i < from.size(); ++i) {
      const std::string where = at + "/from/" + std::to_string(i);
      if (from[i].is_string())
        out.push_back({from[i].get<std::string>(), where});
      else
        r.error(where, "expected the name of an earlier stage, got " + json_type_name(from[i]));
    }
  } else {
    r.error(at + "/from", "expected the name of an earlier stage or a non-empty list of them, got " +
                              (from.is_array() ? std::string("[]") : json_type_name(from)));
  }
  return out;
}

// The hash keeps a single "from" as the number it always was, so that stores made before lists
// were allowed still belong to their study.
json from_identity(const std::vector<int>& from) {
  if (from.empty()) return -1;
  if (from.size() == 1) return from.front();
  return from;
}

}  // namespace

bool is_staged_study(const json& root) { return root.is_object() && root.contains("stages"); }

StagedStudy read_staged_study(const json& root, const std::string& file) {
  StagedStudy st;
  st.file = file;
  st.json = root;
  JsonReader r(file);
  if (!root.is_object()) {
    r.error("", "expected a study object, got " + json_type_name(root));
    r.throw_if_errors();
  }
  st.name = r.string(root, "", "name", fs::path(file).stem().string()).value_or("study");
  const json* list = r.member(root, "", "stages", json::value_t::array, true);
  if (list && list->empty()) r.error("/stages", "expected a non-empty list of stages, got []");
  r.throw_if_errors();
  if (const json* rank = r.member(root, "", "ranking", json::value_t::object, false))
    if (rank->contains("top") && (*rank)["top"].is_number_integer()) st.ranking_top = (*rank)["top"].get<int>();
  const json defaults = defaults_of(root);
  std::vector<std::string> errors;
  std::set<std::string> names;
  for (std::size_t k = 0; k < list->size(); ++k) {
    const json& stage = (*list)[k];
    const std::string at = "/stages/" + std::to_string(k);
    JsonReader sr(file);
    auto collect = [&] {
      try {
        sr.throw_if_errors();
      } catch (const InputError& e) {
        errors.push_back(e.what());
      }
    };
    if (!stage.is_object()) {
      sr.error(at, "expected a stage object {\"name\", ...study keys, \"from\", \"fix\", \"start\"}, got " +
                       json_type_name(stage));
      collect();
      st.stages.emplace_back();
      continue;
    }
    StageSpec spec;
    spec.name = sr.string(stage, at, "name").value_or("");
    if (!spec.name.empty() && !names.insert(spec.name).second)
      sr.error(at + "/name", "expected a name no other stage has, got '" + spec.name + "' again");
    if (spec.name.find('/') != std::string::npos) sr.error(at + "/name", "expected a name without '/', got '" + spec.name + "'");
    spec.fix = name_list(sr, stage, at, "fix");
    spec.start = name_list(sr, stage, at, "start");
    std::vector<const StageSpec*> from;
    if (stage.contains("from")) {
      for (const auto& [name, where] : from_names(sr, stage, at)) {
        std::string earlier;
        const StageSpec* found = nullptr;
        for (std::size_t j = 0; j < k; ++j) {
          earlier += (earlier.empty() ? "" : ", ") + st.stages[j].name;
          if (st.stages[j].name == name) found = &st.stages[j];
        }
        if (found && std::find(from.begin(), from.end(), found) != from.end()) {
          sr.error(where, "expected each earlier stage once, got '" + name + "' again");
        } else if (found) {
          from.push_back(found);
          spec.from.push_back(int(found - st.stages.data()));
        }
        else
          sr.error(where, "expected the name of an earlier stage (" +
                              (earlier.empty() ? std::string("none before this one") : earlier) + "), got '" + name + "'");
      }
      if (!from.empty() && spec.fix.empty() && spec.start.empty())
        sr.error(at, "a stage with \"from\" takes values from it: expected \"fix\" and/or \"start\" (lists of parameter names)");
    } else if (!spec.fix.empty() || !spec.start.empty()) {
      sr.error(at + (spec.fix.empty() ? "/start" : "/fix"), "expected \"from\": the earlier stage whose best point it takes");
    }
    if (!sr.ok() || (stage.contains("from") && from.empty())) {
      collect();
      st.stages.push_back(spec);
      continue;
    }
    std::map<std::string, double> stand_in;
    for (const StageSpec* f : from) stand_in.merge(stand_in_values(f->checked));
    spec.json = stage_json(st, defaults, spec, stage, stand_in, nullptr);
    try {
      spec.checked = read_study(spec.json, file);
    } catch (const InputError& e) {
      errors.push_back(stage_message(e.what(), file, stage, k));
      st.stages.push_back(spec);
      continue;
    }
    // A source stage that did not read has said so: checks against its (empty) study would only
    // repeat that as a list of missing combinations and parameters.
    const bool sources_read = std::all_of(from.begin(), from.end(), [](const StageSpec* f) { return !f->checked.hash.empty(); });
    if (!from.empty() && sources_read) {
      const std::string from_text = from_stages_text(st, spec);
      for (std::size_t i = 0; i < spec.fix.size() + spec.start.size(); ++i) {
        const bool fixed = i < spec.fix.size();
        const std::string& name = fixed ? spec.fix[i] : spec.start[i - spec.fix.size()];
        const std::string where = at + (fixed ? "/fix/" + std::to_string(i) : "/start/" + std::to_string(i - spec.fix.size()));
        if (std::none_of(from.begin(), from.end(), [&](const StageSpec* f) { return find_parameter(f->checked, name); }))
          sr.error(where, "expected a parameter of " + from_text + ", got '" + name + "'");
        const Parameter* own = find_parameter(spec.checked, name);
        if (!own)
          sr.error(where, "expected a parameter this stage declares (its \"path\" under \"parameters\"), got '" + name + "'");
        else if (!fixed && own->value)
          sr.error(where, "expected a parameter with a range (low, high) here, for the optimiser to start from; '" + name +
                              "' has a fixed value");
        if (!fixed && !spec.checked.optimizer)
          sr.error(where, "\"start\" sets where an optimiser starts: this stage has no \"optimizer\" (hold it with \"fix\")");
      }
      for (const ModelCombination& c : spec.checked.combinations) {
        const bool held = std::any_of(from.begin(), from.end(), [&](const StageSpec* f) {
          const auto& earlier = f->checked.combinations;
          return std::any_of(earlier.begin(), earlier.end(), [&](const ModelCombination& e) { return e == c; });
        });
        if (!held)
          sr.error(stage.contains("models") ? at + "/models" : "/models",
                   "combination " + c.text() + " is not one of " + from_text +
                       ": a stage takes the best point of the same combination from its \"from\" stage");
      }
    }
    collect();
    st.stages.push_back(spec);
  }
  if (!errors.empty()) {
    std::string all;
    for (const std::string& e : errors) all += (all.empty() ? "" : "\n") + e;
    throw InputError(all);
  }
  json identity = json::array();
  for (const StageSpec& s : st.stages)
    identity.push_back({{"name", s.name}, {"from", from_identity(s.from)}, {"fix", s.fix}, {"start", s.start}, {"study", s.checked.hash}});
  st.hash = content_hash({{"staged", st.name}, {"stages", identity}});
  for (StageSpec& s : st.stages) {
    s.checked.staged_name = st.name;
    s.checked.staged_hash = st.hash;
  }
  return st;
}

std::string from_stages_text(const StagedStudy& staged, const StageSpec& spec) {
  std::string out = spec.from.size() == 1 ? "stage " : "stages ";
  for (std::size_t i = 0; i < spec.from.size(); ++i)
    out += (i ? ", '" : "'") + staged.stages.at(std::size_t(spec.from[i])).name + "'";
  return out;
}

StagedStudy load_staged_study(const std::string& file) { return read_staged_study(JsonReader::parse_file(file), file); }

Study stage_study(const StagedStudy& staged, std::size_t k, const ModelCombination& combo, const InheritedPoint& inherited) {
  const StageSpec& spec = staged.stages.at(k);
  if (spec.from.empty()) return spec.checked;
  const json& stage = staged.json["stages"][k];
  Study s = read_study(stage_json(staged, defaults_of(staged.json), spec, stage, inherited.values, &combo), staged.file);
  s.staged_name = staged.name;
  s.staged_hash = staged.hash;
  return s;
}

}  // namespace demcal::calibration
