// A 1:5 polydisperse bed: spheres of 1 mm and 5 mm radius, 25 % / 75 % of the mass (about 42 small
// spheres per large one), 4000 spheres poured and settled in a 60 mm box, then run on for 5000 steps.
// The step follows the small spheres, the cell grid the large ones (cells of 2 r_max hold many small
// spheres). Must settle, stay stable with the total energy not rising (at rest), keep every sphere
// inside the box (a small sphere squeezed through a wall by a large one would show here) and keep
// both sizes.
#include "bench/stress_cases.hpp"
#include "bench/stress_support.hpp"
#include "kernel/scenes/scene_parts.hpp"

namespace demcal::bench {

StressResult stress_polydisperse(const StressOptions& options) {
  const double side = 0.06;
  System base = soil_system();
  add_box_walls(base, side, side);
  BedSpec spec;
  spec.particles.sizes = {{0.001, 0.001, 0.25}, {0.005, 0.005, 0.75}};
  spec.particles.r_lo = 0.001;
  spec.particles.r_hi = 0.005;
  spec.particles.count = 4000;
  spec.region.hi = Vec3(side, side, 1.0);
  resolve_bed_time_step("stress_polydisperse", TimeStepSpec{}, spec, base);
  Bed bed = stress_bed(base, spec, options);
  const bool settled = bed.settled;
  Simulation sim(std::move(bed.system));
  EnergyTrack e;
  bool finite = true;
  const std::int64_t done = run_tracking_energy(sim, 5000, 100, e, finite);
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
