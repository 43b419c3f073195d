#include "kernel/scenes/bed_compaction.hpp"

#include <algorithm>
#include <cmath>

#include "kernel/scenes/scene_parts.hpp"

namespace demcal {

System compact_bed(const System& settled, const BedSpec& spec, int first_mobile, CompactionResult& result,
                   RunStatus& status) {
  const CompactionSpec& c = spec.compaction;
  const BedRegion& g = spec.region;
  const ParticleStore& P0 = settled.particles;
  double mass = 0.0, top = g.floor_z();
  for (int i = 0; i < P0.size(); ++i) {
    if (P0.id[i] < first_mobile) continue;
    mass += P0.mass[i];
    top = std::max(top, P0.position(2, i) + P0.radius[i]);
  }
  const double area = g.footprint_area();
  const double lid_start = top + 0.1 * spec.particles.r_lo;
  const Vec3 centre = g.clip_radius > 0.0 ? Vec3(g.clip_axis.x(), g.clip_axis.y(), lid_start)
                                          : Vec3(0.5 * (g.lo.x() + g.hi.x()), 0.5 * (g.lo.y() + g.hi.y()), lid_start);
  System s = settled;
  s.time = 0.0;
  s.step = 0;
  const int lid_material = c.lid_material >= 0 ? c.lid_material : spec.particles.material;
  WallState lid = plane_wall("compaction_lid", centre, Vec3(0.0, 0.0, -1.0), lid_material);
  lid.wall.motion.velocity = Vec3(0.0, 0.0, -c.speed);
  s.walls.push_back(lid);
  const int lid_index = int(s.walls.size()) - 1;

  Simulation sim(std::move(s));
  const double dt = sim.system().settings.time_step;
  // Check often enough that the lid moves at most a tenth of the smallest radius between checks.
  const double check_time = std::min(spec.settle.check_every, 0.1 * spec.particles.r_lo / c.speed);
  const std::int64_t check = std::max<std::int64_t>(1, std::llround(check_time / dt));
  const double lowest = g.floor_z() + 4.0 * spec.particles.r_hi;
  result.done = true;
  while (true) {
    result.steps += sim.run(check);
    if (!sim.status().stable) break;
    const double lid_z = lid_start - c.speed * sim.system().time;
    result.lid_density = mass / (area * (lid_z - g.floor_z()));
    result.lid_pressure = std::max(0.0, sim.system().walls[lid_index].force.z()) / area;
    if (result.lid_density >= c.bulk_density) {
      result.target_reached = true;
      break;
    }
    if (result.lid_pressure >= c.max_pressure || lid_z <= lowest) break;
  }
  status = sim.status();
  System out = sim.system();
  out.walls.erase(out.walls.begin() + lid_index);
  out.time = 0.0;
  out.step = 0;
  return out;
}

}  // namespace demcal
