#pragma once
// The bench stress suite: the hard cases a calibration campaign meets, at full size,
// each with the behaviour it must show. A case either stays stable with bounded energy, or ends
// `unstable` with a reason; never NaN, never a crash or a hang. The cases are built by the hard-case
// library (bench/hard_cases/hard_cases.hpp), whose small sizes are tests
// (tests/kernel/sim/test_hard_cases.cpp); these are figures a person reads, with PASS/FAIL against
// the stated expectation, and `demcal bench --stress` exits non-zero when any case fails it.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace demcal::bench {

struct StressOptions {
  std::string cache_dir = ".demcal-bench";  // settled beds are cached here (stress/ below it)
  int threads = 1;
  std::int64_t elastic_box_steps = 10'000'000;  // the energy-drift case's length at its main step
};

struct StressResult {
  std::string name;
  std::string expected;      // the behaviour the case must show, in words
  std::string status;        // "complete" or "unstable"
  std::string reason;        // the watchdog's reason when unstable
  std::int64_t steps = 0;    // steps of the measured run (bed preparation not counted)
  int particles = 0;
  double cpu_seconds = 0.0;  // process CPU time of the whole case, bed preparation included
  double energy_figure = 0.0;   // the case's energy measure, see `energy_measure`
  std::string energy_measure;   // what energy_figure is, e.g. "(E_peak - E_0) / E_0"
  std::string detail;           // further figures of the case, in words
  bool pass = false;            // the expected behaviour was shown
  nlohmann::json to_json() const;
};

struct StressCase {
  std::string name;
  std::string expected;
  std::function<StressResult(const StressOptions&)> run;  // fills everything but name, expected, cpu time
};

// Every case of the suite, in the order it runs.
std::vector<StressCase> stress_cases();

// Runs one case, timing its CPU seconds and turning an exception into a failed result.
StressResult run_stress_case(const StressCase& c, const StressOptions& options);

}  // namespace demcal::bench
