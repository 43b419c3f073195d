// A tool at 2.5 m/s (seed 000's top speed) through 1 mm spheres (seed 000's particle size): a blade
// 2 mm thick and 8 mm wide stands in a bin of 6000 spheres while they are poured and settled around
// it (about 8 mm deep), then moves 15 mm along x, stopping 15 mm short of the bin's end wall (at
// 25 mm the soil it pushes jams against that wall and the watchdog stops the run on overlap: a bin
// too short, not a kernel failure). The automatic step (20 % of Rayleigh, 5 us) lets the
// blade advance 13 um = 2.5 % of a radius per step. Must stay stable: the soil resists the blade
// (mean Rx > 0) and nothing is flung faster than 4 x the blade's speed (an elastic bounce off a
// moving wall gives at most 2 x; being squeezed between the blade and the floor can add to that).
#include <array>
#include <memory>

#include "bench/stress_cases.hpp"
#include "bench/stress_support.hpp"
#include "kernel/geometry/triangle_mesh.hpp"
#include "kernel/scenes/scene_parts.hpp"

namespace demcal::bench {

namespace {
// The 12 triangles of the box [lo, hi], wound outwards.
std::vector<std::array<Vec3, 3>> box_soup(const Vec3& lo, const Vec3& hi) {
  std::vector<std::array<Vec3, 3>> soup;
  const Vec3 centre = 0.5 * (lo + hi);
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      auto corner = [&](int i, int j) {
        Vec3 p = lo;
        p[axis] = side ? hi[axis] : lo[axis];
        p[u] = i ? hi[u] : lo[u];
        p[v] = j ? hi[v] : lo[v];
        return p;
      };
      auto add = [&](const Vec3& a, Vec3 b, Vec3 c) {
        if ((b - a).cross(c - a).dot(a - centre) < 0.0) std::swap(b, c);
        soup.push_back({a, b, c});
      };
      add(corner(0, 0), corner(1, 0), corner(1, 1));
      add(corner(0, 0), corner(1, 1), corner(0, 1));
    }
  return soup;
}
}  // namespace

StressResult stress_fast_tool(const StressOptions& options) {
  const double r = 0.0005, v_tool = 2.5;
  const double side_x = 0.036, side_y = 0.018;
  System base = soil_system();
  add_box_walls(base, side_x, side_y);
  auto blade = std::make_shared<geometry::TriangleMesh>(geometry::TriangleMesh::from_triangles(
      box_soup(Vec3(0.004, 0.5 * side_y - 0.004, 0.001), Vec3(0.006, 0.5 * side_y + 0.004, 0.03))));
  base.walls.push_back(mesh_wall("tool", blade, 0));
  BedSpec spec;
  spec.particles.r_lo = spec.particles.r_hi = r;
  spec.particles.count = 6000;
  spec.region.hi = Vec3(side_x, side_y, 1.0);
  resolve_bed_time_step("stress_tool", TimeStepSpec{}, spec, base);
  Bed bed = stress_bed(base, spec, options);
  bed.system.walls.back().wall.motion.velocity = Vec3(v_tool, 0.0, 0.0);
  Simulation sim(std::move(bed.system));
  const std::int64_t steps = std::llround(0.015 / v_tool / sim.system().settings.time_step);
  double draft_sum = 0.0, max_speed = 0.0, peak_ke = 0.0;
  bool finite = true;
  std::int64_t done = 0;
  for (; done < steps && sim.step(); ++done) {
    draft_sum -= sim.system().walls.back().force.x();
    if (done % 50 == 0) {
      max_speed = std::max(max_speed, sim.system().particles.velocity.colwise().norm().maxCoeff());
      peak_ke = std::max(peak_ke, sim.kinetic_energy());
      finite = finite && state_finite(sim.system());
    }
  }
  StressResult out;
  record_run(sim, done, out);
  const double bed_mass = sim.system().particles.mass.sum();
  out.energy_figure = peak_ke / (0.5 * bed_mass * v_tool * v_tool);
  out.energy_measure = "KE_peak / (M_bed v_tool^2 / 2)";
  const double mean_draft = draft_sum / std::max<double>(1.0, double(done));
  out.detail = "mean Rx " + format_number(mean_draft) + " N, fastest sphere " + format_number(max_speed / v_tool) +
               " x v_tool, step " + format_number(sim.system().settings.time_step) + " s";
  out.pass = sim.status().stable && finite && mean_draft > 0.0 && max_speed <= 4.0 * v_tool;
  return out;
}

}  // namespace demcal::bench
