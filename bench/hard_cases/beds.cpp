// The bed cases of hard_cases.hpp: the tool through a bed, the polydisperse bed, the lid surcharge.
#include <algorithm>
#include <cmath>
#include <memory>

#include "bench/hard_cases/energy.hpp"
#include "bench/hard_cases/hard_cases.hpp"
#include "bench/hard_cases/systems.hpp"
#include "kernel/contact/models.hpp"
#include "kernel/geometry/triangle_mesh.hpp"
#include "kernel/scenes/scene_parts.hpp"

namespace demcal::hard_cases {

ToolCase tool_through_bed(Size size, const std::string& cache_dir) {
  const double r = 0.0005;
  const bool full = size == Size::full;
  const double side_x = full ? 0.036 : 0.03, side_y = full ? 0.018 : 0.012;
  System base = soil_system();
  add_box_walls(base, side_x, side_y);
  const auto soup = full ? box_soup(Vec3(0.004, 0.5 * side_y - 0.004, 0.001), Vec3(0.006, 0.5 * side_y + 0.004, 0.03))
                         : box_soup(Vec3(0.001, 0.004, 0.001), Vec3(0.001, 0.004, 0.001) + Vec3::Constant(0.004), 2);
  base.walls.push_back(
      mesh_wall("tool", std::make_shared<geometry::TriangleMesh>(geometry::TriangleMesh::from_triangles(soup)), 0));
  BedSpec spec;
  spec.particles.r_lo = spec.particles.r_hi = r;
  spec.particles.count = full ? 6000 : 1400;
  spec.region.hi = Vec3(side_x, side_y, 1.0);
  spec.cache_dir = cache_dir;
  resolve_bed_time_step("tool_through_bed", TimeStepSpec{}, spec, base);
  ToolCase c{prepare_bed(base, spec), 2.5, full ? 0.015 : 0.02};
  c.bed.system.walls.back().wall.motion.velocity = Vec3(c.speed, 0.0, 0.0);
  return c;
}

ToolRun drive_tool(Simulation& sim, const ToolCase& c) {
  const std::int64_t steps = std::llround(c.travel / c.speed / sim.system().settings.time_step);
  double draft_sum = 0.0;
  ToolRun out;
  for (; out.steps < steps && sim.step(); ++out.steps) {
    draft_sum -= sim.system().walls.back().force.x();
    if (out.steps % 50 == 0) {
      out.max_speed = std::max(out.max_speed, sim.system().particles.velocity.colwise().norm().maxCoeff());
      out.peak_kinetic = std::max(out.peak_kinetic, sim.kinetic_energy());
      out.finite = out.finite && state_finite(sim.system());
    }
  }
  out.mean_draft = draft_sum / std::max<double>(1.0, double(out.steps));
  return out;
}

BoxedBed polydisperse_bed(Size size, const std::string& cache_dir) {
  const double side = size == Size::full ? 0.06 : 0.035;
  System base = soil_system();
  add_box_walls(base, side, side);
  BedSpec spec;
  spec.particles.sizes = {{0.001, 0.001, 0.25}, {0.005, 0.005, 0.75}};
  spec.particles.r_lo = 0.001;
  spec.particles.r_hi = 0.005;
  spec.particles.count = size == Size::full ? 4000 : 130;
  spec.region.hi = Vec3(side, side, 1.0);
  spec.cache_dir = cache_dir;
  resolve_bed_time_step("polydisperse_bed", TimeStepSpec{}, spec, base);
  return {prepare_bed(base, spec), side};
}

SurchargeCase surcharge_lid_bed() {
  const double p = 1250.0 / (0.45 * 0.143), side = 0.04;
  const Material soil{"soil", 2600.0, 30e6, 0.3};
  Interaction in;
  in.set(contact::param::restitution, 0.3);
  in.set(contact::param::friction, 0.5);
  System base = one_material(soil, in,
                             contact::combination<contact::normal::Hertz, contact::tangential::Mindlin,
                                                  contact::adhesion::None, contact::rolling::None>(),
                             Vec3(0, 0, -9.81));
  add_box_walls(base, side, side);
  BedSpec spec;
  spec.particles.r_lo = spec.particles.r_hi = 0.002;
  spec.particles.count = 300;
  spec.region.hi = Vec3(side, side, 1.0);
  spec.cache_dir.clear();
  spec.compaction.bulk_density = 2600.0;  // unreachable: the lid stops at the pressure
  spec.compaction.max_pressure = p;
  spec.compaction.speed = 0.02;
  resolve_bed_time_step("surcharge_lid_bed", TimeStepSpec{}, spec, base);
  return {prepare_bed(base, spec), p};
}

}  // namespace demcal::hard_cases
