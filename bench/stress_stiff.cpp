// Stiff particles (E = 70 GPa) with the automatic step: the hard case stiff_spheres at full size
// (bench/hard_cases/hard_cases.hpp: 16^3 spheres of 2 mm thrown at the floor at 1 m/s, a 0.4 us step).
// Dissipative contacts (e = 0.5, mu = 0.5): the total energy may never rise; 1 % covers the estimate
// of the elastic energy stored in damped contacts.
#include <algorithm>

#include "bench/hard_cases/energy.hpp"
#include "bench/hard_cases/hard_cases.hpp"
#include "bench/stress_cases.hpp"
#include "bench/stress_support.hpp"

namespace demcal::bench {

StressResult stress_stiff_particles(const StressOptions&) {
  hard_cases::TimedCase c = hard_cases::stiff_spheres(hard_cases::Size::full);
  Simulation sim(std::move(c.system));
  hard_cases::EnergyTrack e;
  bool finite = true;
  double peak_overlap = 0.0;  // largest overlap / smaller radius over the sampled steps
  const std::int64_t done = hard_cases::run_tracking_energy(
      sim, c.steps, c.sample_every, e, finite, hard_cases::total_energy,
      [&](const Simulation& at) { peak_overlap = std::max(peak_overlap, at.system().max_overlap_fraction_seen); });
  StressResult out;
  record_run(sim, done, out);
  out.energy_figure = e.relative_rise();
  out.energy_measure = "(E_peak - E_0) / E_0";
  out.detail = "step " + format_number(sim.system().settings.time_step) + " s, E_end / E_0 = " +
               format_number(e.end / e.start) + ", largest sampled overlap " +
               format_number(100.0 * peak_overlap) + " % of r";
  out.pass = sim.status().stable && finite && out.energy_figure <= 0.01 && e.end < e.start;
  return out;
}

}  // namespace demcal::bench
