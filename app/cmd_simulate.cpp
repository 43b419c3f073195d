#include <iostream>

#include "app/commands.hpp"
#include "kernel/common/input_error.hpp"
#include "kernel/json/json_reader.hpp"
#include "kernel/scenes/scene_table.hpp"

namespace demcal::app {

int simulate(const Args& args) {
  if (args.size() != 1) throw InputError("usage: demcal simulate SCENE.json");
  const std::string& file = args[0];
  const nlohmann::json root = JsonReader::parse_file(file);
  nlohmann::json result = run_scene_file(root, file);
  std::cout << result.dump(2) << '\n';
  if (result["status"] != "complete")
    std::cerr << "demcal simulate: " << file << ": run ended " << result["status"].get<std::string>() << ": "
              << result.value("reason", "") << '\n';
  return result["status"] == "complete" ? 0 : 1;
}

}  // namespace demcal::app
