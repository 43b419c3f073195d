#include "bench/stress_support.hpp"

#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace demcal::bench {

std::string stress_cache_dir(const StressOptions& options) {
  return (std::filesystem::path(options.cache_dir) / "stress").string();
}

Bed stable_bed(Bed bed) {
  if (!bed.status.stable) throw std::runtime_error("bed preparation went unstable: " + bed.status.reason);
  return bed;
}

void record_run(const Simulation& sim, std::int64_t steps, StressResult& r) {
  r.status = sim.status().stable ? "complete" : "unstable";
  r.reason = sim.status().reason;
  r.steps = steps;
  r.particles = sim.system().particles.size();
}

std::string format_number(double v, int digits) {
  std::ostringstream o;
  o.precision(digits);
  o << v;
  return o.str();
}

}  // namespace demcal::bench
