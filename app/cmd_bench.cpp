#include <algorithm>
#include <cstdlib>
#include <optional>
#include <iomanip>
#include <iostream>

#include "app/commands.hpp"
#include "bench/dense_bed.hpp"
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

}  // namespace

int bench(const Args& args) {
  std::vector<int> sizes{10000, 50000, 200000};
  std::vector<int> threads{1, 2};
  long steps = 1000;
  bool as_json = false;
  std::string cache = ".demcal-bench";
  std::string liggghts_dir;
  std::optional<contact::ModelChoice> model;  // default: hertz mindlin none constant_torque
  std::string shape;                          // empty: spheres; else a clump template
  for (size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    if (a == "--n") sizes = {int(parse_positive(args, k, a))};
    else if (a == "--threads") threads = {int(parse_positive(args, k, a))};
    else if (a == "--steps") steps = parse_positive(args, k, a);
    else if (a == "--json") as_json = true;
    else if (a == "--cache" && k + 1 < args.size()) cache = args[++k];
    else if (a == "--liggghts-dir" && k + 1 < args.size()) liggghts_dir = args[++k];
    else if (a == "--model" && k + 1 < args.size()) model = parse_model(args[++k]);
    else if (a == "--shape" && k + 1 < args.size()) shape = args[++k];
    else throw InputError("unknown option '" + a + "'; known: --n N, --threads T, --steps S, --json, --cache DIR, --liggghts-dir DIR, --model NORMAL,TANGENTIAL,ADHESION,ROLLING, --shape TEMPLATE");
  }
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
              << "integr [s]" << std::setw(10) << "peak MiB" << "contacts/particle\n";
  for (int n : sizes) {
    bench::BedSpec spec;
    spec.n = n;
    const System settled = shape.empty() ? bench::settled_bed(spec, cache, true) : bench::settled_clump_bed(spec, shape, cache);
    const System bed = model ? bench::with_model(settled, spec, *model) : settled;
    if (!liggghts_dir.empty()) bench::write_liggghts_input(bed, spec, liggghts_dir + "/n" + std::to_string(n), steps);
    for (int t : threads) {
      const bench::BenchResult r = bench::run_bench(bed, t, steps);
      if (as_json) {
        std::cout << r.to_json().dump() << '\n';
      } else {
        std::cout << std::left << std::setw(8) << r.n << std::setw(9) << r.threads << std::setw(8) << r.steps << std::setw(14)
                  << std::setprecision(3) << r.particle_steps_per_second / 1e6 << std::setw(13)
                  << r.particle_steps_per_cpu_second / 1e6 << std::setw(11) << r.neighbor_seconds
                  << std::setw(11) << r.force_seconds << std::setw(11) << r.integration_seconds << std::setw(10)
                  << r.peak_rss_bytes / (1024 * 1024) << r.contacts_per_particle << '\n';
      }
      std::cout.flush();
    }
  }
  return 0;
}

}  // namespace demcal::app
