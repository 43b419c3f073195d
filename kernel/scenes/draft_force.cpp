#include "kernel/scenes/draft_force.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "kernel/contact/models.hpp"
#include "kernel/contact/parameters.hpp"
#include "kernel/common/input_error.hpp"
#include "kernel/io/vtk_writer.hpp"
#include "kernel/scenes/draft_angles.hpp"
#include "kernel/scenes/draft_prune.hpp"
#include "kernel/scenes/frictionless_walls.hpp"
#include "kernel/scenes/steady_window.hpp"
#include "kernel/scenes/wide_blade_theory.hpp"

namespace demcal {

using nlohmann::json;

namespace {

constexpr int kBatch = 5;  // MSER-5
// A wide blade's first cut, in travel over depth (draft_force.hpp).
constexpr double kFirstCutFrom = 0.25, kFirstCutTo = 1.25;
// A window's trend counts as there (a drifting run) once its slope is this many of its standard errors.
// Batch means of a force trace are correlated, so t overstates the evidence: 3, not the 2 of a test on
// independent data (on white noise |t| >= 3 comes about once in 300 windows).
constexpr double kClearDriftT = 3.0;
// The six components of the tool's load, in the order the series hold them, and their statistics.
const char* const kComponents[6] = {"Rx", "Ry", "Rz", "Mx", "My", "Mz"};
const char* const kStatistics[4] = {"mean", "std", "cv", "standard_error"};
// Of the mean components (draft_angles.hpp); null where undefined (a zero denominator).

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
  const double values[4] = {s.mean, s.std, s.cv, s.standard_error};
  json j;
  for (int k = 0; k < 4; ++k) j[kStatistics[k]] = values[k];
  return j;
}

geometry::TriangleMesh translated(const geometry::TriangleMesh& m, const Vec3& shift) {
  std::vector<std::array<Vec3, 3>> soup;
  for (const auto& t : m.triangles) soup.push_back({m.vertices[t[0]] + shift, m.vertices[t[1]] + shift, m.vertices[t[2]] + shift});
  return geometry::TriangleMesh::from_triangles(soup);
}

}  // namespace

namespace {

// "furrow": true or {"width", "depth"}, once the bin and the tool are known (draft_furrow.hpp).
void read_furrow(JsonReader& r, const json& root, DraftForceScene& sc) {
  const auto it = root.find("furrow");
  if (it == root.end() || (it->is_boolean() && !it->get<bool>())) return;
  if (!it->is_boolean() && !it->is_object()) {
    r.error("/furrow", "expected true, false or {\"width\": m, \"depth\": m}");
    return;
  }
  const json empty = json::object();
  const json& f = it->is_object() ? *it : empty;
  r.known_keys(f, "/furrow", {"width", "depth"});
  if (sc.tool.spans_bin) {
    r.error("/furrow", "a wide blade spans the bin from wall to wall: there is no side for a furrow");
    return;
  }
  if (sc.bed.particles.has_clumps()) {
    r.error("/furrow", "a furrow is cut from a bed of spheres; this bed pours clumps (particles/shape)");
    return;
  }
  const double d = sc.bed.particles.mean_diameter();
  const double default_width = sc.tool.throw_right > 0.0 ? sc.tool.throw_right : sc.tool_hi.y() - sc.tool_lo.y();
  DraftFurrow& out = sc.furrow;
  out.enabled = true;
  out.width = r.positive(f, "/furrow", "width", default_width);
  out.depth = r.positive(f, "/furrow", "depth", sc.depth);
  out.y_hi = sc.tool.cut_right.value_or(sc.tool_lo.y());
  out.y_lo = out.y_hi - out.width;
  if (out.y_lo < sc.bin.y_lo + d)
    r.error("/furrow/width", "must leave a particle diameter to the bin's right wall: at most " +
                                 std::to_string(out.y_hi - sc.bin.y_lo - d) + " m with this bin, got " + std::to_string(out.width) +
                                 " (widen /bin/width)");
  if (out.depth > sc.bin.bed_depth - d)
    r.error("/furrow/depth", "must leave a particle diameter of soil on the floor: at most " +
                                 std::to_string(sc.bin.bed_depth - d) + " m with this bed, got " + std::to_string(out.depth));
}

}  // namespace

DraftForceScene read_draft_force(const json& root, const std::string& file) {
  JsonReader r(file);
  DraftForceScene sc;
  sc.file = file;
  const SceneCommon common = read_bed_scene_into(sc, r, root, true, {"tool", "depth", "speed", "bin", "precision", "min_travel", "max_travel",
                                                    "sample_travel", "check_every", "prune", "output", "theory", "furrow"});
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
  const json* bin = r.member(root, "", "bin", json::value_t::object, false);
  const json& bj = bin ? *bin : empty;
  if (sc.tool.spans_bin) {
    sc.bin.width = r.positive(bj, "/bin", "width", std::max(8.0 * d, 0.5 * sc.depth));
    r.throw_if_errors();
    // Past both side walls by a diameter: no sphere reaches the blade's ends.
    sc.tool.blade.width = sc.bin.width + 2.0 * d;
    sc.tool.parameters["width"] = sc.tool.blade.width;
    sc.tool.mesh = tine_mesh(sc.tool.blade);
  }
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
  sc.max_travel = r.positive(root, "", "max_travel", tool_length + sc.tool.cap_depths * sc.depth + 10.0 * d);
  sc.min_travel = r.in_range(root, "", "min_travel", 0.0, 1e300, false, true,
                             std::min(sc.max_travel, tool_length + sc.tool.transient_depths * sc.depth + d));
  sc.precision = r.positive(root, "", "precision", 0.02);
  sc.sample_travel = r.positive(root, "", "sample_travel", 0.25 * d);
  sc.check_every = r.positive(root, "", "check_every", 2.0 * d);

  r.known_keys(bj, "/bin", {"width", "length", "bed_depth", "material"});
  if (!sc.tool.spans_bin)
    sc.bin.width = r.positive(bj, "/bin", "width", tool_width + 2.0 * lateral + sc.tool.throw_right);
  sc.bin.bed_depth = r.positive(bj, "/bin", "bed_depth", sc.depth + std::max(0.25 * sc.depth, 4.0 * d));
  // The tool's front starts one diameter behind the start wall (x = 0) and stops max_travel later.
  sc.bin.length = r.positive(bj, "/bin", "length", sc.max_travel - d + front);
  const int wall_mat = material_named(r, bj, "/bin", "material", sc.base.materials, mat);
  if (!sc.tool.spans_bin && sc.bin.width < tool_width + 2.0 * d)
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
  if (const json* th = r.member(root, "", "theory", json::value_t::object, false)) {
    if (!sc.tool.spans_bin)
      r.error("/theory", "a theory to compare with is there for a wide_blade tool only (plane flow), got tool type '" +
                             sc.tool.type + "'");
    r.known_keys(*th, "/theory", {"phi_deg", "cohesion", "delta_deg", "adhesion"});
    sc.has_theory = true;
    // phi and delta have no default: a comparison with a made-up soil would mean nothing.
    if (th->contains("phi_deg"))
      sc.theory_phi_deg = r.in_range(*th, "/theory", "phi_deg", 0.0, 90.0, true, true, 0.0);
    else
      r.error("/theory/phi_deg", "expected the soil's internal friction angle in degrees");
    if (th->contains("delta_deg"))
      sc.theory_delta_deg = r.in_range(*th, "/theory", "delta_deg", 0.0, 90.0, false, true, 0.0);
    else
      r.error("/theory/delta_deg", "expected the soil-tool friction angle in degrees");
    sc.theory_cohesion = r.in_range(*th, "/theory", "cohesion", 0.0, 1e300, false, true, 0.0);
    sc.theory_adhesion = r.in_range(*th, "/theory", "adhesion", 0.0, 1e300, false, true, 0.0);
  }
  sc.output = read_scene_output(r, root, true);
  if (!(common.gravity.z() < 0.0)) r.error("/gravity", "the draft test needs gravity along -z");
  require_interactions(r, sc.base.materials, mat, {sc.tool_material, wall_mat});
  r.throw_if_errors();
  // Plane flow: the wide blade's side walls hold the soil in without shearing it.
  sc.side_material = sc.tool.spans_bin ? add_frictionless_twin(sc.base.materials, mat, wall_mat) : wall_mat;

  // Bin: centred on the tool's y range widened by the throw to the right (a plow's slice).
  const double y_mid = 0.5 * (sc.tool_lo.y() - sc.tool.throw_right + sc.tool_hi.y());
  sc.bin.y_lo = y_mid - 0.5 * sc.bin.width;
  const double y_hi = sc.bin.y_lo + sc.bin.width;
  sc.bed.region.lo = Vec3(0.0, sc.bin.y_lo, 0.0);
  sc.bed.region.hi = Vec3(sc.bin.length, y_hi, 2.5 * sc.bin.bed_depth);
  if (sc.bed.particles.count == 0 && sc.bed.particles.fill_height == 0.0) sc.bed.particles.fill_height = sc.bin.bed_depth;
  sc.base.walls.push_back(plane_wall("floor", Vec3::Zero(), Vec3::UnitZ(), wall_mat));
  sc.base.walls.push_back(plane_wall("side_right", Vec3(0.0, sc.bin.y_lo, 0.0), Vec3::UnitY(), sc.side_material));
  sc.base.walls.push_back(plane_wall("side_left", Vec3(0.0, y_hi, 0.0), -Vec3::UnitY(), sc.side_material));
  sc.base.walls.push_back(plane_wall("start", Vec3::Zero(), Vec3::UnitX(), wall_mat));
  sc.base.walls.push_back(plane_wall("end", Vec3(sc.bin.length, 0.0, 0.0), -Vec3::UnitX(), wall_mat));
  read_furrow(r, root, sc);
  r.throw_if_errors();
  sc.critical_time_step = resolve_bed_time_step(file, common.time_step, sc.bed, sc.base).critical;
  return sc;
}

namespace {
bool is_wide_blade(const json& scene) {
  const auto tool = scene.find("tool");
  return tool != scene.end() && tool->is_object() && tool->value("type", std::string()) == "wide_blade";
}
}  // namespace

std::vector<std::string> draft_force_measurement_names(const json& scene) {
  std::vector<std::string> names;
  for (const char* c : kComponents)
    for (const char* s : kStatistics) names.push_back(std::string(c) + "." + s);
  for (const char* a : kDraftAngleNames) names.emplace_back(a);
  for (const char* k : {"travel", "steady_start_travel", "steady_samples", "stopped_on_precision",
                        "relative_standard_error_Rx", "Rx_drift", "Rx_drift_t", "bulk_density", "porosity", "surface_height", "particles_removed"})
    names.emplace_back(k);
  if (is_wide_blade(scene)) {
    names.emplace_back("draft_per_width");
    names.emplace_back("initial_draft_per_width");
    if (scene.contains("theory"))
      for (const char* k : {"theory_draft_per_width", "draft_to_theory", "initial_draft_to_theory", "theory_beta_deg"})
        names.emplace_back(k);
  }
  return names;
}

namespace {

// The tool's load over its travel, one sample per sample_travel, and what the travel did.
struct DraftTrace {
  std::vector<double> travel_of;  // mid-sample travel [m]
  std::vector<double> series[6];  // Rx Ry Rz Mx My Mz per sample (kComponents)
  std::vector<double> peak_overlap;  // largest overlap / smaller radius within each sample [-]
  double peak_overlap_all = 0.0;     // over the whole travel, the step that stopped it included [-]
  double peak_overlap_travel = 0.0;  // where that was [m]
  std::int64_t steps = 0;
  double time_offset = 0.0;       // simulated time before the last prune's clock rebase [s]
  double particle_steps = 0.0;
  int removed = 0, prunes = 0;
  bool converged = false;         // stopped on precision
  int first_past_min = -1;        // the first sample at or past min_travel (-1: none yet)
  SteadyCheck check;              // of Rx, at the stop (the last check, or the end of the travel)
};

// The settled bed with the tool added as its last wall, reference point at `ref0`, moving at the speed.
System with_tool(const DraftForceScene& sc, const Bed& bed, const Vec3& ref0) {
  System s = bed.system;
  s.walls.push_back(mesh_wall("tool", std::make_shared<geometry::TriangleMesh>(translated(sc.tool.mesh, ref0)), sc.tool_material));
  s.walls.back().wall.motion.velocity = Vec3(sc.speed, 0.0, 0.0);
  s.walls.back().wall.motion.pivot = ref0;  // torque is reported about the moving reference point
  return s;
}

// Why a bed asked to be pruned cannot be, or "".
std::string no_prune_reason(const DraftForceScene& sc, const System& s) {
  std::string why;
  if (sc.prune && s.clumps.size() > 0) why = "clump beds are not pruned";
  if (sc.prune && contact::uses<contact::adhesion::Bonded>(s.model))
    why = "bonded beds are not pruned (restarting the clock would form the bonds again)";
  return why;
}

// Removes the spheres more than prune_behind behind the tool's rear; restarts the simulation on the
// rest with its clock rebased (draft_prune.hpp). Returns how many went.
int prune_behind_tool(std::unique_ptr<Simulation>& sim, const DraftForceScene& sc, int tool, double& time_offset) {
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
  }
  return gone;
}

// Pulls the tool (wall `tool`) up to max_travel, sampling its load; stops early once Rx over its steady
// window is precise and level (check_steady, steady_window.hpp), and prunes behind the tool if `prune`.
DraftTrace pull_tool(std::unique_ptr<Simulation>& sim, const DraftForceScene& sc, int tool, bool prune, VtkSeries* vtk) {
  DraftTrace tr;
  const double dt = sim->system().settings.time_step;
  const std::int64_t per_sample = std::max<std::int64_t>(1, std::llround(sc.sample_travel / (sc.speed * dt)));
  const std::int64_t per_check = std::max<std::int64_t>(1, std::llround(sc.check_every / sc.sample_travel));
  const std::int64_t total = std::llround(std::ceil(sc.max_travel / (sc.speed * dt)));
  Vec3 f_sum = Vec3::Zero(), t_sum = Vec3::Zero();
  double overlap_peak = 0.0;
  std::int64_t in_sample = 0;
  double next_prune = sc.prune_every;
  while (tr.steps < total && sim->step()) {
    ++tr.steps;
    const WallState& w = sim->system().walls[tool];
    f_sum += w.force;
    t_sum += w.torque;
    overlap_peak = std::max(overlap_peak, sim->system().max_overlap_fraction_seen);
    tr.particle_steps += sim->system().particles.size();
    if (vtk && sim->system().step % sc.output.vtk_every == 0) vtk->write_frame(sim->system());
    if (++in_sample < per_sample && tr.steps < total) continue;
    const double travel = sc.speed * (tr.time_offset + sim->system().time);
    tr.travel_of.push_back(travel - 0.5 * sc.speed * in_sample * dt);
    const Vec3 f = f_sum / double(in_sample), t = t_sum / double(in_sample);
    const double values[6] = {-f.x(), f.y(), f.z(), t.x(), t.y(), t.z()};
    for (int c = 0; c < 6; ++c) tr.series[c].push_back(values[c]);
    tr.peak_overlap.push_back(overlap_peak);
    overlap_peak = 0.0;
    f_sum.setZero();
    t_sum.setZero();
    in_sample = 0;
    if (tr.first_past_min < 0 && tr.travel_of.back() >= sc.min_travel) tr.first_past_min = int(tr.travel_of.size()) - 1;
    if (travel >= sc.min_travel && std::int64_t(tr.travel_of.size()) % per_check == 0) {
      tr.check = check_steady(tr.series[0], sc.precision, tr.first_past_min, kBatch);
      if (tr.check.verdict == SteadyVerdict::steady) {
        tr.converged = true;
        break;
      }
    }
    if (prune && travel >= next_prune) {
      next_prune += sc.prune_every;
      if (const int gone = prune_behind_tool(sim, sc, tool, tr.time_offset); gone > 0) {
        tr.removed += gone;
        ++tr.prunes;
      }
    }
  }
  if (!tr.converged) tr.check = check_steady(tr.series[0], sc.precision, tr.first_past_min, kBatch);
  // The step that ended the travel (a watchdog stop among them) is in no sample.
  const double last = std::max(overlap_peak, sim->system().max_overlap_fraction_seen);
  tr.peak_overlap_travel = sc.speed * (tr.time_offset + sim->system().time);
  tr.peak_overlap_all = last;
  for (size_t k = 0; k < tr.peak_overlap.size(); ++k)
    if (tr.peak_overlap[k] > tr.peak_overlap_all) {
      tr.peak_overlap_all = tr.peak_overlap[k];
      tr.peak_overlap_travel = tr.travel_of[k];
    }
  return tr;
}

// The first sample the statistics are over: the steady window's, or when none was detected the first
// past min_travel (the tool in and its failure wedge formed).
int first_steady_sample(const DraftTrace& tr, double min_travel) {
  if (tr.check.window.found) return tr.check.window.first;
  int first = 0;
  while (first < int(tr.travel_of.size()) && tr.travel_of[first] < min_travel) ++first;
  return first >= int(tr.travel_of.size()) ? 0 : first;
}

// The "measurements" object (draft_force_measurement_names); `travel` the travel at the end [m].
json draft_measurements(const DraftTrace& tr, int first, double travel, const Bed& bed) {
  Stats st[6];
  for (int c = 0; c < 6; ++c) st[c] = window_stats(tr.series[c], first);
  const DraftAngles a = draft_angles(st[0].mean, st[1].mean, st[2].mean);
  json m;
  for (int c = 0; c < 6; ++c) m[kComponents[c]] = stats_json(st[c]);
  const auto angles = values(a);
  for (int k = 0; k < 5; ++k) m[kDraftAngleNames[k]] = std::isfinite(angles[k]) ? json(angles[k]) : json(nullptr);
  m["travel"] = travel;
  m["steady_start_travel"] = tr.travel_of.empty() ? 0.0 : tr.travel_of[first];
  m["steady_samples"] = int(tr.series[0].size()) - first;
  m["stopped_on_precision"] = tr.converged ? 1 : 0;
  m["relative_standard_error_Rx"] = st[0].mean != 0.0 ? st[0].standard_error / std::abs(st[0].mean) : 0.0;
  // A trend left in the window (steady_window.hpp): a tool pushing a growing wedge of soil, or a bin
  // too short for the flow to settle, shows here even when the standard error is small.
  const WindowDrift drift = window_drift(tr.series[0], first, kBatch);
  m["Rx_drift"] = drift.relative;
  m["Rx_drift_t"] = drift.t;
  m["bulk_density"] = bed.metrics.bulk_density;
  m["porosity"] = bed.metrics.porosity;
  m["surface_height"] = bed.metrics.surface_height;
  m["particles_removed"] = tr.removed;
  return m;
}

// Mean Rx over the samples whose travel lies in [from, to], or NaN when none does.
double mean_rx_over(const DraftTrace& tr, double from, double to) {
  double sum = 0.0;
  int n = 0;
  for (size_t k = 0; k < tr.travel_of.size(); ++k)
    if (tr.travel_of[k] >= from && tr.travel_of[k] <= to) {
      sum += tr.series[0][k];
      ++n;
    }
  return n > 0 ? sum / n : std::nan("");
}

json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// A wide blade's draft per width, and the McKyes draft per width of the soil the scene states.
void add_wide_blade_measurements(json& m, const DraftForceScene& sc, const DraftTrace& tr, const Bed& bed, double g) {
  const double per_width = m["Rx"]["mean"].get<double>() / sc.bin.width;
  m["draft_per_width"] = per_width;
  // The first cut (see the header): the wedge has formed, little soil has heaped on the blade yet.
  const double initial = mean_rx_over(tr, kFirstCutFrom * sc.depth, kFirstCutTo * sc.depth) / sc.bin.width;
  m["initial_draft_per_width"] = finite_or_null(initial);
  if (!sc.has_theory) return;
  WideBladeInput in;
  in.rake_deg = sc.tool.parameters["rake_angle_deg"].get<double>();
  in.phi_deg = sc.theory_phi_deg;
  in.delta_deg = sc.theory_delta_deg;
  in.depth = sc.depth;
  in.width = 1.0;
  in.unit_weight = bed.metrics.bulk_density * g;
  in.cohesion = sc.theory_cohesion;
  in.adhesion = sc.theory_adhesion;
  const WideBladeForce f = wide_blade_force(in);
  m["theory_draft_per_width"] = f.H;
  m["draft_to_theory"] = f.H > 0.0 ? json(per_width / f.H) : json(nullptr);
  m["initial_draft_to_theory"] = f.H > 0.0 ? finite_or_null(initial / f.H) : json(nullptr);
  m["theory_beta_deg"] = f.beta_deg;
}

void write_trace_csv(const std::string& path, const DraftTrace& tr) {
  std::ofstream csv(path);
  if (!csv) throw InputError(path + ": cannot write the draft force trace");
  csv.precision(10);
  csv << "travel_m,Rx_N,Ry_N,Rz_N,Mx_Nm,My_Nm,Mz_Nm,peak_overlap_fraction\n";
  for (size_t k = 0; k < tr.travel_of.size(); ++k) {
    csv << tr.travel_of[k];
    for (int c = 0; c < 6; ++c) csv << ',' << tr.series[c][k];
    csv << ',' << tr.peak_overlap[k] << '\n';
  }
}

std::string percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g %%", 100.0 * fraction);
  return text;
}

std::string two_decimals(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", v);
  return text;
}

}  // namespace

std::string draft_travel_status(const SteadyCheck& c) {
  if (!c.window.found) return "no_steady_window";
  if (c.verdict == SteadyVerdict::steady) return "complete";
  if (c.verdict == SteadyVerdict::trending && std::abs(c.drift.t) >= kClearDriftT) return "drifting";
  return "not_converged";
}

namespace {

// "status" and, where it is not complete, "reason".
void set_draft_status(json& out, const DraftForceScene& sc, const Simulation& sim, const DraftTrace& tr, double travel) {
  const SteadyCheck& c = tr.check;
  const std::string cap = "max_travel " + std::to_string(sc.max_travel) + " m reached";
  if (!sim.status().stable) {
    out["status"] = "unstable";
    out["reason"] = sim.status().reason;
  } else if (const std::string status = draft_travel_status(c); status == "no_steady_window") {
    out["status"] = status;
    out["reason"] = "the Rx trace never became steady over the travel of " + std::to_string(travel) +
                    " m (MSER-5: fewer than " + std::to_string(kMinWindowBatches) + " batch means past min_travel " +
                    std::to_string(sc.min_travel) + " m, or their minimum in the second half); raise max_travel or the bin length";
  } else if (status == "complete") {
    out["status"] = status;
  } else if (status == "drifting") {
    out["status"] = status;
    out["reason"] = cap + " with Rx still trending over its steady window: a change of " + percent(c.drift.relative) +
                    " (t " + two_decimals(c.drift.t) + "), beyond the " + percent(max_window_drift(sc.precision)) +
                    " (2 x precision) the stop allows; raise max_travel (the bin length follows)";
  } else {
    out["status"] = "not_converged";
    out["reason"] = cap + " with the standard error of Rx at " + percent(out["measurements"]["relative_standard_error_Rx"].get<double>()) +
                    " of its mean (precision " + percent(sc.precision) + ") and a change of " + percent(c.drift.relative) +
                    " over its window (allowed " + percent(max_window_drift(sc.precision)) + ", t " + two_decimals(c.drift.t) + ")";
  }
}

}  // namespace

json run_draft_force(const DraftForceScene& sc) {
  const WallClock clock = start_scene_run(sc.threads);
  auto [bed, out, bed_unstable] = start_bed_scene("draft_force", sc.base, sc.critical_time_step, sc.bed, clock);
  out["tool"] = {{"type", sc.tool.type}, {"parameters", sc.tool.parameters},
                 {"extent_lo", {sc.tool_lo.x(), sc.tool_lo.y(), sc.tool_lo.z()}},
                 {"extent_hi", {sc.tool_hi.x(), sc.tool_hi.y(), sc.tool_hi.z()}}};
  out["bin"] = {{"width", sc.bin.width}, {"length", sc.bin.length}, {"bed_depth", sc.bin.bed_depth}, {"y_lo", sc.bin.y_lo},
                 {"side_wall_friction", sc.base.materials.interaction(sc.bed.particles.material, sc.side_material)[contact::param::friction]}};
  if (bed_unstable) return out;
  std::int64_t furrow_steps = 0;
  if (sc.furrow.enabled) {
    const FurrowCut cut = cut_furrow(bed, sc.furrow, sc.bed.settle, sc.bed.region.floor_z());
    out["furrow"] = {{"width", sc.furrow.width}, {"depth", sc.furrow.depth}, {"y_range", {sc.furrow.y_lo, sc.furrow.y_hi}},
                     {"removed", cut.removed}, {"settle_time", cut.settle_time}, {"settled", cut.settled}};
    furrow_steps = cut.settle_steps;
    if (!cut.status.stable) {
      out["status"] = "unstable";
      out["reason"] = "while the furrow wall settled: " + cut.status.reason;
      out["cost"] = cost_json(clock.seconds(), bed.settle_steps + furrow_steps, bed.system.particles.size());
      return out;
    }
  }
  const double d = sc.bed.particles.mean_diameter();
  // Reference point at t = 0: the front of the tool one diameter behind the start wall, `depth` down.
  const Vec3 ref0(-d - sc.tool_hi.x(), 0.0, bed.metrics.surface_height - sc.depth);
  System s = with_tool(sc, bed, ref0);
  const int tool = int(s.walls.size()) - 1;
  auto sim = std::make_unique<Simulation>(std::move(s));
  std::unique_ptr<VtkSeries> vtk;
  if (!sc.output.vtk_dir.empty()) vtk = std::make_unique<VtkSeries>(sc.output.vtk_dir);
  if (vtk) vtk->write_frame(sim->system());
  const std::string no_prune = no_prune_reason(sc, sim->system());
  const bool prune = sc.prune && no_prune.empty();

  const DraftTrace tr = pull_tool(sim, sc, tool, prune, vtk.get());
  const int first = first_steady_sample(tr, sc.min_travel);
  const double travel = tr.travel_of.empty() ? 0.0 : sc.speed * (tr.time_offset + sim->system().time);
  out["measurements"] = draft_measurements(tr, first, travel, bed);
  if (sc.tool.spans_bin)
    add_wide_blade_measurements(out["measurements"], sc, tr, bed, -sim->system().settings.gravity.z());
  out["sample_travel"] = sc.sample_travel;
  out["reference_point"] = "the tool's reference point (tillage_tools.hpp), moving with it; moments about it";
  out["prune"] = {{"enabled", prune}, {"behind", sc.prune_behind}, {"every", sc.prune_every}, {"prunes", tr.prunes},
                  {"removed", tr.removed}};
  if (!no_prune.empty()) out["prune"]["why_not"] = no_prune;
  // The force trace, for campaigns to store with the trial (calibration/campaign/trial_runner.hpp: "series").
  out["series"]["force_trace"] = {{"travel", tr.travel_of}, {"Rx", tr.series[0]}, {"Ry", tr.series[1]}, {"Rz", tr.series[2]}};
  // The margin to the watchdog's overlap limit while the tool moves (the bed's own is under "bed").
  out["travel_overlap"] = {{"peak_fraction", tr.peak_overlap_all},
                           {"at_travel", tr.peak_overlap_travel},
                           {"limit", sim->system().settings.watchdog.max_overlap_fraction}};
  if (!sc.output.csv.empty()) write_trace_csv(sc.output.csv, tr);
  set_draft_status(out, sc, *sim, tr, travel);
  if (vtk) out["vtk"] = {{"dir", vtk->directory()}, {"frames", vtk->frames()}};
  const int mean_particles =
      tr.steps > 0 ? int(std::lround(tr.particle_steps / double(tr.steps))) : sim->system().particles.size();
  out["cost"] = cost_json(clock.seconds(), bed.settle_steps + furrow_steps + tr.steps, mean_particles);
  out["cost"]["travel_steps"] = tr.steps;
  out["cost"]["travel_particle_steps"] = tr.particle_steps;
  out["cost"]["bed_particles"] = bed.metrics.particles;
  return out;
}

}  // namespace demcal
