#include "calibration/study/scene_runner.hpp"

#include "kernel/common/input_error.hpp"
#include "kernel/scenes/scene_table.hpp"

namespace demcal::calibration {

namespace {

const SceneEntry& entry_of(const nlohmann::json& scene, const std::string& file) {
  const auto t = scene.find("test");
  if (!scene.is_object() || t == scene.end() || !t->is_string())
    throw InputError(input_message(file, "/test", "missing; expected a string naming the test"));
  const std::string test = t->get<std::string>();
  const SceneEntry* e = find_scene(test);
  if (!e) throw InputError(input_message(file, "/test", "unknown test '" + test + "'; known: " + scene_names()));
  return *e;
}

}  // namespace

const std::vector<std::string>& known_tests() {
  static const std::vector<std::string> tests = [] {
    std::vector<std::string> names;
    for (const SceneEntry& e : scene_table()) names.push_back(e.name);
    return names;
  }();
  return tests;
}

bool is_known_test(const std::string& test) { return find_scene(test) != nullptr; }

void check_scene(const nlohmann::json& scene, const std::string& file) { check_entry(entry_of(scene, file), scene, file); }

nlohmann::json run_scene(const nlohmann::json& scene, const std::string& file) {
  return run_entry(entry_of(scene, file), scene, file);
}

std::vector<std::string> measurement_names(const nlohmann::json& scene) {
  const auto t = scene.find("test");
  if (!scene.is_object() || t == scene.end() || !t->is_string()) return {};
  const SceneEntry* e = find_scene(t->get<std::string>());
  return e ? e->measurement_names(scene) : std::vector<std::string>{};
}

}  // namespace demcal::calibration
