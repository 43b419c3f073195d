#include "calibration/study/scene_patch.hpp"

#include <algorithm>
#include <vector>

#include "kernel/json/json_reader.hpp"

namespace demcal::calibration {

using nlohmann::json;

std::string pointer_problem(const json& scene, const std::string& pointer) {
  json::json_pointer p;
  try {
    p = json::json_pointer(pointer);
  } catch (const json::exception&) {
    return "expected a JSON pointer such as \"/interactions/0/friction\", got \"" + pointer + "\"";
  }
  if (p.empty()) return "expected a JSON pointer to a value inside the scene, got \"\"";
  // Walk down token by token so the message names the first step that does not exist. The last
  // token may add a key to an object (a parameter the scene leaves at its default).
  std::vector<std::string> tokens;
  for (json::json_pointer q = p; !q.empty(); q = q.parent_pointer()) tokens.insert(tokens.begin(), q.back());
  const json* at = &scene;
  std::string walked;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string& t = tokens[i];
    const bool last = i + 1 == tokens.size();
    if (at->is_object()) {
      if (at->contains(t)) {
        at = &(*at)[t];
      } else if (!last) {
        return "'" + walked + "/" + t + "' does not exist in the scene";
      }
    } else if (at->is_array()) {
      const bool digits = !t.empty() && t.size() < 10 && t.find_first_not_of("0123456789") == std::string::npos;
      if (!digits || std::stoul(t) >= at->size())
        return "'" + walked + "/" + t + "' is not an element of the " + std::to_string(at->size()) +
               "-element array at '" + walked + "'";
      at = &(*at)[std::stoul(t)];
    } else {
      return "'" + walked + "' is " + json_type_name(*at) + ", not an object or array";
    }
    walked += "/" + t;
  }
  return "";
}

json patched_scene(const TestSpec& test, const ModelCombination& models, const std::vector<Parameter>& parameters,
                   const std::map<std::string, double>& values, int threads, std::int64_t seed) {
  json out = test.scene;
  out["model"] = models.to_json();
  for (const Parameter& p : parameters) {
    if (!p.patches(test.base)) continue;
    double value = 0.0;
    if (p.relation) {
      value = p.value_under(test, values);
    } else {
      const auto v = values.find(p.name);
      if (v == values.end()) continue;
      value = v->second;
    }
    for (const std::string& path : p.paths) out[json::json_pointer(path)] = value;
  }
  // VTK frames and CSV series are for people looking at one run, and parallel trials would
  // overwrite each other's files. The custom scene's contact episodes feed contacts.*.
  if (out.value("test", std::string()) == "custom") {
    bool contacts = true;
    if (out.contains("output") && out["output"].is_object() && out["output"].contains("contacts") &&
        out["output"]["contacts"].is_boolean())
      contacts = out["output"]["contacts"].get<bool>();
    out["output"] = {{"contacts", contacts}};
  } else {
    out.erase("output");
    // Scene seeds are read as JSON numbers up to 9e15; stay well inside exact doubles.
    out["seed"] = seed % 1000000000000000LL;
  }
  // A scene may ask for fewer threads than the worker has (e.g. for bitwise reproducibility).
  if (threads > 0) {
    const bool own = out.contains("threads") && out["threads"].is_number_integer() && out["threads"].get<int>() > 0;
    out["threads"] = own ? std::min(threads, out["threads"].get<int>()) : threads;
  }
  return out;
}

}  // namespace demcal::calibration
