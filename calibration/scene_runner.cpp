#include "calibration/scene_runner.hpp"

#include <algorithm>

#include "calibration/measurements.hpp"
#include "kernel/common/input_error.hpp"
#include "kernel/scenes/angle_of_repose.hpp"
#include "kernel/scenes/custom_scene.hpp"
#include "kernel/scenes/draft_force.hpp"
#include "kernel/scenes/lining.hpp"
#include "kernel/scenes/penetration.hpp"
#include "kernel/scenes/scene_dispatch.hpp"

namespace demcal::calibration {

namespace {

std::string test_of(const nlohmann::json& scene, const std::string& file) {
  const auto t = scene.find("test");
  if (!scene.is_object() || t == scene.end() || !t->is_string())
    throw InputError(input_message(file, "/test", "missing; expected a string naming the test"));
  const std::string test = t->get<std::string>();
  if (!is_known_test(test)) {
    std::string list;
    for (const auto& k : known_tests()) list += (list.empty() ? "" : ", ") + k;
    throw InputError(input_message(file, "/test", "unknown test '" + test + "'; known: " + list));
  }
  return test;
}

}  // namespace

const std::vector<std::string>& known_tests() {
  static const std::vector<std::string> tests{"custom", "angle_of_repose", "penetration", "draft_force", "lining"};
  return tests;
}

bool is_known_test(const std::string& test) {
  const auto& k = known_tests();
  return std::find(k.begin(), k.end(), test) != k.end();
}

void check_scene(const nlohmann::json& scene, const std::string& file) {
  const std::string test = test_of(scene, file);
  if (test == "custom") read_custom_scene(scene, file);
  if (test == "angle_of_repose") read_angle_of_repose(scene, file);
  if (test == "penetration") read_penetration(scene, file);
  if (test == "draft_force") read_draft_force(scene, file);
  if (test == "lining") read_lining(scene, file);
}

nlohmann::json run_scene(const nlohmann::json& scene, const std::string& file) {
  test_of(scene, file);
  return run_scene_file(scene, file);
}

std::optional<std::vector<std::string>> measurement_names(const nlohmann::json& scene) {
  if (scene.value("test", std::string()) != "custom") return std::nullopt;
  std::vector<std::string> walls;
  if (const auto w = scene.find("walls"); w != scene.end() && w->is_array())
    for (std::size_t k = 0; k < w->size(); ++k) {
      // Unnamed walls are called wall<k>, as the custom scene names them.
      const auto& wall = (*w)[k];
      if (wall.is_object() && wall.contains("name") && wall["name"].is_string())
        walls.push_back(wall["name"].get<std::string>());
      else
        walls.push_back("wall" + std::to_string(k));
    }
  return custom_measurement_names(walls);
}

}  // namespace demcal::calibration
