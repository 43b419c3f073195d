#pragma once
// Every virtual test, one entry each: the name a scene file's "test" key gives, how its scene is read
// (and so checked without running), how it runs, and which measurements its result reports.
// `demcal simulate` (run_scene_file), the campaign runner and `demcal validate`
// (calibration/study/scene_runner.hpp) all go through this table: a scene added here is known to all three.
//
// Measurements are the named scalars targets and criteria refer to. A built-in scene reports a
// "measurements" object: every number in it is a measurement under its own name, nested objects
// joined with dots ("Rx.mean", "markers.3.dx"); arrays, flags and nulls (an angle with no defined
// value) are not. The custom scene reports raw states and its measurements are derived from them
// (custom_measurements.hpp).
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace demcal {

struct SceneEntry {
  std::string name;  // the scene file's "test"
  // Reads and checks the scene as running it would, without running it; throws InputError.
  void (*check)(const nlohmann::json& scene, const std::string& file);
  // Reads and runs the scene; returns the result object `demcal simulate` prints. Throws InputError.
  nlohmann::json (*run)(const nlohmann::json& scene, const std::string& file);
  // Every name `measurements` gives for a complete run of this scene, known before the run: from the
  // scene as written where they depend on it (a custom scene's walls.NAME.*). The scene need not read.
  std::vector<std::string> (*measurement_names)(const nlohmann::json& scene);
  // The measurements of one of its results, by name.
  std::map<std::string, double> (*measurements)(const nlohmann::json& result);
};

// In the order `known:` lists print them.
const std::vector<SceneEntry>& scene_table();
// nullptr for an unknown test.
const SceneEntry* find_scene(const std::string& test);
// "custom, angle_of_repose, ...": the table's names, for "known:" lists.
std::string scene_names();

// The entry's check and run with the scene's "coarse_graining" block applied first
// (coarse_graining_scene.hpp); run_entry's result then carries the block's record under
// "coarse_graining". Every caller of the table goes through these two.
void check_entry(const SceneEntry& e, const nlohmann::json& scene, const std::string& file);
nlohmann::json run_entry(const SceneEntry& e, const nlohmann::json& scene, const std::string& file);

// Picks the scene by its "test" key, reads and runs it, and returns the result object `demcal simulate`
// prints. Throws InputError for bad input.
nlohmann::json run_scene_file(const nlohmann::json& root, const std::string& file);

// The numbers of a result's "measurements" object, nested names joined with dots (built-in scenes).
std::map<std::string, double> reported_measurements(const nlohmann::json& result);

// The measurements of a scene's result, by the scene its "test" names (custom when it names none).
std::map<std::string, double> scene_measurements(const nlohmann::json& result);

}  // namespace demcal
