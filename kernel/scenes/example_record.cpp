#include "kernel/scenes/example_record.hpp"

#include <cmath>
#include <cstdio>

namespace demcal {

using nlohmann::json;

namespace {

constexpr const char* kSentenceStart = "Measured by `demcal simulate`";

std::string number_text(const json& v) {
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  if (!v.is_number()) return v.dump();
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v.get<double>());
  return buf;
}

json value_at(const json& result, const std::string& path) {
  const json::json_pointer at(path);
  return result.contains(at) ? result[at] : json(nullptr);
}

}  // namespace

json example_run_input(const json& scene) {
  json run = scene;
  run["threads"] = 1;
  run.erase("output");
  if (scene.value("test", "") != "custom" && scene.value("test", "") != "lining") run["cache"] = false;
  return run;
}

json example_rounded(const json& value) {
  if (!value.is_number_float()) return value;
  const double x = value.get<double>();
  if (x == std::floor(x) && std::abs(x) < 1e15) return json(std::int64_t(x));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return json(std::stod(buf));
}

std::string example_sentence(const json& record) {
  std::string s = std::string(kSentenceStart) + " (1 thread, no cache):";
  const json values = record.value("values", json::array());
  for (size_t k = 0; k < values.size(); ++k) {
    const json& v = values[k];
    s += (k == 0 ? " " : ", ") + v.value("label", std::string()) + " " + number_text(v.value("value", json()));
    const std::string unit = v.value("unit", std::string());
    if (!unit.empty()) s += " " + unit;
  }
  return s + ".";
}

std::vector<std::string> example_stale(const json& scene, const json& result) {
  std::vector<std::string> stale;
  const json record = scene.value("_measured", json::object());
  for (const json& v : record.value("values", json::array())) {
    const std::string path = v.value("path", std::string());
    const json now = example_rounded(value_at(result, path));
    const json stated = v.value("value", json());
    if (now != stated)
      stale.push_back(v.value("label", path) + " (" + path + "): the comment says " + number_text(stated) +
                      ", a run gives " + number_text(now));
  }
  const std::string comment = scene.value("comment", std::string());
  const std::string sentence = example_sentence(record);
  if (comment.size() < sentence.size() || comment.compare(comment.size() - sentence.size(), sentence.size(), sentence) != 0)
    stale.push_back("the comment does not end with the sentence its _measured block gives: \"" + sentence + "\"");
  return stale;
}

json example_regenerated(const json& scene, const json& result) {
  json out = scene;
  json& values = out["_measured"]["values"];
  for (json& v : values) v["value"] = example_rounded(value_at(result, v.value("path", std::string())));
  std::string comment = scene.value("comment", std::string());
  const size_t at = comment.find(kSentenceStart);
  if (at != std::string::npos) comment.erase(at);
  while (!comment.empty() && comment.back() == ' ') comment.pop_back();
  out["comment"] = (comment.empty() ? "" : comment + " ") + example_sentence(out["_measured"]);
  return out;
}

}  // namespace demcal
