#include "kernel/scenes/confined_compression.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "kernel/common/input_error.hpp"
#include "kernel/scenes/lid_servo.hpp"

namespace demcal {

using nlohmann::json;

namespace {

const std::vector<double> kDefaultLoads{3e3, 10e3, 25e3, 50e3};  // [Pa]

// The loading steps below the largest, largest first.
std::vector<double> default_unloads(const std::vector<double>& loads) {
  std::vector<double> u(loads.begin(), loads.end());
  if (!u.empty()) u.pop_back();
  std::reverse(u.begin(), u.end());
  return u;
}

// A list of stresses [Pa] at `key`, each > 0, strictly increasing (or decreasing).
std::vector<double> read_stresses(JsonReader& r, const json& root, const std::string& key, bool increasing,
                                  const std::vector<double>& fallback) {
  const json* list = r.member(root, "", key, json::value_t::array, false);
  if (!list) return fallback;
  std::vector<double> out;
  for (size_t k = 0; k < list->size(); ++k) {
    const json& v = (*list)[k];
    const std::string path = "/" + key + "/" + std::to_string(k);
    if (!v.is_number() || !(v.get<double>() > 0.0) || !std::isfinite(v.get<double>())) {
      r.error(path, "expected a stress > 0 [Pa], got " + v.dump());
      continue;
    }
    const double x = v.get<double>();
    if (!out.empty() && (increasing ? !(x > out.back()) : !(x < out.back())))
      r.error(path, std::string("expected stresses in ") + (increasing ? "increasing" : "decreasing") +
                        " order, got " + v.dump() + " after " + json(out.back()).dump());
    out.push_back(x);
  }
  return out;
}

size_t listed(const json& scene, const std::string& key, size_t fallback) {
  const auto it = scene.find(key);
  return it != scene.end() && it->is_array() ? it->size() : fallback;
}

}  // namespace

ConfinedCompressionScene read_confined_compression(const json& root, const std::string& file) {
  JsonReader r(file);
  ConfinedCompressionScene sc;
  sc.file = file;
  const SceneCommon common = read_bed_scene_into(sc, r, root, true, {"container", "load_stresses", "unload_stresses", "servo", "output"});
  const int mat = sc.bed.particles.material;
  const double d = sc.bed.particles.mean_diameter();
  sc.particle_density = sc.base.materials.material(mat).density;
  const json& cj = r.object_or_empty(root, "", "container");
  r.known_keys(cj, "/container", {"diameter", "height", "material", "lid_material"});
  sc.diameter = r.positive(cj, "/container", "diameter", 20.0 * d);
  sc.height = r.positive(cj, "/container", "height", sc.diameter / 2.5);
  const int wall_mat = material_named(r, cj, "/container", "material", sc.base.materials, mat);
  sc.lid_material = material_named(r, cj, "/container", "lid_material", sc.base.materials, wall_mat);
  if (sc.diameter < 6.0 * d)
    r.error("/container/diameter", "must be at least 6 particle diameters (" + std::to_string(6.0 * d) + " m), got " +
                                       std::to_string(sc.diameter));
  sc.load_stresses = read_stresses(r, root, "load_stresses", true, kDefaultLoads);
  if (sc.load_stresses.size() < 2) r.error("/load_stresses", "expected at least two loading steps");
  sc.unload_stresses = read_stresses(r, root, "unload_stresses", false, default_unloads(sc.load_stresses));
  if (sc.unload_stresses.empty()) r.error("/unload_stresses", "expected at least one unloading step");
  if (r.ok() && !sc.unload_stresses.empty() && !sc.load_stresses.empty() &&
      !(sc.unload_stresses.front() < sc.load_stresses.back()))
    r.error("/unload_stresses/0", "must be below the largest load (" + json(sc.load_stresses.back()).dump() + " Pa), got " +
                                      json(sc.unload_stresses.front()).dump());
  if (const json* s = r.member(root, "", "servo", json::value_t::object, false)) {
    r.known_keys(*s, "/servo", {"fraction", "tolerance", "max_speed", "max_time"});
    sc.servo_fraction = r.in_range(*s, "/servo", "fraction", 0.0, 1.0, true, false, sc.servo_fraction);
    sc.servo_tolerance = r.in_range(*s, "/servo", "tolerance", 0.0, 0.5, true, false, sc.servo_tolerance);
    sc.servo_max_speed = r.positive(*s, "/servo", "max_speed", sc.servo_max_speed);
    sc.step_max_time = r.positive(*s, "/servo", "max_time", sc.step_max_time);
  }
  sc.output = read_scene_output(r, root, true);
  if (!(common.gravity.z() < 0.0)) r.error("/gravity", "the confined compression test needs gravity along -z");
  require_interactions(r, sc.base.materials, mat, {wall_mat, sc.lid_material});
  r.throw_if_errors();

  const double R = 0.5 * sc.diameter;
  if (sc.bed.particles.count == 0 && sc.bed.particles.fill_height == 0.0) sc.bed.particles.fill_height = sc.height;
  const double fill = sc.bed.particles.fill_height > 0.0 ? sc.bed.particles.fill_height : sc.height;
  sc.bed.region.lo = Vec3(-R, -R, 0.0);
  sc.bed.region.hi = Vec3(R, R, 2.5 * fill);
  sc.bed.region.clip_radius = R;
  const double wall_length = std::max(2.5 * fill, inserted_height(sc.bed) + d);
  sc.base.walls.push_back(plane_wall("floor", Vec3::Zero(), Vec3::UnitZ(), wall_mat));
  sc.base.walls.push_back(cylinder_wall("ring", Vec3::Zero(), Vec3::UnitZ(), R, wall_length, wall_mat));
  sc.critical_time_step = resolve_bed_time_step(file, common.time_step, sc.bed, sc.base).critical;
  return sc;
}

std::vector<std::string> confined_compression_measurement_names(const json& scene) {
  std::vector<std::string> names{"compression_index", "swelling_index",        "loading_modulus",
                                 "unloading_modulus", "bulk_density_at_max_stress", "bulk_density",
                                 "porosity"};
  const size_t loads = listed(scene, "load_stresses", kDefaultLoads.size());
  const size_t steps = loads + listed(scene, "unload_stresses", loads > 0 ? loads - 1 : 0);
  for (size_t k = 1; k <= steps; ++k)
    for (const char* m : {"stress", "bulk_density", "void_ratio", "strain", "settle_time"})
      names.push_back("steps." + std::to_string(k) + "." + m);
  return names;
}

namespace {

struct OedometerStep {
  double target = 0.0, stress = 0.0;  // [Pa]
  double height = 0.0;                // lid above the floor [m]
  double bulk_density = 0.0, void_ratio = 0.0, strain = 0.0;
  double settle_time = 0.0;           // [s] simulated
  bool settled = false, loading = true;
};

// Least-squares slope of y against x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = double(x.size());
  double mx = 0.0, my = 0.0;
  for (size_t k = 0; k < x.size(); ++k) mx += x[k], my += y[k];
  mx /= n;
  my /= n;
  double sxx = 0.0, sxy = 0.0;
  for (size_t k = 0; k < x.size(); ++k) sxx += (x[k] - mx) * (x[k] - mx), sxy += (x[k] - mx) * (y[k] - my);
  return sxx > 0.0 ? sxy / sxx : 0.0;
}

void write_steps_csv(const std::string& path, const std::vector<OedometerStep>& steps) {
  std::ofstream csv(path);
  if (!csv) throw InputError(path + ": cannot write the compression steps");
  csv.precision(10);
  csv << "target_Pa,stress_Pa,height_m,bulk_density_kg_m3,void_ratio,strain\n";
  for (const OedometerStep& s : steps)
    csv << s.target << ',' << s.stress << ',' << s.height << ',' << s.bulk_density << ',' << s.void_ratio << ','
        << s.strain << '\n';
}

}  // namespace

json run_confined_compression(const ConfinedCompressionScene& sc) {
  const WallClock clock = start_scene_run(sc.threads);
  auto [bed, out, bed_unstable] = start_bed_scene("confined_compression", sc.base, sc.critical_time_step, sc.bed, clock);
  out["container"] = {{"diameter", sc.diameter}, {"height", sc.height}};
  if (bed_unstable) return out;
  const double d = sc.bed.particles.mean_diameter();
  const double R = 0.5 * sc.diameter, area = M_PI * R * R;
  System s = bed.system;
  double top = 0.0, mass = 0.0;
  for (int i = 0; i < s.particles.size(); ++i) {
    top = std::max(top, s.particles.position(2, i) + s.particles.radius[i]);
    mass += s.particles.mass[i];
  }
  const double lid_start = top + 0.1 * sc.bed.particles.r_lo;
  s.walls.push_back(plane_wall("lid", Vec3(0.0, 0.0, lid_start), -Vec3::UnitZ(), sc.lid_material));
  s.walls.back().wall.motion.pivot = Vec3(0.0, 0.0, lid_start);
  s.walls.back().wall.motion.velocity = Vec3(0.0, 0.0, -sc.servo_max_speed);
  const int lid = int(s.walls.size()) - 1;
  Simulation sim(std::move(s));
  const double dt = sim.system().settings.time_step;
  const std::int64_t per_check = std::max<std::int64_t>(20, std::llround(0.1 * d / sc.servo_max_speed / dt));

  std::vector<OedometerStep> steps;
  std::vector<std::pair<double, bool>> plan;
  for (double x : sc.load_stresses) plan.push_back({x, true});
  for (double x : sc.unload_stresses) plan.push_back({x, false});
  bool all_settled = true;
  for (const auto& [target, loading] : plan) {
    const LidServo servo{target * area, sc.servo_fraction, sc.servo_max_speed, 4.0 * sc.servo_max_speed};
    const double start = sim.system().time;
    const LidHold h = hold_lid(sim, lid, servo, per_check, sc.servo_tolerance, 5e-3 * d, start + sc.step_max_time);
    if (!sim.status().stable) break;
    OedometerStep st;
    st.target = target;
    st.loading = loading;
    st.settled = h.settled;
    st.settle_time = sim.system().time - start;
    st.stress = h.mean_force / area;
    st.height = h.mean_height;
    st.bulk_density = mass / (area * h.mean_height);
    st.void_ratio = sc.particle_density / st.bulk_density - 1.0;
    st.strain = steps.empty() ? 0.0 : 1.0 - st.height / steps.front().height;
    all_settled = all_settled && h.settled;
    steps.push_back(st);
  }
  json m, sj = json::object();
  for (size_t k = 0; k < steps.size(); ++k)
    sj[std::to_string(k + 1)] = {{"stress", steps[k].stress}, {"bulk_density", steps[k].bulk_density},
                                 {"void_ratio", steps[k].void_ratio}, {"strain", steps[k].strain},
                                 {"settle_time", steps[k].settle_time}};
  m["steps"] = sj;
  const size_t n_load = sc.load_stresses.size();
  if (steps.size() == plan.size()) {
    std::vector<double> ls, le, us, ue;
    for (size_t k = 0; k < steps.size(); ++k) {
      if (k < n_load) ls.push_back(std::log10(steps[k].stress)), le.push_back(steps[k].void_ratio);
      if (k + 1 >= n_load) us.push_back(std::log10(steps[k].stress)), ue.push_back(steps[k].void_ratio);
    }
    m["compression_index"] = -slope(ls, le);
    m["swelling_index"] = -slope(us, ue);
    const OedometerStep &a = steps[n_load - 2], &b = steps[n_load - 1], &c = steps[n_load];
    m["loading_modulus"] = (b.stress - a.stress) / (b.strain - a.strain);
    m["unloading_modulus"] = (b.stress - c.stress) / (b.strain - c.strain);
    m["bulk_density_at_max_stress"] = b.bulk_density;
  }
  m["bulk_density"] = bed.metrics.bulk_density;
  m["porosity"] = bed.metrics.porosity;
  out["measurements"] = m;
  json stress = json::array(), density = json::array();
  for (const OedometerStep& st : steps) stress.push_back(st.stress), density.push_back(st.bulk_density);
  out["series"]["compression"] = {{"stress", stress}, {"bulk_density", density}};
  if (!sc.output.csv.empty()) write_steps_csv(sc.output.csv, steps);
  if (!sim.status().stable) {
    out["status"] = "unstable";
    out["reason"] = sim.status().reason;
  } else if (!all_settled) {
    out["status"] = "not_settled";
    out["reason"] = "a step's lid stress or height did not settle within the servo's max_time; the steps are still reported";
  } else {
    out["status"] = "complete";
  }
  out["cost"] = cost_json(clock.seconds(), bed.settle_steps + sim.system().step, sim.system().particles.size());
  out["cost"]["compression_steps"] = sim.system().step;
  return out;
}

}  // namespace demcal
