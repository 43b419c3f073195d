#include "kernel/scenes/penetration.hpp"

#include <cmath>
#include <fstream>

#include "kernel/common/input_error.hpp"
#include "kernel/io/vtk_writer.hpp"

namespace demcal {

using nlohmann::json;

geometry::TriangleMesh cone_penetrometer_mesh(double base_diameter, double shaft_diameter, double shaft_length,
                                              double included_angle_deg, int segments) {
  const double R = 0.5 * base_diameter, Rs = 0.5 * shaft_diameter;
  const double L = R / std::tan(0.5 * included_angle_deg * M_PI / 180.0);
  const double top = L + shaft_length;
  auto ring = [&](double radius, double z, int k) {
    const double a = 2.0 * M_PI * k / segments;
    return Vec3(radius * std::cos(a), radius * std::sin(a), z);
  };
  std::vector<std::array<Vec3, 3>> soup;
  const Vec3 apex = Vec3::Zero(), cap = Vec3(0, 0, top);
  for (int k = 0; k < segments; ++k) {
    const Vec3 b0 = ring(R, L, k), b1 = ring(R, L, k + 1);
    const Vec3 s0 = ring(Rs, L, k), s1 = ring(Rs, L, k + 1);
    const Vec3 t0 = ring(Rs, top, k), t1 = ring(Rs, top, k + 1);
    soup.push_back({apex, b1, b0});  // cone flank
    soup.push_back({b0, b1, s1});    // shoulder from the cone base to the shaft, facing up
    soup.push_back({b0, s1, s0});
    soup.push_back({s0, s1, t1});    // shaft
    soup.push_back({s0, t1, t0});
    soup.push_back({cap, t0, t1});   // top cap
  }
  return geometry::TriangleMesh::from_triangles(soup);
}

PenetrationScene read_penetration(const json& root, const std::string& file) {
  JsonReader r(file);
  PenetrationScene sc;
  sc.file = file;
  const SceneCommon common = read_bed_scene_into(sc, r, root, false, {"cone", "container", "speed", "max_depth", "window", "sample_depth", "output"});
  const int mat = sc.bed.particles.material;
  const double d = sc.bed.particles.mean_diameter();
  const json empty = json::object();

  const json* cone = r.member(root, "", "cone", json::value_t::object, false);
  const json& cj = cone ? *cone : empty;
  r.known_keys(cj, "/cone", {"base_diameter", "shaft_diameter", "material"});
  sc.base_diameter = r.positive(cj, "/cone", "base_diameter", 0.02027);
  // ASABE S313 shafts: 15.88 mm for the 20.27 mm cone, 9.53 mm for the 12.83 mm one.
  const double default_shaft = std::abs(sc.base_diameter - 0.01283) < 1e-5 ? 0.00953
                               : std::abs(sc.base_diameter - 0.02027) < 1e-5 ? 0.01588
                                                                              : 0.78 * sc.base_diameter;
  sc.shaft_diameter = r.positive(cj, "/cone", "shaft_diameter", default_shaft);
  if (sc.shaft_diameter > sc.base_diameter) r.error("/cone/shaft_diameter", "must not exceed the base diameter");
  sc.tool_material = material_named(r, cj, "/cone", "material", sc.base.materials, mat);
  sc.cone_length = 0.5 * sc.base_diameter / std::tan(15.0 * M_PI / 180.0);

  sc.speed = r.positive(root, "", "speed", 0.03);
  sc.max_depth = r.positive(root, "", "max_depth", sc.base_diameter);
  sc.sample_depth = r.positive(root, "", "sample_depth", 0.25 * d);
  sc.window_lo = 0.0;
  sc.window_hi = sc.max_depth;
  if (root.contains("window")) {
    const json& w = root["window"];
    if (!w.is_array() || w.size() != 2 || !w[0].is_number() || !w[1].is_number() ||
        !(w[0].get<double>() < w[1].get<double>()) || w[0].get<double>() < -sc.cone_length)
      r.error("/window", "expected [lo, hi] cone-base depths [m] with lo < hi, got " + w.dump());
    else {
      sc.window_lo = w[0].get<double>();
      sc.window_hi = w[1].get<double>();
    }
  }

  const json& kj = r.object_or_empty(root, "", "container");
  r.known_keys(kj, "/container", {"diameter", "material"});
  const double diameter = r.positive(kj, "/container", "diameter", std::max(4.0 * sc.base_diameter, sc.base_diameter + 12.0 * d));
  const int wall_mat = material_named(r, kj, "/container", "material", sc.base.materials, mat);
  if (sc.bed.particles.count == 0 && sc.bed.particles.fill_height == 0.0)
    sc.bed.particles.fill_height = sc.cone_length + sc.max_depth + 6.0 * d;
  sc.output = read_scene_output(r, root, true);
  if (!(common.gravity.z() < 0.0)) r.error("/gravity", "the penetration test needs gravity along -z");
  require_interactions(r, sc.base.materials, mat, {sc.tool_material, wall_mat});
  r.throw_if_errors();

  const double Rc = 0.5 * diameter;
  const double fill = sc.bed.particles.fill_height > 0.0 ? sc.bed.particles.fill_height : diameter;
  sc.bed.region.lo = Vec3(-Rc, -Rc, 0.0);
  sc.bed.region.hi = Vec3(Rc, Rc, 2.5 * fill);
  sc.bed.region.clip_radius = Rc;
  // Tall enough for the loose inserted column, which stands taller than the settled bed.
  const double wall_length = std::max(2.5 * fill, inserted_height(sc.bed) + d);
  sc.base.walls.push_back(plane_wall("floor", Vec3::Zero(), Vec3::UnitZ(), wall_mat));
  sc.base.walls.push_back(cylinder_wall("container", Vec3::Zero(), Vec3::UnitZ(), Rc, wall_length, wall_mat));
  sc.critical_time_step = resolve_bed_time_step(file, common.time_step, sc.bed, sc.base).critical;
  return sc;
}

std::vector<std::string> penetration_measurement_names() {
  return {"cone_index_kPa", "max_force",    "window_points", "base_area",
          "cone_length",    "bulk_density", "porosity",      "surface_height"};
}

namespace {

// One point of the force-depth curve: the sample's mean force at its mid-travel depths [m], [N].
struct CurvePoint {
  double apex_depth, base_depth, force;
};

// The apex's start height: clear of every particle (the surface is a mean, single spheres stand above
// it), and at least one diameter above the mean surface, so the curve begins with no contact.
double apex_start_height(const Bed& bed, double d) {
  const double surface = bed.metrics.surface_height;
  double highest = surface;
  for (int i = 0; i < bed.system.particles.size(); ++i)
    highest = std::max(highest, bed.system.particles.position(2, i) + bed.system.particles.radius[i]);
  return std::max(surface + d, highest + 0.25 * d);
}

// The settled bed with the cone added as its last wall, apex at `apex_start`, moving down at the speed.
System with_cone(const PenetrationScene& sc, const Bed& bed, double apex_start) {
  const double d = sc.bed.particles.mean_diameter();
  auto mesh = cone_penetrometer_mesh(sc.base_diameter, sc.shaft_diameter, sc.max_depth + 4.0 * d);
  for (Vec3& v : mesh.vertices) v.z() += apex_start;
  mesh = geometry::TriangleMesh::from_triangles([&] {
    std::vector<std::array<Vec3, 3>> soup;
    for (const auto& t : mesh.triangles) soup.push_back({mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]});
    return soup;
  }());
  System s = bed.system;
  s.walls.push_back(mesh_wall("cone", std::make_shared<geometry::TriangleMesh>(std::move(mesh)), sc.tool_material));
  s.walls.back().wall.motion.velocity = Vec3(0.0, 0.0, -sc.speed);
  return s;
}

// Pushes the cone (wall `cone`) until its base is max_depth below the surface, averaging the force's z
// component over every sample_depth of travel.
std::vector<CurvePoint> push_cone(Simulation& sim, const PenetrationScene& sc, int cone, double apex_start,
                                  double surface, VtkSeries* vtk) {
  const double dt = sim.system().settings.time_step;
  const std::int64_t per_sample = std::max<std::int64_t>(1, std::llround(sc.sample_depth / (sc.speed * dt)));
  const double travel = (apex_start - surface) + sc.cone_length + sc.max_depth;
  const std::int64_t total = std::llround(std::ceil(travel / (sc.speed * dt)));
  std::vector<CurvePoint> curve;
  double f_sum = 0.0;
  std::int64_t in_sample = 0;
  while (sim.system().step < total && sim.step()) {
    f_sum += sim.system().walls[cone].force.z();
    if (vtk && sim.system().step % sc.output.vtk_every == 0) vtk->write_frame(sim.system());
    if (++in_sample < per_sample && sim.system().step < total) continue;
    // The sample's mid-travel depth: the cone moved speed * dt per step.
    const double apex_z = apex_start - sc.speed * (sim.system().time - 0.5 * in_sample * dt);
    const double apex_depth = surface - apex_z;
    curve.push_back({apex_depth, apex_depth - sc.cone_length, f_sum / in_sample});
    f_sum = 0.0;
    in_sample = 0;
  }
  return curve;
}

// The "measurements" of the curve (penetration_measurement_names, and the window); `window_n` is the
// count of curve points in the cone-base depth window.
json penetration_measurements(const PenetrationScene& sc, const Bed& bed, const std::vector<CurvePoint>& curve,
                              int& window_n) {
  const double area = 0.25 * M_PI * sc.base_diameter * sc.base_diameter;
  double window_sum = 0.0, max_force = 0.0;
  window_n = 0;
  for (const CurvePoint& p : curve) {
    max_force = std::max(max_force, p.force);
    if (p.base_depth >= sc.window_lo && p.base_depth <= sc.window_hi) {
      window_sum += p.force;
      ++window_n;
    }
  }
  json m;
  m["cone_index_kPa"] = window_n > 0 ? window_sum / window_n / area / 1000.0 : 0.0;
  m["max_force"] = max_force;
  m["window_points"] = window_n;
  m["window"] = {sc.window_lo, sc.window_hi};
  m["base_area"] = area;
  m["cone_length"] = sc.cone_length;
  m["bulk_density"] = bed.metrics.bulk_density;
  m["porosity"] = bed.metrics.porosity;
  m["surface_height"] = bed.metrics.surface_height;
  return m;
}

// The curve as rows ("curve") and as arrays for campaigns to store with the trial ("series").
void add_curve(json& out, const std::vector<CurvePoint>& curve) {
  json jc = json::array();
  for (const CurvePoint& p : curve) jc.push_back({p.apex_depth, p.base_depth, p.force});
  out["curve"] = {{"columns", {"apex_depth", "base_depth", "force_z"}}, {"points", jc}};
  json depth = json::array(), force = json::array();
  for (const CurvePoint& p : curve) {
    depth.push_back(p.base_depth);
    force.push_back(p.force);
  }
  out["series"]["force_depth"] = {{"base_depth", depth}, {"force_z", force}};
}

void write_curve_csv(const std::string& path, const std::vector<CurvePoint>& curve) {
  std::ofstream csv(path);
  if (!csv) throw InputError(path + ": cannot write the force-depth curve");
  csv.precision(10);
  csv << "apex_depth_m,base_depth_m,force_z_N\n";
  for (const CurvePoint& p : curve) csv << p.apex_depth << ',' << p.base_depth << ',' << p.force << '\n';
}

}  // namespace

json run_penetration(const PenetrationScene& sc) {
  const WallClock clock = start_scene_run(sc.threads);
  auto [bed, out, bed_unstable] = start_bed_scene("penetration", sc.base, sc.critical_time_step, sc.bed, clock);
  if (bed_unstable) return out;
  const double surface = bed.metrics.surface_height;
  const double apex_start = apex_start_height(bed, sc.bed.particles.mean_diameter());
  System s = with_cone(sc, bed, apex_start);
  const int cone = int(s.walls.size()) - 1;
  Simulation sim(std::move(s));
  std::unique_ptr<VtkSeries> vtk;
  if (!sc.output.vtk_dir.empty()) vtk = std::make_unique<VtkSeries>(sc.output.vtk_dir);
  if (vtk) vtk->write_frame(sim.system());
  const std::vector<CurvePoint> curve = push_cone(sim, sc, cone, apex_start, surface, vtk.get());
  int window_n = 0;
  out["measurements"] = penetration_measurements(sc, bed, curve, window_n);
  add_curve(out, curve);
  if (!sc.output.csv.empty()) write_curve_csv(sc.output.csv, curve);
  if (!sim.status().stable) {
    out["status"] = "unstable";
    out["reason"] = sim.status().reason;
  } else if (window_n == 0) {
    out["status"] = "no_window";
    out["reason"] = "no force sample in the cone-base depth window";
  } else {
    out["status"] = "complete";
  }
  if (vtk) out["vtk"] = {{"dir", vtk->directory()}, {"frames", vtk->frames()}};
  out["cost"] = cost_json(clock.seconds(), bed.settle_steps + sim.system().step, sim.system().particles.size());
  return out;
}

}  // namespace demcal
