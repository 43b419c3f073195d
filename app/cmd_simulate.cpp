#include <iostream>

#include "app/commands.hpp"
#include "kernel/common/input_error.hpp"
#include "kernel/json/json_reader.hpp"
#include "kernel/scenes/scene_table.hpp"
#include "kernel/sim/step_cap.hpp"

namespace demcal::app {

namespace {
constexpr const char* kUsage = "usage: demcal simulate SCENE.json [--max-steps N]";
}  // namespace

int simulate(const Args& args) {
  std::string file;
  for (std::size_t k = 0; k < args.size(); ++k) {
    if (args[k] == "--max-steps") {
      if (k + 1 >= args.size()) throw InputError(std::string("--max-steps: expected a number after it; ") + kUsage);
      const std::string& v = args[++k];
      std::int64_t n = 0;
      try {
        std::size_t used = 0;
        n = std::stoll(v, &used);
        if (used != v.size()) n = 0;
      } catch (const std::exception&) {
        n = 0;
      }
      if (n < 1) throw InputError("--max-steps: expected a whole number >= 1, got '" + v + "'");
      set_step_cap(n);
    } else if (file.empty() && !args[k].starts_with("--")) {
      file = args[k];
    } else {
      throw InputError(std::string(kUsage) + "; unexpected '" + args[k] + "'");
    }
  }
  if (file.empty()) throw InputError(kUsage);
  const nlohmann::json root = JsonReader::parse_file(file);
  nlohmann::json result = run_scene_file(root, file);
  // A run cut short on request is neither complete nor unstable: say which it was.
  if (step_cap_reached()) {
    result["status"] = "step_cap";
    result["reason"] = "stopped at the step cap of " + std::to_string(step_cap()) + " steps (--max-steps)";
  }
  std::cout << result.dump(2) << '\n';
  const std::string status = result["status"];
  if (status != "complete")
    std::cerr << "demcal simulate: " << file << ": run ended " << status << ": " << result.value("reason", "") << '\n';
  return status == "complete" || status == "step_cap" ? 0 : 1;
}

}  // namespace demcal::app
