#pragma once
// Calibration's view of the scene table (kernel/scenes/scene_table.hpp): a scene object dispatched on
// its "test" key, with the messages a study reports when that key is missing or unknown.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace demcal::calibration {

// The scene table's names, in its order.
const std::vector<std::string>& known_tests();
bool is_known_test(const std::string& test);

// Parses and checks the scene as running it would, without running it; throws InputError.
void check_scene(const nlohmann::json& scene, const std::string& file);

// Runs the scene and returns its result JSON (status, measurements, cost, ...). `file` is the
// scene's own file, against which relative paths inside it resolve. Throws InputError for bad input.
nlohmann::json run_scene(const nlohmann::json& scene, const std::string& file);

// The names scene_measurements(run_scene(scene)) holds for a complete run, known before it runs;
// empty for a scene without a known "test".
std::vector<std::string> measurement_names(const nlohmann::json& scene);

}  // namespace demcal::calibration
