#include "app/bench_noise.hpp"

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <thread>

#include "bench/competing_process.hpp"
#include "bench/dense_bed.hpp"

namespace demcal::app {

namespace {

struct NoiseCase {
  const char* name;
  int threads;
  bool governed;
};

// Best (least wall time) of the rounds, quiet and beside the competing process.
struct NoiseRow {
  NoiseCase c;
  bench::BenchResult quiet, noisy;
};

bool faster(const bench::BenchResult& r, const bench::BenchResult& best) {
  return best.steps == 0 || r.wall_seconds < best.wall_seconds;
}

}  // namespace

int bench_noise(const std::vector<int>& sizes, long steps, int rounds, bool as_json, const std::string& cache) {
  const int cores = std::max(1, int(std::thread::hardware_concurrency()));
  const std::vector<NoiseCase> cases{{"1 thread", 1, false}, {"fixed team", cores, false}, {"default", cores, true}};
  if (!as_json)
    std::cout << "each case best of " << rounds << ", quiet and noisy runs interleaved; noisy: one competing process "
              << "spinning on one of the " << cores << " cores\n"
              << std::left << std::setw(8) << "N" << std::setw(12) << "case" << std::setw(9) << "threads" << std::setw(12)
              << "quiet [s]" << std::setw(12) << "noisy [s]" << std::setw(14) << "noisy/quiet1" << std::setw(14)
              << "quiet M/s" << std::setw(14) << "noisy M/s" << "team at end (noisy)\n";
  for (int n : sizes) {
    bench::BedSpec spec;
    spec.n = n;
    const System bed = bench::settled_bed(spec, cache, true);
    std::vector<NoiseRow> rows;
    for (const NoiseCase& c : cases) rows.push_back({c, {}, {}});
    for (int k = 0; k < rounds; ++k)
      for (NoiseRow& row : rows) {
        const bench::BenchResult quiet = bench::run_bench(bed, row.c.threads, steps, row.c.governed);
        if (faster(quiet, row.quiet)) row.quiet = quiet;
        std::optional<bench::CompetingProcess> competitor;
        competitor.emplace();
        const bench::BenchResult noisy = bench::run_bench(bed, row.c.threads, steps, row.c.governed);
        competitor.reset();
        if (faster(noisy, row.noisy)) row.noisy = noisy;
      }
    const double quiet_one = rows[0].quiet.wall_seconds;
    for (const NoiseRow& row : rows) {
      const double ratio = row.noisy.wall_seconds / quiet_one;
      if (as_json) {
        std::cout << nlohmann::json{{"n", row.quiet.n},
                                    {"case", row.c.name},
                                    {"threads", row.c.threads},
                                    {"governed", row.c.governed},
                                    {"rounds", rounds},
                                    {"quiet", row.quiet.to_json()},
                                    {"noisy", row.noisy.to_json()},
                                    {"noisy_over_quiet_one_thread", ratio}}
                         .dump()
                  << '\n';
      } else {
        std::cout << std::left << std::setw(8) << row.quiet.n << std::setw(12) << row.c.name << std::setw(9)
                  << row.c.threads << std::setw(12) << std::setprecision(3) << row.quiet.wall_seconds << std::setw(12)
                  << row.noisy.wall_seconds << std::setw(14) << ratio << std::setw(14)
                  << row.quiet.particle_steps_per_second / 1e6 << std::setw(14)
                  << row.noisy.particle_steps_per_second / 1e6 << row.noisy.team << " (" << row.noisy.team_switches
                  << " switches)\n";
      }
      std::cout.flush();
    }
  }
  return 0;
}

}  // namespace demcal::app
