#include <ctime>
#include <exception>

#include <omp.h>

#include "bench/stress_case.hpp"
#include "bench/stress_cases.hpp"

namespace demcal::bench {

nlohmann::json StressResult::to_json() const {
  return {{"case", name},         {"expected", expected},          {"status", status},
          {"reason", reason},     {"steps", steps},                {"particles", particles},
          {"cpu_seconds", cpu_seconds}, {"energy_figure", energy_figure}, {"energy_measure", energy_measure},
          {"detail", detail},     {"pass", pass}};
}

std::vector<StressCase> stress_cases() {
  const std::string bounded = "stable, total energy not rising (<= 1 %), no NaN";
  const std::string either = "stable with bounded energy, or unstable with a reason; no NaN";
  return {
      {"stiff_70GPa", bounded, stress_stiff_particles},
      {"tool_2.5m_s", "stable, no NaN, draft > 0, no sphere faster than 4 x the tool", stress_fast_tool},
      {"polydisperse_1to5", "settles, stable, energy not rising (<= 0.1 %), every sphere in the box", stress_polydisperse},
      {"surcharge_seed002", "complete, or unstable with a reason; all measurements finite", stress_heavy_surcharge},
      {"jkr_pull_off", "stable, no NaN; held below 0.97 x pull-off, released above 1.03 x", stress_jkr_pull_off},
      {"bond_breakage", "stable, no NaN; held below 0.97 x strength, broken above 1.03 x", stress_bond_breakage},
      {"step_0.9_hertz", either, stress_step_0_9_hertz},
      {"step_1.5_hertz", either, stress_step_1_5_hertz},
      {"step_0.9_linear", "stable, energy not rising (<= 0.1 %), no NaN", stress_step_0_9_linear},
      {"step_1.5_linear", either, stress_step_1_5_linear},
      {"elastic_box_1e7", "stable, no NaN, max |E - E_0| / E_0 < 5 % over 10^7 steps; at twice the step stopped by the energy watchdog", stress_elastic_box},
  };
}

StressResult run_stress_case(const StressCase& c, const StressOptions& options) {
  omp_set_num_threads(options.threads);
  const std::clock_t c0 = std::clock();
  StressResult r;
  try {
    r = c.run(options);
  } catch (const std::exception& e) {
    r = StressResult{};
    r.status = "error";
    r.reason = e.what();
    r.pass = false;
  }
  r.name = c.name;
  r.expected = c.expected;
  r.cpu_seconds = double(std::clock() - c0) / CLOCKS_PER_SEC;
  return r;
}

}  // namespace demcal::bench
