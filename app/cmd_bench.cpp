#include <algorithm>
#include <cstdlib>
#include <optional>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "app/bench_noise.hpp"
#include "app/commands.hpp"
#include "bench/core_to_core.hpp"
#include "bench/dense_bed.hpp"
#include "bench/stress_case.hpp"
#include "kernel/common/input_error.hpp"
#include "kernel/contact/registry.hpp"
#include "kernel/json/json_reader.hpp"
#include "kernel/particles/clump.hpp"
#include "kernel/scenes/scene_common.hpp"

namespace demcal::app {

namespace {
long parse_positive(const Args& args, size_t& k, const std::string& flag) {
  if (k + 1 >= args.size()) throw InputError("" + flag + " needs a value");
  const std::string& v = args[++k];
  char* end = nullptr;
  const long x = std::strtol(v.c_str(), &end, 10);
  if (end == v.c_str() || *end != '\0' || x <= 0)
    throw InputError("" + flag + ": expected a positive integer, got '" + v + "'");
  return x;
}
// "hertz,mindlin,jkr,epsd" -> a checked ModelChoice, with the same messages as scene files.
contact::ModelChoice parse_model(const std::string& text) {
  nlohmann::json model = nlohmann::json::object();
  size_t start = 0;
  for (const auto& slot : contact::slot_names()) {
    const size_t comma = text.find(',', start);
    model[slot] = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    start = comma == std::string::npos ? text.size() : comma + 1;
  }
  JsonReader r("--model");
  const contact::ModelChoice choice = read_model(r, nlohmann::json{{"model", model}});
  r.throw_if_errors();
  return choice;
}

// `demcal bench --stress [--case NAME] [--json] [--cache DIR] [--threads T] [--steps S]`: the hard-case
// suite, one line (or JSON object) per case; exit 1 when any case fails its expected behaviour.
// --steps shortens (or lengthens) the elastic box's 10^7 steps, for a quick look.
int stress(const std::string& only, bool as_json, const std::string& cache, int threads, long elastic_box_steps) {
  bench::StressOptions options;
  options.cache_dir = cache;
  options.threads = threads;
  if (elastic_box_steps > 0) options.elastic_box_steps = elastic_box_steps;
  std::vector<bench::StressCase> cases = bench::stress_cases();
  if (!only.empty()) {
    std::string names;
    std::vector<bench::StressCase> picked;
    for (const auto& c : cases) {
      names += (names.empty() ? "" : ", ") + c.name;
      if (c.name == only) picked.push_back(c);
    }
    if (picked.empty()) throw InputError("--case: unknown stress case '" + only + "'; known: " + names);
    cases = picked;
  }
  if (!as_json)
    std::cout << std::left << std::setw(19) << "case" << std::setw(10) << "status" << std::setw(10) << "steps"
              << std::setw(10) << "particles" << std::setw(9) << "CPU [s]" << std::setw(12) << "figure" << std::setw(6)
              << "PASS" << "expected | figure is | detail | reason\n";
  int failed = 0;
  for (const auto& c : cases) {
    std::cerr << "stress case " << c.name << " ...\n";
    const bench::StressResult r = bench::run_stress_case(c, options);
    failed += r.pass ? 0 : 1;
    if (as_json) {
      std::cout << r.to_json().dump() << '\n';
    } else {
      std::cout << std::left << std::setw(19) << r.name << std::setw(10) << r.status << std::setw(10) << r.steps
                << std::setw(10) << r.particles << std::setw(9) << std::setprecision(3) << r.cpu_seconds << std::setw(12)
                << std::setprecision(4) << r.energy_figure << std::setw(6) << (r.pass ? "PASS" : "FAIL") << r.expected
                << " | " << r.energy_measure << " | " << r.detail << " | " << (r.reason.empty() ? "-" : r.reason) << '\n';
    }
    std::cout.flush();
  }
  if (!as_json) std::cout << (failed ? std::to_string(failed) + " case(s) FAILED their expected behaviour\n" : "all cases PASS\n");
  return failed ? 1 : 0;
}

// `demcal bench --core-to-core [--rounds R] [--json]`: a cache line's round trip between every pair of
// cores the process may use (bench/core_to_core.hpp), the figure that says how well threads can scale.
int print_core_round_trips(int rounds, bool as_json) {
  const std::vector<bench::CoreRoundTrip> trips = bench::core_round_trips(rounds);
  if (as_json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& t : trips) out.push_back({{"core_a", t.core_a}, {"core_b", t.core_b}, {"round_trip_ns", t.nanoseconds}});
    std::cout << out.dump() << '\n';
    return 0;
  }
  if (trips.empty()) {
    std::cout << "one core only: nothing to measure\n";
    return 0;
  }
  std::cout << std::left << std::setw(8) << "core" << std::setw(8) << "core" << "round trip [ns], best of " << rounds << '\n';
  for (const auto& t : trips)
    std::cout << std::left << std::setw(8) << t.core_a << std::setw(8) << t.core_b << std::fixed << std::setprecision(0)
              << t.nanoseconds << std::defaultfloat << '\n';
  return 0;
}

// `demcal bench --watchdog-cost [--n N] [--threads T] [--steps S] [--rounds R] [--json]`: the energy
// balance's share of a dense step, measured as CPU time, best of R interleaved runs with it on and off.
int watchdog_cost(const std::vector<int>& sizes, int threads, long steps, int rounds, bool as_json,
                  const std::string& cache) {
  if (!as_json)
    std::cout << std::left << std::setw(8) << "N" << std::setw(9) << "threads" << std::setw(8) << "steps" << std::setw(8)
              << "rounds" << std::setw(15) << "CPU on [s]" << std::setw(15) << "CPU off [s]" << std::setw(12) << "cost"
              << "balance's own time\n";
  for (int n : sizes) {
    bench::BedSpec spec;
    spec.n = n;
    const System bed = bench::settled_bed(spec, cache, true);
    const bench::WatchdogCost c = bench::measure_watchdog_cost(bed, threads, steps, rounds);
    if (as_json) {
      std::cout << c.to_json().dump() << '\n';
    } else {
      std::ostringstream cost, own;
      cost << std::showpos << std::setprecision(2) << std::fixed << 100.0 * c.cost() << " %";
      own << std::setprecision(3) << 100.0 * c.own_seconds / c.cpu_on << " % of the CPU time on (" << c.own_seconds
          << " s)";
      std::cout << std::left << std::setw(8) << c.n << std::setw(9) << c.threads << std::setw(8) << c.steps << std::setw(8)
                << c.rounds << std::setw(15) << std::setprecision(4) << c.cpu_on << std::setw(15) << c.cpu_off
                << std::setw(12) << cost.str() << own.str() << '\n';
    }
    std::cout.flush();
  }
  return 0;
}

}  // namespace

int bench(const Args& args) {
  std::vector<int> sizes{10000, 50000, 200000};
  std::vector<int> threads{1, 2};
  long steps = 1000;
  bool steps_given = false;
  bool as_json = false;
  std::string cache = ".demcal-bench";
  std::string liggghts_dir;
  std::optional<contact::ModelChoice> model;  // default: hertz mindlin none constant_torque
  std::string shape;                          // empty: spheres; else a clump template
  bool stress_suite = false;
  std::string stress_case;
  bool cost_of_watchdog = false;
  bool noise = false;
  bool core_to_core = false;
  long rounds = 5;
  bool rounds_given = false;
  bool sizes_given = false;
  for (size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    if (a == "--n") sizes = {int(parse_positive(args, k, a))}, sizes_given = true;
    else if (a == "--threads") threads = {int(parse_positive(args, k, a))};
    else if (a == "--steps") steps = parse_positive(args, k, a), steps_given = true;
    else if (a == "--json") as_json = true;
    else if (a == "--cache" && k + 1 < args.size()) cache = args[++k];
    else if (a == "--liggghts-dir" && k + 1 < args.size()) liggghts_dir = args[++k];
    else if (a == "--model" && k + 1 < args.size()) model = parse_model(args[++k]);
    else if (a == "--shape" && k + 1 < args.size()) shape = args[++k];
    else if (a == "--stress") stress_suite = true;
    else if (a == "--case" && k + 1 < args.size()) stress_case = args[++k];
    else if (a == "--watchdog-cost") cost_of_watchdog = true;
    else if (a == "--rounds") rounds = parse_positive(args, k, a), rounds_given = true;
    else if (a == "--noise") noise = true;
    else if (a == "--core-to-core") core_to_core = true;
    else throw InputError("unknown option '" + a + "'; known: --n N, --threads T, --steps S, --json, --cache DIR, --liggghts-dir DIR, --model NORMAL,TANGENTIAL,ADHESION,ROLLING, --shape TEMPLATE, --stress [--case NAME], --watchdog-cost [--rounds R], --noise [--rounds R], --core-to-core [--rounds R]");
  }
  if (!stress_case.empty() && !stress_suite) throw InputError("--case NAME selects a stress case: give --stress too");
  if (stress_suite) return stress(stress_case, as_json, cache, threads.size() == 1 ? threads[0] : 1, steps_given ? steps : 0);
  if (core_to_core) return print_core_round_trips(rounds_given ? int(rounds) : 3, as_json);
  if (noise)
    return bench_noise(sizes_given ? sizes : std::vector<int>{10000}, steps, rounds_given ? int(rounds) : 3, as_json, cache);
  if (cost_of_watchdog)
    return watchdog_cost(sizes_given ? sizes : std::vector<int>{10000}, threads.size() == 1 ? threads[0] : 1, steps,
                         int(rounds), as_json, cache);
  if (!shape.empty()) {
    const auto& known = clump_template_names();
    if (std::find(known.begin(), known.end(), shape) == known.end())
    {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError("--shape: unknown clump template '" + shape + "'; known: " + list);
    }
    if (!liggghts_dir.empty())
      throw InputError("--liggghts-dir writes sphere beds only; leave out --shape for the LIGGGHTS comparison");
  }
  if (!as_json)
    std::cout << std::left << std::setw(8) << "N" << std::setw(9) << "threads" << std::setw(8) << "steps" << std::setw(14)
              << "Mpart-steps/s" << std::setw(13) << "M/cpu-s" << std::setw(11) << "neigh [s]" << std::setw(11) << "forces [s]" << std::setw(11)
              << "integr [s]" << std::setw(10) << "peak MiB" << std::setw(19) << "contacts/particle" << "pairs/particle\n";
  // How close the first two cores are: the figure that says which two-thread speed-up to expect.
  const bool several_threads = std::any_of(threads.begin(), threads.end(), [](int t) { return t > 1; });
  const double round_trip_ns = several_threads ? bench::first_pair_round_trip_ns() : -1.0;
  for (int n : sizes) {
    bench::BedSpec spec;
    spec.n = n;
    const System settled = shape.empty() ? bench::settled_bed(spec, cache, true) : bench::settled_clump_bed(spec, shape, cache);
    const System bed = model ? bench::with_model(settled, spec, *model) : settled;
    if (!liggghts_dir.empty()) bench::write_liggghts_input(bed, spec, liggghts_dir + "/n" + std::to_string(n), steps);
    for (int t : threads) {
      const bench::BenchResult r = bench::run_bench(bed, t, steps);
      if (as_json) {
        nlohmann::json row = r.to_json();
        if (round_trip_ns > 0.0) row["core_round_trip_ns"] = round_trip_ns;
        std::cout << row.dump() << '\n';
      } else {
        std::cout << std::left << std::setw(8) << r.n << std::setw(9) << r.threads << std::setw(8) << r.steps << std::setw(14)
                  << std::setprecision(3) << r.particle_steps_per_second / 1e6 << std::setw(13)
                  << r.particle_steps_per_cpu_second / 1e6 << std::setw(11) << r.neighbor_seconds
                  << std::setw(11) << r.force_seconds << std::setw(11) << r.integration_seconds << std::setw(10)
                  << r.peak_rss_bytes / (1024 * 1024) << std::setw(19) << r.contacts_per_particle
                  << r.pairs_per_particle << '\n';
      }
      std::cout.flush();
    }
  }
  if (!as_json && round_trip_ns > 0.0)
    std::cout << "the first two cores hand a cache line back and forth in " << std::fixed << std::setprecision(0)
              << round_trip_ns << std::defaultfloat
              << " ns (best of 3; a few hundred ns: threads share lines slowly here, see bench --core-to-core)\n";
  return 0;
}

}  // namespace demcal::app
