#pragma once
// The one place calibration knows which virtual tests exist: it dispatches a scene object on its
// "test" key (custom, angle_of_repose, penetration; the draft-force scene joins here).
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace demcal::calibration {

const std::vector<std::string>& known_tests();
bool is_known_test(const std::string& test);

// Parses and checks the scene as running it would, without running it; throws InputError.
void check_scene(const nlohmann::json& scene, const std::string& file);

// Runs the scene and returns its result JSON (status, measurements, cost, ...). `file` is the
// scene's own file, against which relative paths inside it resolve. Throws InputError for bad input.
nlohmann::json run_scene(const nlohmann::json& scene, const std::string& file);

// The names scene_measurements(run_scene(scene)) will hold, where they are known before a run
// (the custom scene's depend only on its walls); nullopt where the scene decides.
std::optional<std::vector<std::string>> measurement_names(const nlohmann::json& scene);

}  // namespace demcal::calibration
