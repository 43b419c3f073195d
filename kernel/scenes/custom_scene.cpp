#include "kernel/scenes/custom_scene.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>

#include <omp.h>

#include "kernel/common/input_error.hpp"
#include "kernel/contact/registry.hpp"
#include "kernel/geometry/stl_reader.hpp"
#include "kernel/io/vtk_writer.hpp"
#include "kernel/scenes/scene_parts.hpp"
#include "kernel/scenes/contact_episodes.hpp"
#include "kernel/sim/simulation.hpp"
#include "kernel/sim/time_step.hpp"
#include "kernel/contact/models.hpp"

namespace demcal {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

int material_ref(JsonReader& r, const json& obj, const std::string& path, const MaterialTable& table,
                 bool default_to_only) {
  if (!obj.contains("material") && default_to_only && table.size() == 1) return 0;
  const auto name = r.string(obj, path, "material");
  if (!name) return -1;
  const int idx = table.find(*name);
  if (idx < 0) {
    std::string known;
    for (const auto& n : table.names()) known += (known.empty() ? "" : ", ") + n;
    r.error(path + "/material", "unknown material '" + *name + "'; known: " + known);
  }
  return idx;
}

void read_particles(JsonReader& r, const json& root, const MaterialTable& table, bool discs, ParticleStore& P) {
  const json* list = r.member(root, "", "particles", json::value_t::array, !root.contains("clumps"));
  if (!list) return;
  for (size_t k = 0; k < list->size(); ++k) {
    const json& p = (*list)[k];
    const std::string path = "/particles/" + std::to_string(k);
    if (!p.is_object()) {
      r.error(path, "expected an object, got " + json_type_name(p));
      continue;
    }
    r.known_keys(p, path, {"material", "radius", "position", "velocity", "angular_velocity", "fixed"});
    const int mat = material_ref(r, p, path, table, true);
    const double radius = r.positive(p, path, "radius");
    const Vec3 x = r.vec3(p, path, "position");
    const Vec3 v = r.vec3(p, path, "velocity", Vec3::Zero());
    const Vec3 w = r.vec3(p, path, "angular_velocity", Vec3::Zero());
    const bool fixed = r.boolean(p, path, "fixed", false);
    if (discs && (x.z() != 0.0 || v.z() != 0.0 || w.x() != 0.0 || w.y() != 0.0))
      r.error(path, "2D discs live in the x-y plane: position and velocity need z = 0, angular_velocity x = y = 0");
    if (mat < 0) continue;
    if (discs) P.add_disc(x, v, w, radius, table.material(mat).density, mat, fixed);
    else P.add_sphere(x, v, w, radius, table.material(mat).density, mat, fixed);
  }
}

// "clumps": [{"template": "triangle3", "radius": r} | {"spheres": [{"position", "radius"}, ...]},
//             "material", "position" (centroid), "orientation" [w, x, y, z], "velocity", "angular_velocity"}]
void read_clumps(JsonReader& r, const json& root, const MaterialTable& table, System& s) {
  const json* list = r.member(root, "", "clumps", json::value_t::array, false);
  if (!list) return;
  for (size_t k = 0; k < list->size(); ++k) {
    const json& c = (*list)[k];
    const std::string path = "/clumps/" + std::to_string(k);
    r.known_keys(c, path, {"template", "radius", "spheres", "material", "position", "orientation", "velocity",
                           "angular_velocity"});
    const int mat = material_ref(r, c, path, table, true);
    ClumpShape shape;
    if (c.contains("template")) {
      const std::string name = r.string(c, path, "template").value_or("");
      const double radius = r.positive(c, path, "radius");
      try {
        shape = clump_template(name, radius);
      } catch (const std::invalid_argument& e) {
        r.error(path + "/template", e.what());
      }
    } else if (const json* spheres = r.member(c, path, "spheres", json::value_t::array, true)) {
      for (size_t m = 0; m < spheres->size(); ++m) {
        const std::string sp = path + "/spheres/" + std::to_string(m);
        shape.centres.push_back(r.vec3((*spheres)[m], sp, "position"));
        shape.radii.push_back(r.positive((*spheres)[m], sp, "radius"));
      }
      if (spheres->empty()) r.error(path + "/spheres", "expected at least one sphere");
    }
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    if (const json* o = r.member(c, path, "orientation", json::value_t::array, false)) {
      if (o->size() != 4 || !(*o)[0].is_number() || !(*o)[1].is_number() || !(*o)[2].is_number() || !(*o)[3].is_number())
        r.error(path + "/orientation", "expected a quaternion [w, x, y, z], got " + o->dump());
      else q = Eigen::Quaterniond((*o)[0].get<double>(), (*o)[1].get<double>(), (*o)[2].get<double>(), (*o)[3].get<double>());
      if (q.norm() == 0.0) r.error(path + "/orientation", "must be a non-zero quaternion");
    }
    const Vec3 x = r.vec3(c, path, "position");
    const Vec3 v = r.vec3(c, path, "velocity", Vec3::Zero());
    const Vec3 w = r.vec3(c, path, "angular_velocity", Vec3::Zero());
    if (mat >= 0 && !shape.centres.empty() && r.ok())
      add_clump(s.clumps, s.particles, shape, x, q.normalized(), v, w, table.material(mat).density, mat);
  }
}

// "velocity", "rotation" {"axis", "point", "angular_speed"}, and when the motion starts and how long it
// takes to reach full speed: "start_time", "ramp_time" [s] (the ramp's form: kernel/walls/wall.hpp).
void read_motion(JsonReader& r, const json& w, const std::string& path, WallMotion& m) {
  m.velocity = r.vec3(w, path, "velocity", Vec3::Zero());
  const double forever = std::numeric_limits<double>::infinity();
  m.start_time = r.in_range(w, path, "start_time", 0.0, forever, false, true, 0.0);
  m.ramp_time = r.in_range(w, path, "ramp_time", 0.0, forever, false, true, 0.0);
  const json* rot = r.member(w, path, "rotation", json::value_t::object, false);
  if (!rot) return;
  const std::string rp = path + "/rotation";
  r.known_keys(*rot, rp, {"axis", "point", "angular_speed"});
  const Vec3 axis = r.vec3(*rot, rp, "axis");
  if (axis.norm() == 0.0) r.error(rp + "/axis", "must be a non-zero vector");
  else m.axis = axis.normalized();
  m.pivot = r.vec3(*rot, rp, "point", Vec3::Zero());
  m.angular_speed = *r.number(*rot, rp, "angular_speed", 0.0);
}

void read_walls(JsonReader& r, const json& root, const MaterialTable& table, const fs::path& scene_dir,
                std::vector<WallState>& out) {
  const json* list = r.member(root, "", "walls", json::value_t::array, false);
  if (!list) return;
  std::set<std::string> names;
  for (size_t k = 0; k < list->size(); ++k) {
    const json& w = (*list)[k];
    const std::string path = "/walls/" + std::to_string(k);
    if (!w.is_object()) {
      r.error(path, "expected an object, got " + json_type_name(w));
      continue;
    }
    WallState ws;
    Wall& wall = ws.wall;
    wall.name = r.string(w, path, "name", "wall" + std::to_string(k)).value();
    if (!names.insert(wall.name).second) r.error(path + "/name", "duplicate wall name '" + wall.name + "'");
    const std::string type = r.string(w, path, "type").value_or("");
    wall.material = material_ref(r, w, path, table, true);
    read_motion(r, w, path, wall.motion);
    if (type == "plane") {
      r.known_keys(w, path, {"name", "type", "material", "point", "normal", "velocity", "rotation", "start_time", "ramp_time"});
      wall.kind = WallKind::Plane;
      wall.point = r.vec3(w, path, "point");
      const Vec3 n = r.vec3(w, path, "normal");
      if (n.norm() == 0.0) r.error(path + "/normal", "must be a non-zero vector");
      else wall.normal = n.normalized();
    } else if (type == "cylinder") {
      r.known_keys(w, path, {"name", "type", "material", "point", "axis", "radius", "length", "velocity", "rotation", "start_time", "ramp_time"});
      wall.kind = WallKind::Cylinder;
      wall.point = r.vec3(w, path, "point");
      const Vec3 a = r.vec3(w, path, "axis", Vec3::UnitZ());
      if (a.norm() == 0.0) r.error(path + "/axis", "must be a non-zero vector");
      else wall.axis_dir = a.normalized();
      wall.cyl_radius = r.positive(w, path, "radius");
      wall.length = r.positive(w, path, "length");
    } else if (type == "mesh") {
      r.known_keys(w, path, {"name", "type", "material", "stl", "scale", "translate", "velocity", "rotation", "start_time", "ramp_time"});
      wall.kind = WallKind::Mesh;
      const auto stl = r.string(w, path, "stl");
      const double scale = r.positive(w, path, "scale", 1.0);
      const Vec3 shift = r.vec3(w, path, "translate", Vec3::Zero());
      if (stl) {
        fs::path p(*stl);
        if (p.is_relative()) p = scene_dir / p;
        wall.stl_path = p.string();
        try {
          geometry::TriangleMesh mesh = geometry::read_stl(wall.stl_path, scale);
          for (Vec3& v : mesh.vertices) v += shift;
          mesh = geometry::TriangleMesh::from_triangles([&] {
            std::vector<std::array<Vec3, 3>> soup;
            for (const auto& t : mesh.triangles) soup.push_back({mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]});
            return soup;
          }());
          auto shared = std::make_shared<geometry::TriangleMesh>(std::move(mesh));
          wall.grid = std::make_shared<geometry::TriangleGrid>(*shared);
          wall.mesh = shared;
        } catch (const InputError& e) {
          r.error(path + "/stl", e.what());
        }
      }
    } else {
      r.error(path + "/type", "expected \"plane\", \"cylinder\" or \"mesh\", got \"" + type + "\"");
    }
    out.push_back(std::move(ws));
  }
}

OutputSpec read_output(JsonReader& r, const json& root) {
  OutputSpec o;
  const json* out = r.member(root, "", "output", json::value_t::object, false);
  if (!out) return o;
  r.known_keys(*out, "/output", {"vtk", "csv", "csv_every", "contacts"});
  if (const json* vtk = r.member(*out, "/output", "vtk", json::value_t::object, false)) {
    r.known_keys(*vtk, "/output/vtk", {"dir", "every"});
    o.vtk_dir = r.string(*vtk, "/output/vtk", "dir").value_or("");
    o.vtk_every = int(r.positive(*vtk, "/output/vtk", "every", 100));
  }
  if (out->contains("csv")) o.csv_path = r.string(*out, "/output", "csv").value_or("");
  o.csv_every = int(r.positive(*out, "/output", "csv_every", 100));
  o.contacts = r.boolean(*out, "/output", "contacts", true);
  return o;
}

// Every pair of materials that can meet needs an interaction.
void check_interactions(JsonReader& r, const System& s) {
  std::set<int> used;
  for (int m : s.particles.material) used.insert(m);
  std::set<std::pair<int, int>> needed;
  for (int a : used)
    for (int b : used) needed.insert({std::min(a, b), std::max(a, b)});
  for (const WallState& w : s.walls)
    if (w.wall.material >= 0)
      for (int a : used) needed.insert({std::min(a, w.wall.material), std::max(a, w.wall.material)});
  for (const auto& [a, b] : needed)
    if (!s.materials.has_interaction(a, b))
      r.error("/interactions", "no interaction between '" + s.materials.material(a).name + "' and '" +
                                   s.materials.material(b).name + "'; add {\"between\": [\"" +
                                   s.materials.material(a).name + "\", \"" + s.materials.material(b).name + "\"], ...}");
}

json vec_json(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

void write_csv_header(std::ofstream& csv, const System& s) {
  csv << "time,kinetic_energy,contacts";
  for (const WallState& w : s.walls)
    csv << ',' << w.wall.name << "_fx," << w.wall.name << "_fy," << w.wall.name << "_fz";
  csv << '\n';
}

void write_csv_row(std::ofstream& csv, const Simulation& sim) {
  const System& s = sim.system();
  int contacts = 0;
  for (auto t : s.pairs.touching) contacts += t;
  for (const WallState& w : s.walls)
    for (int a : w.candidates.active) contacts += a;
  csv << s.time << ',' << sim.kinetic_energy() << ',' << contacts;
  for (const WallState& w : s.walls) csv << ',' << w.force.x() << ',' << w.force.y() << ',' << w.force.z();
  csv << '\n';
}

}  // namespace

CustomScene read_custom_scene(const json& root, const std::string& file) {
  JsonReader r(file);
  CustomScene scene;
  scene.file = file;
  if (!root.is_object()) {
    r.error("", "expected a scene object, got " + json_type_name(root));
    r.throw_if_errors();
  }
  r.known_keys(root, "", {"test", "duration", "gravity", "time_step", "materials", "interactions", "model",
                          "particles", "clumps", "walls", "output", "watchdog", "neighbor_skin", "threads", "dimension"});
  SceneCommon common = read_common(r, root);
  scene.duration = r.positive(root, "", "duration");
  System& s = scene.system;
  s.materials = common.materials;
  s.model = common.model;
  s.settings.gravity = common.gravity;
  s.settings.watchdog = common.watchdog;
  s.settings.skin = common.skin;
  scene.threads = common.threads;
  scene.time_step = common.time_step;
  const double dimension = r.number(root, "", "dimension", 3.0).value_or(3.0);
  if (dimension != 2.0 && dimension != 3.0) r.error("/dimension", "expected 2 (plane-strain discs) or 3 (spheres)");
  s.settings.dimension = dimension == 2.0 ? 2 : 3;
  if (s.settings.dimension == 2 && r.ok()) {
    const std::string why = contact::invalid_in_2d_reason(s.model);
    if (!why.empty()) r.error("/model", why);
  }
  read_particles(r, root, s.materials, s.settings.dimension == 2, s.particles);
  if (s.settings.dimension == 2 && root.contains("clumps")) r.error("/clumps", "clumps are 3D; 2D scenes take discs");
  else read_clumps(r, root, s.materials, s);
  read_walls(r, root, s.materials, fs::path(file).parent_path(), s.walls);
  scene.output = read_output(r, root);
  if (r.ok()) check_interactions(r, s);
  if (r.ok() && s.particles.size() == 0) r.error("/particles", "expected at least one particle or clump");
  r.throw_if_errors();
  resolve_time_step(file, scene.time_step, s);
  return scene;
}

json run_custom_scene(CustomScene scene) {
  const WallClock clock = start_scene_run(scene.threads);
  const CriticalStep crit = critical_time_step(scene.system);
  Simulation sim(std::move(scene.system));
  const System& s = sim.system();
  const std::int64_t steps = std::max<std::int64_t>(1, std::llround(scene.duration / s.settings.time_step));

  std::unique_ptr<VtkSeries> vtk;
  if (!scene.output.vtk_dir.empty()) vtk = std::make_unique<VtkSeries>(scene.output.vtk_dir);
  std::ofstream csv;
  if (!scene.output.csv_path.empty()) {
    csv.open(scene.output.csv_path);
    if (!csv) throw InputError(scene.output.csv_path + ": cannot write the CSV time series");
    csv.precision(10);
    write_csv_header(csv, s);
  }
  ContactEpisodes episodes;
  sim.keep_pair_forces(scene.output.contacts);
  auto observe = [&](std::int64_t step) {
    if (scene.output.contacts) episodes.update(s);
    if (vtk && step % scene.output.vtk_every == 0) vtk->write_frame(s);
    if (csv.is_open() && step % scene.output.csv_every == 0) write_csv_row(csv, sim);
  };
  observe(0);
  std::int64_t done = 0;
  while (done < steps && sim.step()) {
    ++done;
    observe(done);
  }
  const double wall_seconds = clock.seconds();

  json out;
  out["test"] = "custom";
  out["status"] = sim.status().stable ? "complete" : "unstable";
  if (!sim.status().stable) out["reason"] = sim.status().reason;
  out["time_step"] = s.settings.time_step;
  out["critical_time_step"] = crit.seconds;
  out["time_step_rule"] = crit.rule;
  out["time"] = s.time;
  if (contact::uses<contact::adhesion::Bonded>(s.model)) out["broken_bonds"] = s.broken_bonds;
  // Particles in input order.
  const ParticleStore& P = s.particles;
  std::vector<int> by_id(P.size());
  for (int k = 0; k < P.size(); ++k) by_id[P.id[k]] = k;
  json particles = json::array();
  for (int id = 0; id < P.size(); ++id) {
    const int k = by_id[id];
    json p{{"id", id},
           {"position", vec_json(P.position.col(k))},
           {"velocity", vec_json(P.velocity.col(k))},
           {"angular_velocity", vec_json(P.angular_velocity.col(k))}};
    if (P.body[k] >= 0) p["clump"] = P.body[k];
    particles.push_back(p);
  }
  out["particles"] = particles;
  if (s.clumps.size() > 0) {
    json clumps = json::array();
    for (int c = 0; c < s.clumps.size(); ++c) {
      const auto& q = s.clumps.orientation[c];
      clumps.push_back({{"id", c},
                        {"position", vec_json(s.clumps.position[c])},
                        {"velocity", vec_json(s.clumps.velocity[c])},
                        {"angular_velocity", vec_json(s.clumps.angular_velocity(c))},
                        {"orientation", json::array({q.w(), q.x(), q.y(), q.z()})},
                        {"mass", s.clumps.mass[c]}});
    }
    out["clumps"] = clumps;
  }
  out["contacts"] = scene.output.contacts ? episodes.to_json(s) : json::array();
  if (episodes.truncated()) out["contacts_truncated"] = true;
  json walls = json::object();
  const double n_steps = std::max<double>(1.0, double(s.step));
  for (const WallState& w : s.walls)
    walls[w.wall.name] = {{"force", vec_json(w.force)},
                          {"torque", vec_json(w.torque)},
                          {"mean_force", vec_json(w.force_sum / n_steps)},
                          {"mean_torque", vec_json(w.torque_sum / n_steps)},
                          {"torque_point", vec_json(w.pose.centre)}};
  out["walls"] = walls;
  out["cost"] = {{"wall_seconds", wall_seconds},
                 {"steps", s.step},
                 {"particles", P.size()},
                 {"particle_steps_per_second", wall_seconds > 0 ? double(P.size()) * double(s.step) / wall_seconds : 0.0},
                 {"neighbor_seconds", s.timers.neighbor},
                 {"force_seconds", s.timers.forces},
                 {"integration_seconds", s.timers.integration},
                 {"neighbor_rebuilds", s.rebuilds},
                 {"threads", omp_get_max_threads()}};
  if (vtk) out["vtk"] = {{"dir", vtk->directory()}, {"frames", vtk->frames()}};
  return out;
}

}  // namespace demcal
