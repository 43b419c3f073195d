#include "kernel/scenes/angle_of_repose.hpp"

#include <cmath>

#include "kernel/io/vtk_writer.hpp"
#include "kernel/scenes/particle_budget.hpp"

namespace demcal {

using nlohmann::json;

namespace {

// Fixed spheres of radius r on a square lattice (pitch a hair over 2 r, so they do not touch) over a disk.
void add_rough_base(System& s, int material, double r, double disk_radius) {
  const double pitch = 2.0 * r * 1.001;
  const int n = int(disk_radius / pitch);
  const double density = s.materials.material(material).density;
  for (int iy = -n; iy <= n; ++iy)
    for (int ix = -n; ix <= n; ++ix) {
      const double x = ix * pitch, y = iy * pitch;
      if (std::hypot(x, y) > disk_radius) continue;
      s.particles.add_sphere(Vec3(x, y, r), Vec3::Zero(), Vec3::Zero(), r, density, material, true);
    }
}

// Kinetic and potential energy (above base_z) of the mobile spheres over the base disk [J].
void heap_energies(const System& s, int first_mobile, double base_z, double base_radius, double& ke, double& pe) {
  const ParticleStore& P = s.particles;
  const double g = -s.settings.gravity.z();
  ke = pe = 0.0;
  for (int i = 0; i < P.size(); ++i) {
    if (P.id[i] < first_mobile || std::hypot(P.position(0, i), P.position(1, i)) > base_radius) continue;
    ke += 0.5 * P.mass[i] * P.velocity.col(i).squaredNorm() + 0.5 * P.inertia[i] * P.angular_velocity.col(i).squaredNorm();
    pe += P.mass[i] * g * std::max(0.0, P.position(2, i) - base_z);
  }
}

double highest_top(const System& s, int first_mobile) {
  const ParticleStore& P = s.particles;
  double top = -1e300;
  for (int i = 0; i < P.size(); ++i)
    if (P.id[i] >= first_mobile) top = std::max(top, P.position(2, i) + P.radius[i]);
  return top;
}

}  // namespace

AngleOfReposeScene read_angle_of_repose(const json& root, const std::string& file) {
  JsonReader r(file);
  AngleOfReposeScene sc;
  sc.file = file;
  const SceneCommon common = read_bed_scene_into(sc, r, root, false, {"cylinder", "base", "rest", "fit", "output"});
  const int mat = sc.bed.particles.material;
  const double d = sc.bed.particles.mean_diameter();
  const double r_mean = 0.5 * d;

  const json empty = json::object();
  const json& c = r.object_or_empty(root, "", "cylinder");
  r.known_keys(c, "/cylinder", {"diameter", "height", "lift_speed", "material"});
  const double diameter = r.positive(c, "/cylinder", "diameter", 20.0 * d);
  if (sc.bed.particles.count == 0 && sc.bed.particles.fill_height == 0.0) sc.bed.particles.fill_height = diameter;
  const double fill = sc.bed.particles.fill_height > 0.0 ? sc.bed.particles.fill_height : diameter;
  const double height = r.positive(c, "/cylinder", "height", 1.5 * fill);
  sc.lift_speed = r.positive(c, "/cylinder", "lift_speed", 0.05);
  const int cyl_mat = material_named(r, c, "/cylinder", "material", sc.base.materials, mat);

  const json& bj = r.object_or_empty(root, "", "base");
  r.known_keys(bj, "/base", {"radius"});
  sc.base_radius = r.positive(bj, "/base", "radius", 1.5 * diameter);

  const json* rest = r.member(root, "", "rest", json::value_t::object, false);
  const json& rj = rest ? *rest : empty;
  r.known_keys(rj, "/rest", {"ke_fraction", "max_time"});
  sc.rest_ke_fraction = r.positive(rj, "/rest", "ke_fraction", 1e-4);
  sc.max_time = r.positive(rj, "/rest", "max_time", (height + d) / sc.lift_speed + 3.0);

  const json& fj = r.object_or_empty(root, "", "fit");
  r.known_keys(fj, "/fit", {"sectors", "band", "bin_width"});
  sc.fit.sectors = int(r.positive(fj, "/fit", "sectors", 8));
  sc.fit.bin_width = r.positive(fj, "/fit", "bin_width", d);
  if (fj.contains("band")) {
    const json& band = fj["band"];
    if (!band.is_array() || band.size() != 2 || !band[0].is_number() || !band[1].is_number() ||
        !(band[0].get<double>() >= 0.0 && band[0].get<double>() < band[1].get<double>() && band[1].get<double>() <= 1.0))
      r.error("/fit/band", "expected [lo, hi] fractions of the heap radius with 0 <= lo < hi <= 1, got " + band.dump());
    else {
      sc.fit.band_lo = band[0].get<double>();
      sc.fit.band_hi = band[1].get<double>();
    }
  }
  sc.output = read_scene_output(r, root, false);
  if (!(common.gravity.z() < 0.0)) r.error("/gravity", "the repose test needs gravity along -z");
  require_interactions(r, sc.base.materials, mat, {cyl_mat});
  r.throw_if_errors();

  // The base's fixed spheres: about pi (R / 2r)^2 of them, within the memory budget.
  spheres_within_budget(M_PI * std::pow(sc.base_radius / (2.0 * r_mean), 2), r.file(), "/base");
  add_rough_base(sc.base, mat, r_mean, sc.base_radius);
  // The cylinder starts at the top of the base spheres, so the fixed spheres never touch it.
  sc.base_z = 2.0 * r_mean;
  sc.base.walls.push_back(plane_wall("floor", Vec3::Zero(), Vec3::UnitZ(), mat));
  const double R = 0.5 * diameter;
  sc.bed.region.lo = Vec3(-R, -R, sc.base_z);
  sc.bed.region.hi = Vec3(R, R, sc.base_z + height);
  sc.bed.region.clip_radius = R;
  // The wall also holds the loose inserted column while it settles, which stands taller than the bed.
  const double wall_length = std::max(height, inserted_height(sc.bed) + d);
  sc.cylinder_wall = int(sc.base.walls.size());
  sc.base.walls.push_back(cylinder_wall("cylinder", Vec3(0, 0, sc.base_z), Vec3::UnitZ(), R, wall_length, cyl_mat));
  sc.fit.base_z = sc.base_z;
  sc.fit.toe_height = d;
  sc.critical_time_step = resolve_bed_time_step(file, common.time_step, sc.bed, sc.base).critical;
  return sc;
}

std::vector<std::string> angle_of_repose_measurement_names() {
  return {"repose_angle_deg", "repose_angle_std_deg", "heap_height", "heap_radius", "sectors_fitted",
          "lift_time",        "bulk_density",         "porosity"};
}

json run_angle_of_repose(const AngleOfReposeScene& sc) {
  const WallClock clock = start_scene_run(sc.threads);
  auto [bed, out, bed_unstable] = start_bed_scene("angle_of_repose", sc.base, sc.critical_time_step, sc.bed, clock);
  if (bed_unstable) return out;
  System s = bed.system;
  s.walls[sc.cylinder_wall].wall.motion.velocity = Vec3(0.0, 0.0, sc.lift_speed);
  Simulation sim(std::move(s));
  std::unique_ptr<VtkSeries> vtk;
  if (!sc.output.vtk_dir.empty()) vtk = std::make_unique<VtkSeries>(sc.output.vtk_dir);
  if (vtk) vtk->write_frame(sim.system());
  const double dt = sim.system().settings.time_step;
  const std::int64_t chunk = std::max<std::int64_t>(1, std::llround(sc.bed.settle.check_every / dt));
  const std::int64_t max_steps = std::llround(std::ceil(sc.max_time / dt));
  const double d = sc.bed.particles.mean_diameter();
  bool at_rest = false;
  while (sim.system().step < max_steps) {
    const std::int64_t n = std::min(chunk, max_steps - sim.system().step);
    for (std::int64_t k = 0; k < n; ++k) {
      if (!sim.step()) break;
      if (vtk && sim.system().step % sc.output.vtk_every == 0) vtk->write_frame(sim.system());
    }
    if (!sim.status().stable) break;
    const WallState& cw = sim.system().walls[sc.cylinder_wall];
    const double cylinder_bottom = cw.wall.point.z() + cw.pose.centre.z() - cw.wall.motion.pivot.z();
    if (cylinder_bottom < highest_top(sim.system(), bed.first_mobile) + d) continue;
    double ke = 0.0, pe = 0.0;
    heap_energies(sim.system(), bed.first_mobile, sc.base_z, sc.base_radius, ke, pe);
    if (ke < sc.rest_ke_fraction * pe) {
      at_rest = true;
      break;
    }
  }
  const System& fin = sim.system();
  std::vector<Vec3> tops;
  for (int i = 0; i < fin.particles.size(); ++i)
    if (fin.particles.id[i] >= bed.first_mobile)
      tops.push_back(fin.particles.position.col(i) + Vec3(0.0, 0.0, fin.particles.radius[i]));
  const SurfaceFit fit = fit_heap_surface(tops, sc.fit);

  json m;
  m["repose_angle_deg"] = fit.angle_deg;
  m["repose_angle_std_deg"] = fit.angle_std_deg;
  m["heap_height"] = fit.heap_height;
  m["heap_radius"] = fit.heap_radius;
  m["sectors_fitted"] = fit.sectors_fitted;
  m["sector_angles_deg"] = fit.sector_angles_deg;
  m["at_rest"] = at_rest;
  m["lift_time"] = fin.time;
  m["bulk_density"] = bed.metrics.bulk_density;
  m["porosity"] = bed.metrics.porosity;
  out["measurements"] = m;
  if (!sim.status().stable) {
    out["status"] = "unstable";
    out["reason"] = sim.status().reason;
  } else if (!fit.ok) {
    out["status"] = "no_heap";
    out["reason"] = "no flank to fit: fewer than " + std::to_string(sc.fit.min_points_per_sector) +
                    " surface particles in the fitted band of every sector (heap radius " + std::to_string(fit.heap_radius) +
                    " m, height " + std::to_string(fit.heap_height) + " m)";
  } else {
    out["status"] = "complete";
  }
  if (vtk) out["vtk"] = {{"dir", vtk->directory()}, {"frames", vtk->frames()}};
  out["cost"] = cost_json(clock.seconds(), bed.settle_steps + fin.step, fin.particles.size());
  return out;
}

}  // namespace demcal
