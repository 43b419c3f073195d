#include "kernel/scenes/draft_force.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include <omp.h>

#include "kernel/common/input_error.hpp"
#include "kernel/io/vtk_writer.hpp"
#include "kernel/scenes/draft_angles.hpp"
#include "kernel/scenes/draft_prune.hpp"
#include "kernel/scenes/steady_window.hpp"
#include "kernel/contact/models.hpp"

namespace demcal {

using nlohmann::json;

namespace {

constexpr int kBatch = 5;  // MSER-5

struct Stats {
  double mean = 0.0, std = 0.0, cv = 0.0, standard_error = 0.0;
};

// Statistics of x[first..] with the standard error from batch means (as steady_window computes it).
Stats window_stats(const std::vector<double>& x, int first) {
  Stats s;
  const int n = int(x.size()) - first;
  if (n <= 0) return s;
  for (int i = first; i < int(x.size()); ++i) s.mean += x[i];
  s.mean /= n;
  double ss = 0.0;
  for (int i = first; i < int(x.size()); ++i) ss += (x[i] - s.mean) * (x[i] - s.mean);
  s.std = n > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
  s.cv = s.mean != 0.0 ? s.std / std::abs(s.mean) : 0.0;
  const int m = n / kBatch;
  if (m > 1) {
    std::vector<double> b(m, 0.0);
    for (int k = 0; k < m; ++k) {
      for (int j = 0; j < kBatch; ++j) b[k] += x[first + size_t(k) * kBatch + j];
      b[k] /= kBatch;
    }
    double bm = 0.0, bss = 0.0;
    for (double v : b) bm += v;
    bm /= m;
    for (double v : b) bss += (v - bm) * (v - bm);
    s.standard_error = std::sqrt(bss / (m - 1) / m);
  }
  return s;
}

json stats_json(const Stats& s) {
  return {{"mean", s.mean}, {"std", s.std}, {"cv", s.cv}, {"standard_error", s.standard_error}};
}

geometry::TriangleMesh translated(const geometry::TriangleMesh& m, const Vec3& shift) {
  std::vector<std::array<Vec3, 3>> soup;
  for (const auto& t : m.triangles) soup.push_back({m.vertices[t[0]] + shift, m.vertices[t[1]] + shift, m.vertices[t[2]] + shift});
  return geometry::TriangleMesh::from_triangles(soup);
}

}  // namespace

DraftForceScene read_draft_force(const json& root, const std::string& file) {
  JsonReader r(file);
  DraftForceScene sc;
  sc.file = file;
  r.known_keys(root, "", {"test", "gravity", "time_step", "materials", "interactions", "model", "watchdog",
                          "neighbor_skin", "threads", "particles", "seed", "settle", "compact", "cache", "tool", "depth", "speed",
                          "bin", "precision", "min_travel", "max_travel", "sample_travel", "check_every", "prune",
                          "output"});
  const SceneCommon common = read_common(r, root);
  sc.threads = common.threads;
  sc.base = base_system(common);
  r.throw_if_errors();
  sc.bed = read_bed_spec(r, root, sc.base.materials);
  r.throw_if_errors();
  const int mat = sc.bed.particles.material;
  const double d = sc.bed.particles.mean_diameter();
  const json empty = json::object();

  sc.depth = r.positive(root, "", "depth");
  sc.speed = r.positive(root, "", "speed", 1.0);
  if (!(common.gravity.z() < 0.0)) {
    r.error("/gravity", "the draft test needs gravity along -z");
    r.throw_if_errors();
  }
  const std::string scene_dir = std::filesystem::path(file).parent_path().string();
  const json* tool = r.member(root, "", "tool", json::value_t::object, true);
  if (tool) {
    sc.tool = read_tool(r, *tool, "/tool", sc.depth, scene_dir);
    sc.tool_material = material_named(r, *tool, "/tool", "material", sc.base.materials, mat);
  }
  r.throw_if_errors();
  if (sc.tool.mesh.triangles.empty()) {
    r.error("/tool", "the tool has no triangles");
    r.throw_if_errors();
  }
  sc.tool_lo = sc.tool.mesh.bbox_min;
  sc.tool_hi = sc.tool.mesh.bbox_max;
  const double tool_length = sc.tool_hi.x() - sc.tool_lo.x();
  const double tool_width = sc.tool_hi.y() - sc.tool_lo.y();
  if (sc.tool_hi.z() < sc.depth + d)
    r.error("/tool", "the tool's top (" + std::to_string(sc.tool_hi.z()) + " m above its reference point) must stand at least one particle diameter above the surface at depth " + std::to_string(sc.depth) + " m");

  const double lateral = std::max(sc.depth, 6.0 * d);
  // Clear space ahead of where the tool stops: the failure wedge (about 2 depths), a few grains, and
  // the ballistic range v^2 / g of soil the tool flings forward.
  const double front = 2.0 * sc.depth + 4.0 * d + sc.speed * sc.speed / -common.gravity.z();
  sc.max_travel = r.positive(root, "", "max_travel", tool_length + 3.0 * sc.depth + 10.0 * d);
  sc.min_travel = r.in_range(root, "", "min_travel", 0.0, 1e300, false, true,
                             std::min(sc.max_travel, tool_length + 2.0 * sc.depth + d));
  sc.precision = r.positive(root, "", "precision", 0.02);
  sc.sample_travel = r.positive(root, "", "sample_travel", 0.25 * d);
  sc.check_every = r.positive(root, "", "check_every", 2.0 * d);

  const json* bin = r.member(root, "", "bin", json::value_t::object, false);
  const json& bj = bin ? *bin : empty;
  r.known_keys(bj, "/bin", {"width", "length", "bed_depth", "material"});
  sc.bin.width = r.positive(bj, "/bin", "width", tool_width + 2.0 * lateral + sc.tool.throw_right);
  sc.bin.bed_depth = r.positive(bj, "/bin", "bed_depth", sc.depth + std::max(0.25 * sc.depth, 4.0 * d));
  // The tool's front starts one diameter behind the start wall (x = 0) and stops max_travel later.
  sc.bin.length = r.positive(bj, "/bin", "length", sc.max_travel - d + front);
  const int wall_mat = material_named(r, bj, "/bin", "material", sc.base.materials, mat);
  if (sc.bin.width < tool_width + 2.0 * d)
    r.error("/bin/width", "must leave a particle diameter beside the tool (tool width " + std::to_string(tool_width) + " m), got " + std::to_string(sc.bin.width));
  if (sc.bin.bed_depth < sc.depth - sc.tool_lo.z() + d)
    r.error("/bin/bed_depth", "must leave a particle diameter under the tool at depth " + std::to_string(sc.depth) + " m, got " + std::to_string(sc.bin.bed_depth));
  if (sc.bin.length < sc.max_travel - d + 2.0 * d)
    r.error("/bin/length", "must exceed the travel (" + std::to_string(sc.max_travel) + " m) by two particle diameters, got " + std::to_string(sc.bin.length));
  if (sc.min_travel > sc.max_travel) r.error("/min_travel", "must not exceed max_travel (" + std::to_string(sc.max_travel) + " m)");

  sc.prune_behind = std::max(2.0 * sc.depth, 10.0 * d);
  sc.prune_every = std::max(sc.depth, 5.0 * d);
  if (root.contains("prune") && root["prune"].is_boolean()) {
    sc.prune = root["prune"].get<bool>();
  } else if (const json* p = r.member(root, "", "prune", json::value_t::object, false)) {
    r.known_keys(*p, "/prune", {"enabled", "behind", "every"});
    sc.prune = r.boolean(*p, "/prune", "enabled", true);
    sc.prune_behind = r.positive(*p, "/prune", "behind", sc.prune_behind);
    sc.prune_every = r.positive(*p, "/prune", "every", sc.prune_every);
  }
  sc.output = read_scene_output(r, root, true);
  if (!(common.gravity.z() < 0.0)) r.error("/gravity", "the draft test needs gravity along -z");
  require_interactions(r, sc.base.materials, mat, {sc.tool_material, wall_mat});
  r.throw_if_errors();

  // Bin: centred on the tool's y range widened by the throw to the right (a plow's slice).
  const double y_mid = 0.5 * (sc.tool_lo.y() - sc.tool.throw_right + sc.tool_hi.y());
  sc.bin.y_lo = y_mid - 0.5 * sc.bin.width;
  const double y_hi = sc.bin.y_lo + sc.bin.width;
  sc.bed.region.lo = Vec3(0.0, sc.bin.y_lo, 0.0);
  sc.bed.region.hi = Vec3(sc.bin.length, y_hi, 2.5 * sc.bin.bed_depth);
  if (sc.bed.particles.count == 0 && sc.bed.particles.fill_height == 0.0) sc.bed.particles.fill_height = sc.bin.bed_depth;
  sc.base.walls.push_back(plane_wall("floor", Vec3::Zero(), Vec3::UnitZ(), wall_mat));
  sc.base.walls.push_back(plane_wall("side_right", Vec3(0.0, sc.bin.y_lo, 0.0), Vec3::UnitY(), wall_mat));
  sc.base.walls.push_back(plane_wall("side_left", Vec3(0.0, y_hi, 0.0), -Vec3::UnitY(), wall_mat));
  sc.base.walls.push_back(plane_wall("start", Vec3::Zero(), Vec3::UnitX(), wall_mat));
  sc.base.walls.push_back(plane_wall("end", Vec3(sc.bin.length, 0.0, 0.0), -Vec3::UnitX(), wall_mat));
  sc.critical_time_step = resolve_bed_time_step(file, common.time_step, sc.bed, sc.base).critical;
  return sc;
}

json run_draft_force(const DraftForceScene& sc) {
  if (sc.threads > 0) omp_set_num_threads(sc.threads);
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  const Bed bed = prepare_bed(sc.base, sc.bed);
  json out = bed_scene_result("draft_force", sc.base, sc.critical_time_step, bed);
  out["tool"] = {{"type", sc.tool.type}, {"parameters", sc.tool.parameters},
                 {"extent_lo", {sc.tool_lo.x(), sc.tool_lo.y(), sc.tool_lo.z()}},
                 {"extent_hi", {sc.tool_hi.x(), sc.tool_hi.y(), sc.tool_hi.z()}}};
  out["bin"] = {{"width", sc.bin.width}, {"length", sc.bin.length}, {"bed_depth", sc.bin.bed_depth}, {"y_lo", sc.bin.y_lo}};
  if (finish_if_bed_unstable(out, bed, elapsed())) return out;
  const double d = sc.bed.particles.mean_diameter();
  const double surface = bed.metrics.surface_height;
  // Reference point at t = 0: the front of the tool one diameter behind the start wall, `depth` down.
  const Vec3 ref0(-d - sc.tool_hi.x(), 0.0, surface - sc.depth);
  System s = bed.system;
  const int tool = int(s.walls.size());
  s.walls.push_back(mesh_wall("tool", std::make_shared<geometry::TriangleMesh>(translated(sc.tool.mesh, ref0)), sc.tool_material));
  s.walls[tool].wall.motion.velocity = Vec3(sc.speed, 0.0, 0.0);
  s.walls[tool].wall.motion.pivot = ref0;  // torque is reported about the moving reference point
  auto sim = std::make_unique<Simulation>(std::move(s));
  std::unique_ptr<VtkSeries> vtk;
  if (!sc.output.vtk_dir.empty()) vtk = std::make_unique<VtkSeries>(sc.output.vtk_dir);
  if (vtk) vtk->write_frame(sim->system());

  std::string no_prune;
  if (sc.prune && sim->system().clumps.size() > 0) no_prune = "clump beds are not pruned";
  if (sc.prune && contact::uses<contact::adhesion::Bonded>(sim->system().model))
    no_prune = "bonded beds are not pruned (restarting the clock would form the bonds again)";
  const bool prune = sc.prune && no_prune.empty();

  const double dt = sim->system().settings.time_step;
  const std::int64_t per_sample = std::max<std::int64_t>(1, std::llround(sc.sample_travel / (sc.speed * dt)));
  const std::int64_t per_check = std::max<std::int64_t>(1, std::llround(sc.check_every / sc.sample_travel));
  const std::int64_t total = std::llround(std::ceil(sc.max_travel / (sc.speed * dt)));
  std::vector<double> travel_of, series[6];  // Rx Ry Rz Mx My Mz per sample
  Vec3 f_sum = Vec3::Zero(), t_sum = Vec3::Zero();
  std::int64_t in_sample = 0, steps = 0;
  double time_offset = 0.0, particle_steps = 0.0, next_prune = sc.prune_every;
  int removed = 0, prunes = 0;
  bool converged = false;
  SteadyWindow window;
  while (steps < total && sim->step()) {
    ++steps;
    const WallState& w = sim->system().walls[tool];
    f_sum += w.force;
    t_sum += w.torque;
    particle_steps += sim->system().particles.size();
    if (vtk && sim->system().step % sc.output.vtk_every == 0) vtk->write_frame(sim->system());
    if (++in_sample < per_sample && steps < total) continue;
    const double travel = sc.speed * (time_offset + sim->system().time);
    travel_of.push_back(travel - 0.5 * sc.speed * in_sample * dt);
    const Vec3 f = f_sum / double(in_sample), t = t_sum / double(in_sample);
    const double values[6] = {-f.x(), f.y(), f.z(), t.x(), t.y(), t.z()};
    for (int c = 0; c < 6; ++c) series[c].push_back(values[c]);
    f_sum.setZero();
    t_sum.setZero();
    in_sample = 0;
    if (travel >= sc.min_travel && std::int64_t(travel_of.size()) % per_check == 0) {
      window = steady_window(series[0], kBatch);
      if (window.found && window.standard_error < sc.precision * std::abs(window.mean)) {
        converged = true;
        break;
      }
    }
    if (prune && travel >= next_prune) {
      next_prune += sc.prune_every;
      const System& cur = sim->system();
      const double cut = cur.walls[tool].pose.centre.x() + sc.tool_lo.x() - sc.prune_behind;
      std::vector<std::uint8_t> keep(cur.particles.size(), 1);
      int gone = 0;
      for (int i = 0; i < cur.particles.size(); ++i)
        if (cur.particles.position(0, i) < cut) {
          keep[i] = 0;
          ++gone;
        }
      if (gone > 0) {
        System next = subset_with_history(cur, keep);
        time_offset += rebase_clock(next, tool);
        sim = std::make_unique<Simulation>(std::move(next));
        removed += gone;
        ++prunes;
      }
    }
  }
  if (!converged) window = steady_window(series[0], kBatch);
  // No steady window detected: the statistics are then over the travel past min_travel (the tool
  // in and its failure wedge formed), and the status says the trace never settled.
  int first = window.first;
  if (!window.found) {
    first = 0;
    while (first < int(travel_of.size()) && travel_of[first] < sc.min_travel) ++first;
    if (first >= int(travel_of.size())) first = 0;
  }
  Stats st[6];
  for (int c = 0; c < 6; ++c) st[c] = window_stats(series[c], first);
  const DraftAngles a = draft_angles(st[0].mean, st[1].mean, st[2].mean);
  json m;
  const char* names[6] = {"Rx", "Ry", "Rz", "Mx", "My", "Mz"};
  for (int c = 0; c < 6; ++c) m[names[c]] = stats_json(st[c]);
  auto finite_or_null = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  m["upsilon_deg"] = finite_or_null(a.upsilon_deg);
  m["psi_deg"] = finite_or_null(a.psi_deg);
  m["xi_deg"] = finite_or_null(a.xi_deg);
  m["m"] = finite_or_null(a.m);
  m["n"] = finite_or_null(a.n);
  const double travel = travel_of.empty() ? 0.0 : sc.speed * (time_offset + sim->system().time);
  m["travel"] = travel;
  m["steady_start_travel"] = travel_of.empty() ? 0.0 : travel_of[first];
  m["steady_samples"] = int(series[0].size()) - first;
  m["stopped_on_precision"] = converged ? 1 : 0;
  m["relative_standard_error_Rx"] = st[0].mean != 0.0 ? st[0].standard_error / std::abs(st[0].mean) : 0.0;
  m["bulk_density"] = bed.metrics.bulk_density;
  m["porosity"] = bed.metrics.porosity;
  m["surface_height"] = surface;
  m["particles_removed"] = removed;
  out["measurements"] = m;
  out["sample_travel"] = sc.sample_travel;
  out["reference_point"] = "the tool's reference point (tillage_tools.hpp), moving with it; moments about it";
  out["prune"] = {{"enabled", prune}, {"behind", sc.prune_behind}, {"every", sc.prune_every}, {"prunes", prunes},
                  {"removed", removed}};
  if (!no_prune.empty()) out["prune"]["why_not"] = no_prune;
  // The force trace, for campaigns to store with the trial (calibration/trial_runner.hpp: "series").
  out["series"]["force_trace"] = {{"travel", travel_of}, {"Rx", series[0]}, {"Ry", series[1]}, {"Rz", series[2]}};
  if (!sc.output.csv.empty()) {
    std::ofstream csv(sc.output.csv);
    if (!csv) throw InputError(sc.output.csv + ": cannot write the draft force trace");
    csv.precision(10);
    csv << "travel_m,Rx_N,Ry_N,Rz_N,Mx_Nm,My_Nm,Mz_Nm\n";
    for (size_t k = 0; k < travel_of.size(); ++k) {
      csv << travel_of[k];
      for (int c = 0; c < 6; ++c) csv << ',' << series[c][k];
      csv << '\n';
    }
  }
  if (!sim->status().stable) {
    out["status"] = "unstable";
    out["reason"] = sim->status().reason;
  } else if (!window.found) {
    out["status"] = "no_steady_window";
    out["reason"] = "the Rx trace never became steady over the travel of " + std::to_string(travel) +
                    " m (MSER-5 minimum in the second half); raise max_travel or the bin length";
  } else if (!converged) {
    out["status"] = "not_converged";
    out["reason"] = "max_travel " + std::to_string(sc.max_travel) + " m reached with the standard error of Rx at " +
                    std::to_string(100.0 * m["relative_standard_error_Rx"].get<double>()) + " % of its mean, above the precision " +
                    std::to_string(100.0 * sc.precision) + " %";
  } else {
    out["status"] = "complete";
  }
  if (vtk) out["vtk"] = {{"dir", vtk->directory()}, {"frames", vtk->frames()}};
  const int mean_particles = steps > 0 ? int(std::lround(particle_steps / double(steps))) : sim->system().particles.size();
  out["cost"] = cost_json(elapsed(), bed.settle_steps + steps, mean_particles);
  out["cost"]["travel_steps"] = steps;
  out["cost"]["travel_particle_steps"] = particle_steps;
  out["cost"]["bed_particles"] = bed.metrics.particles;
  return out;
}

}  // namespace demcal
