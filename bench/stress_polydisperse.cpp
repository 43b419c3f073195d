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
  const Material soil{"soil", 2600.0, 30e6, 0.3};
  Interaction in;
  in.restitution = 0.3;
  in.friction = 0.5;
  in.rolling_friction = 0.1;
  System base = one_material(soil, in, {contact::NormalKind::Hertz, contact::TangentialKind::Mindlin,
                                        contact::AdhesionKind::None, contact::RollingKind::ConstantTorque},
                             Vec3(0, 0, -9.81));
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
  e.sample(total_energy(sim));
  constexpr std::int64_t kSteps = 5000, kEvery = 100;
  std::int64_t done = 0;
  bool finite = true;
  while (done < kSteps && sim.status().stable) {
    done += sim.run(kEvery);
    finite = finite && state_finite(sim.system());
    e.sample(total_energy(sim));
  }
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
