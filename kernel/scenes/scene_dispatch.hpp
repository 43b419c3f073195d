#pragma once
// One entry point for every scene file: picks the scene by its "test" key, reads and runs it, and
// returns the result object `demcal simulate` prints. Throws InputError for bad input.
#include <string>

#include <nlohmann/json.hpp>

namespace demcal {

nlohmann::json run_scene_file(const nlohmann::json& root, const std::string& file);

}  // namespace demcal
