#include "kernel/scenes/scene_table.hpp"

#include "kernel/common/input_error.hpp"
#include "kernel/scenes/coarse_graining_scene.hpp"
#include "kernel/json/json_reader.hpp"
#include "kernel/scenes/angle_of_repose.hpp"
#include "kernel/scenes/confined_compression.hpp"
#include "kernel/scenes/custom_measurements.hpp"
#include "kernel/scenes/custom_scene.hpp"
#include "kernel/scenes/direct_shear.hpp"
#include "kernel/scenes/draft_force.hpp"
#include "kernel/scenes/lining.hpp"
#include "kernel/scenes/penetration.hpp"

namespace demcal {

using nlohmann::json;

namespace {

void flatten(const json& j, const std::string& prefix, std::map<std::string, double>& out) {
  if (j.is_number()) out[prefix] = j.get<double>();
  if (j.is_object())
    for (const auto& [key, v] : j.items()) flatten(v, prefix.empty() ? key : prefix + "." + key, out);
}

}  // namespace

const std::vector<SceneEntry>& scene_table() {
  static const std::vector<SceneEntry> table{
      {"custom", [](const json& s, const std::string& f) { read_custom_scene(s, f); },
       [](const json& s, const std::string& f) { return run_custom_scene(read_custom_scene(s, f)); },
       [](const json& s) { return custom_measurement_names(custom_wall_names(s)); }, custom_measurements},
      {"angle_of_repose", [](const json& s, const std::string& f) { read_angle_of_repose(s, f); },
       [](const json& s, const std::string& f) { return run_angle_of_repose(read_angle_of_repose(s, f)); },
       [](const json&) { return angle_of_repose_measurement_names(); }, reported_measurements},
      {"penetration", [](const json& s, const std::string& f) { read_penetration(s, f); },
       [](const json& s, const std::string& f) { return run_penetration(read_penetration(s, f)); },
       [](const json&) { return penetration_measurement_names(); }, reported_measurements},
      {"draft_force", [](const json& s, const std::string& f) { read_draft_force(s, f); },
       [](const json& s, const std::string& f) { return run_draft_force(read_draft_force(s, f)); },
       draft_force_measurement_names, reported_measurements},
      {"lining", [](const json& s, const std::string& f) { read_lining(s, f); },
       [](const json& s, const std::string& f) { return run_lining(read_lining(s, f)); },
       [](const json&) { return lining_measurement_names(); }, reported_measurements},
      {"direct_shear", [](const json& s, const std::string& f) { read_direct_shear(s, f); },
       [](const json& s, const std::string& f) { return run_direct_shear(read_direct_shear(s, f)); },
       direct_shear_measurement_names, reported_measurements},
      {"confined_compression", [](const json& s, const std::string& f) { read_confined_compression(s, f); },
       [](const json& s, const std::string& f) { return run_confined_compression(read_confined_compression(s, f)); },
       confined_compression_measurement_names, reported_measurements},
  };
  return table;
}

const SceneEntry* find_scene(const std::string& test) {
  for (const SceneEntry& e : scene_table())
    if (e.name == test) return &e;
  return nullptr;
}

std::string scene_names() {
  std::string list;
  for (const SceneEntry& e : scene_table()) list += (list.empty() ? "" : ", ") + e.name;
  return list;
}

void check_entry(const SceneEntry& e, const json& scene, const std::string& file) {
  e.check(apply_coarse_graining(scene, file).scene, file);
}

json run_entry(const SceneEntry& e, const json& scene, const std::string& file) {
  const CoarseGrainedScene cg = apply_coarse_graining(scene, file);
  json result = e.run(cg.scene, file);
  if (!cg.record.is_null()) result["coarse_graining"] = cg.record;
  return result;
}

json run_scene_file(const json& root, const std::string& file) {
  JsonReader r(file);
  if (!root.is_object()) {
    r.error("", "expected a scene object, got " + json_type_name(root));
    r.throw_if_errors();
  }
  const std::string test = r.string(root, "", "test").value_or("");
  r.throw_if_errors();
  if (const SceneEntry* e = find_scene(test)) return run_entry(*e, root, file);
  throw InputError(input_message(file, "/test", "unknown test '" + test + "'; known: " + scene_names()));
}

std::map<std::string, double> reported_measurements(const json& result) {
  std::map<std::string, double> m;
  if (const auto own = result.find("measurements"); own != result.end()) flatten(*own, "", m);
  return m;
}

std::map<std::string, double> scene_measurements(const json& result) {
  const SceneEntry* e = find_scene(result.value("test", std::string("custom")));
  return e ? e->measurements(result) : reported_measurements(result);
}

}  // namespace demcal
