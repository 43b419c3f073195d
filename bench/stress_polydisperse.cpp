// A 1:5 polydisperse bed: the hard case polydisperse_bed at full size (bench/hard_cases/hard_cases.hpp:
// spheres of 1 mm and 5 mm radius, 25 % / 75 % of the mass, 4000 spheres settled in a 60 mm box), run
// on for 5000 steps. Must settle, stay stable with the total energy not rising (at rest), keep every
// sphere inside the box (a small sphere squeezed through a wall by a large one would show here) and
// keep both sizes.
#include <string>

#include "bench/hard_cases/energy.hpp"
#include "bench/hard_cases/hard_cases.hpp"
#include "bench/stress_cases.hpp"
#include "bench/stress_support.hpp"

namespace demcal::bench {

StressResult stress_polydisperse(const StressOptions& options) {
  hard_cases::BoxedBed c = hard_cases::polydisperse_bed(hard_cases::Size::full, stress_cache_dir(options));
  const double side = c.side;
  Bed bed = stable_bed(std::move(c.bed));
  const bool settled = bed.settled;
  Simulation sim(std::move(bed.system));
  hard_cases::EnergyTrack e;
  bool finite = true;
  const std::int64_t done = hard_cases::run_tracking_energy(sim, 5000, 100, e, finite);
  const ParticleStore& P = sim.system().particles;
  int large = 0, outside = 0;
  for (int i = 0; i < P.size(); ++i) {
    large += P.radius[i] > 0.003;
    bool in_box = P.position(2, i) > 0.9 * P.radius[i];
    for (int a = 0; a < 2; ++a)
      in_box = in_box && P.position(a, i) > 0.9 * P.radius[i] && P.position(a, i) < side - 0.9 * P.radius[i];
    outside += in_box ? 0 : 1;
  }
  StressResult out;
  record_run(sim, done, out);
  out.energy_figure = e.relative_rise();
  out.energy_measure = "(E_peak - E_0) / E_0";
  out.detail = std::to_string(large) + " large, " + std::to_string(P.size() - large) + " small, " +
               std::to_string(outside) + " outside the box, bed " + (settled ? "settled" : "NOT settled") +
               ", step " + format_number(sim.system().settings.time_step) + " s";
  out.pass = sim.status().stable && finite && settled && outside == 0 && large >= 20 && out.energy_figure <= 1e-3;
  return out;
}

}  // namespace demcal::bench
