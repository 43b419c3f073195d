#pragma once
// Pieces the stress cases share beyond the hard cases' own (bench/hard_cases/): turning a run into a
// result line.
#include <cstdint>
#include <string>

#include "bench/stress_case.hpp"
#include "kernel/scenes/bed.hpp"
#include "kernel/sim/simulation.hpp"

namespace demcal::bench {

// The cache directory of the stress suite's beds: `options.cache_dir`/stress.
std::string stress_cache_dir(const StressOptions& options);

// `bed`, or throws when its preparation went unstable.
Bed stable_bed(Bed bed);

// status, reason, particles and steps of a finished run into `r`.
void record_run(const Simulation& sim, std::int64_t steps, StressResult& r);

std::string format_number(double v, int digits = 3);

}  // namespace demcal::bench
