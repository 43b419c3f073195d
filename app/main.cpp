// demcal: calibration and design of experiments around an embedded DEM kernel.
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include "app/commands.hpp"
#include "kernel/common/input_error.hpp"

namespace {

void usage() {
  std::cerr << "usage: demcal <command> [options]\n"
               "  simulate SCENE.json        run one scene, print its result as JSON\n"
               "  models [--json] [--combinations]   list the contact sub-models and their parameters\n"
               "  bench [--n N] [--threads T] [--steps S] [--json]   kernel benchmark on a settled bed\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    usage();
    return 2;
  }
  const std::string verb = argv[1];
  demcal::app::Args args(argv + 2, argv + argc);
  try {
    if (verb == "simulate") return demcal::app::simulate(args);
    if (verb == "models") return demcal::app::models(args);
    if (verb == "bench") return demcal::app::bench(args);
    if (verb == "--help" || verb == "-h" || verb == "help") {
      usage();
      return 0;
    }
    std::cerr << "demcal: unknown command '" << verb << "'\n";
    usage();
    return 2;
  } catch (const demcal::InputError& e) {
    std::cerr << "demcal " << verb << ": " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "demcal " << verb << ": internal error: " << e.what() << '\n';
    return 3;
  }
}
