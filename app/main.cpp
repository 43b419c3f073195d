// demcal: calibration and design of experiments around an embedded DEM kernel.
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include "app/commands.hpp"
#include "db/db_error.hpp"
#include "kernel/common/input_error.hpp"

namespace {

void usage() {
  std::cerr << "usage: demcal <command> [options]\n"
               "  --version                  version, git commit, build, SIMD level, results key\n"
               "  simulate SCENE.json [--max-steps N]   run one scene, print its result as JSON; --max-steps\n"
               "                             stops each of its simulations after N steps (status step_cap)\n"
               "  models [--json] [--combinations]   list the contact sub-models and their parameters\n"
               "  bench [--n N] [--threads T] [--steps S] [--json] [--cache DIR]   kernel benchmark on a settled bed\n"
               "        [--model NORMAL,TANGENTIAL,ADHESION,ROLLING] [--shape TEMPLATE] [--liggghts-dir DIR]\n"
               "  bench --stress [--case NAME] [--json]              the hard-case stress suite (PASS/FAIL per case)\n"
               "  bench --noise [--n N] [--rounds R]                 quiet and beside a process spinning on one core:\n"
               "                             1 thread, a fixed team of all cores, the default (thread governor)\n"
               "  bench --watchdog-cost [--rounds R]                 the energy watchdog's CPU cost on the bed\n"
               "  bench --core-to-core [--rounds R] [--json]         a cache line's round trip between each pair of\n"
               "                             cores: what decides how well threads scale here\n"
               "  validate STUDY.json        check a study, print its size (or SCENE.json: check a scene)\n"
               "  validate STUDY.json --workers W [--threads T] [--db STORE] [--json]\n"
               "                             and the campaign's expected wall time on W workers of T threads\n"
               "                             (1 unless given), from the costs of the trials finished in STORE\n"
               "  run STUDY.json [--db FILE] [--jobs N] [--allow-version-change]\n"
               "                             run (or resume) a campaign, print the ranking; a store holding\n"
               "                             trials of a build with another results key is refused without the flag\n"
               "  mpirun -np N demcal run STUDY.json ...   the same campaign, its trials on N - 1 MPI worker\n"
               "                             ranks, rank 0 the store's only writer (docs/cluster.md)\n"
               "  rank DB [--top N] [--stage NAME] [--csv|--json]\n"
               "                             the ranking of a campaign's design points (or of one stage's)\n"
               "  show DB POINT              all trials (and the build that ran each), measurements and scores of one point\n"
               "  builds DB                  which builds stored which trials\n"
               "  export DB --csv DIR        every table of a campaign's store as CSV\n"
               "  analyze DB [--json]        main effects, response surfaces and Sobol indices per measurement\n"
               "  report DB --html FILE      the campaign as one self-contained HTML page\n";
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
    if (verb == "validate") return demcal::app::validate(args);
    if (verb == "run") return demcal::app::run(args);
    if (verb == "trial") return demcal::app::trial(args);
    if (verb == "rank") return demcal::app::rank(args);
    if (verb == "show") return demcal::app::show(args);
    if (verb == "builds") return demcal::app::builds(args);
    if (verb == "export") return demcal::app::export_results(args);
    if (verb == "analyze") return demcal::app::analyze(args);
    if (verb == "report") return demcal::app::report(args);
    if (verb == "--version" || verb == "version") return demcal::app::version(args);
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
  } catch (const demcal::db::DbError& e) {
    std::cerr << "demcal " << verb << ": " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "demcal " << verb << ": internal error: " << e.what() << '\n';
    return 3;
  }
}
