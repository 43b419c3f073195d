#pragma once
// `demcal bench --noise`: the kernel benchmark on a quiet machine and beside a competing process that
// holds one core, for a fixed team of one thread, a fixed team of all the cores, and demcal's default
// (all the cores, thread governor on).
#include <string>
#include <vector>

namespace demcal::app {

int bench_noise(const std::vector<int>& sizes, long steps, int rounds, bool as_json, const std::string& cache);

}  // namespace demcal::app
