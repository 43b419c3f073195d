// A tool at 2.5 m/s through 1 mm spheres: the hard case tool_through_bed at full size
// (bench/hard_cases/hard_cases.hpp: a blade 2 mm thick and 8 mm wide in a bin of 6000 spheres settled
// around it, about 8 mm deep, moving 15 mm along x). Must stay stable: the soil resists the blade
// (mean Rx > 0) and nothing is flung faster than 4 x the blade's speed (an elastic bounce off a
// moving wall gives at most 2 x; being squeezed between the blade and the floor can add to that).
#include "bench/hard_cases/hard_cases.hpp"
#include "bench/stress_cases.hpp"
#include "bench/stress_support.hpp"

namespace demcal::bench {

StressResult stress_fast_tool(const StressOptions& options) {
  hard_cases::ToolCase c = hard_cases::tool_through_bed(hard_cases::Size::full, stress_cache_dir(options));
  Simulation sim(stable_bed(std::move(c.bed)).system);
  const hard_cases::ToolRun run = hard_cases::drive_tool(sim, c);
  StressResult out;
  record_run(sim, run.steps, out);
  const double bed_mass = sim.system().particles.mass.sum();
  out.energy_figure = run.peak_kinetic / (0.5 * bed_mass * c.speed * c.speed);
  out.energy_measure = "KE_peak / (M_bed v_tool^2 / 2)";
  out.detail = "mean Rx " + format_number(run.mean_draft) + " N, fastest sphere " +
               format_number(run.max_speed / c.speed) + " x v_tool, step " +
               format_number(sim.system().settings.time_step) + " s";
  out.pass = sim.status().stable && run.finite && run.mean_draft > 0.0 && run.max_speed <= 4.0 * c.speed;
  return out;
}

}  // namespace demcal::bench
