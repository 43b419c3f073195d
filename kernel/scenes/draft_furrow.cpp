#include "kernel/scenes/draft_furrow.hpp"

#include <cmath>
#include <vector>

#include "kernel/scenes/draft_prune.hpp"

namespace demcal {

FurrowCut cut_furrow(Bed& bed, const DraftFurrow& furrow, const SettleCriteria& criteria, double floor_z) {
  FurrowCut cut;
  const System& s = bed.system;
  const ParticleStore& P = s.particles;
  const double bottom = bed.metrics.surface_height - furrow.depth;
  std::vector<std::uint8_t> keep(std::size_t(P.size()), 1);
  for (int i = 0; i < P.size(); ++i) {
    if (P.id[i] < bed.first_mobile || P.fixed[i]) continue;
    const double y = P.position(1, i), z = P.position(2, i);
    if (y >= furrow.y_lo && y <= furrow.y_hi && z > bottom) {
      keep[std::size_t(i)] = 0;
      ++cut.removed;
    }
  }
  System next = subset_with_history(s, keep);
  const double start_time = next.time;
  const std::int64_t start_step = next.step;
  Simulation sim(std::move(next));
  // The wall of the furrow starts at rest, so the kinetic energy is small before it begins to slump:
  // settling is not judged before twice the time a grain takes to fall the furrow's depth.
  const double g = -sim.system().settings.gravity.z();
  const double wait = 2.0 * std::sqrt(2.0 * furrow.depth / g);
  double peak_overlap = 0.0;
  const int first_mobile = bed.first_mobile;
  cut.settled = settle_to_rest(sim, criteria, wait, peak_overlap, [&](const System& sys, double& ke, double& pe) {
    bed_energies(sys, first_mobile, sys.clumps.size(), floor_z, ke, pe);
  });
  cut.status = sim.status();
  cut.settle_time = sim.system().time - start_time;
  cut.settle_steps = sim.system().step - start_step;
  bed.system = sim.system();
  bed.system.time = start_time;  // the tool's motion starts from the bed's clock
  return cut;
}

}  // namespace demcal
