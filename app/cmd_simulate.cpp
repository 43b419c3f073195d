#include <iostream>

#include "app/commands.hpp"
#include "kernel/common/input_error.hpp"
#include "kernel/json/json_reader.hpp"
#include "kernel/scenes/custom_scene.hpp"

namespace demcal::app {

int simulate(const Args& args) {
  if (args.size() != 1) throw InputError("usage: demcal simulate SCENE.json");
  const std::string& file = args[0];
  const nlohmann::json root = JsonReader::parse_file(file);
  JsonReader r(file);
  const std::string test = r.string(root, "", "test").value_or("");
  r.throw_if_errors();
  if (test != "custom")
    throw InputError(input_message(file, "/test", "unknown test '" + test + "'; known: custom"));
  nlohmann::json result = run_custom_scene(read_custom_scene(root, file));
  std::cout << result.dump(2) << '\n';
  if (result["status"] != "complete")
    std::cerr << "demcal simulate: " << file << ": run ended " << result["status"].get<std::string>() << ": "
              << result.value("reason", "") << '\n';
  return result["status"] == "complete" ? 0 : 1;
}

}  // namespace demcal::app
