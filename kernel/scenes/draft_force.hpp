#pragma once
// The `draft_force` scene: a tillage tool pulled at `speed` (default 1 m/s, inside both seed 000's
// 0.5-2.5 m/s and seed 001's 0.3-1.0 m/s) at working `depth` (of the tool's reference point below
// the bed surface, the mean column top of bed.hpp) through a settled bed in a soil bin.
//
// Axes (docs/scenes.md, "Axes and signs"): x = travel direction, z up, y to the left of travel (the land
// side of a right-hand plow, which turns its slice to the right, -y). F is the soil's force on the
// tool; reported: Rx = -F.x (positive when the soil resists travel), Ry = F.y (positive towards the
// land side: a right-hand plow's moldboard is pushed that way), Rz = F.z (positive up: a tool drawn
// into the soil has Rz < 0; seed 001 prints magnitudes, so a study comparing with it may need the
// criterion's "signs"). Mx, My, Mz: the soil's moment on the tool about the tool's reference point
// (tillage_tools.hpp: the lowest leading point of the working edge), same axes, right-handed.
//
// Bin (every rule overridable under "bin", d = mean particle diameter, w = tool width along y,
// the tool frame's extents from its mesh):
//   lateral zone of influence each side of the tool = max(depth, 6 d): a tine's surface failure zone
//     reaches about one depth sideways (Godwin and Spoor's crescent), and six grains keep the side
//     walls off a tiny test tool; bin width = w + 2 x that ("width"), plus, for a plow body, one
//     working width more on the right (-y), where the turned slice is laid (without it the slice piles
//     against the side wall and the draft keeps growing with travel);
//   bed depth (fill height) = depth + max(0.25 depth, 4 d) below the tool ("bed_depth"), so the
//     floor stays out of the compressed zone under the tool;
//   min_travel = tool length + a depth + d: the tool is in and its load can be steady; the steady window
//     is searched past it and the precision may stop the run from there; travel cap max_travel = tool
//     length + b depth + 10 d. A tine, shank, wide blade or STL tool: a = 2, b = 3 (the tool enters, the
//     failure wedge of about 1-2 depths forms, then steady travel). A plow body: a = 6, b = 9: its load
//     takes far longer to level off (presumably while the mouldboard fills: the cut slice rides up and
//     across it until as much soil is thrown clear as the share cuts). Measured on
//     plow_body_seed001_coarse.json (7 runs of 3.5-4.5 m, precision out of reach): Rx reaches 95 % of its
//     plateau 4.2-5.9 depths past the body's length at 0.27 m depth (5 seeds), 4.2 and 7.4 at 0.18 m (2
//     seeds), with an e-folding length of 2-4 depths; Ry follows the same course. The old rule (a = 2, b
//     = 3) stopped that scene's seed 1 at 1.28 m, 25 % below the plateau. b - a = 3 depths + 9 d of
//     steady travel: replaying the stop on the 0.27 m traces from min_travel, every seed stopped within
//     2.5 depths at precision 0.05 and within 2.8 at 0.02 (docs/scenes.md). bin length ("length") =
//     max_travel + 2 depth + 4 d + v^2 / g in front of where the tool's front stops, so the end wall
//     stays clear of the soil pushed ahead (the failure wedge) and of the soil flung forward (its
//     ballistic range at the tool speed v).
// Wide blade ("tool": {"type": "wide_blade"}, tillage_tools.hpp): the blade spans the bin from side
//   wall to side wall (its ends pass a diameter into each wall, where no sphere can be), and the side
//   walls are frictionless twins of the bin material (frictionless_walls.hpp), so the soil flows in
//   the vertical x-z plane as the McKyes/Reece equation assumes: no side crescents, no wall shear.
//   Bin width default max(8 d, depth / 2): with frictionless walls the width sets only how many grains
//   the draft is averaged across, not the flow. Reported besides: draft_per_width = Rx mean / bin
//   width [N/m] over the steady window, and initial_draft_per_width, the mean over the first cut, a
//   travel from depth / 4 (the passive wedge has formed: its failure needs a few per cent of the depth
//   of movement) to 1.25 depth (the soil cut, depth x travel per width, then about equals the wedge's
//   own cross-section and weighs on it as a surcharge the equation leaves out; in plane flow it has
//   nowhere to go but up the blade, so the draft keeps growing with travel). "theory": {"phi_deg", "cohesion" [Pa], "delta_deg", "adhesion" [Pa]} (the soil's
//   shear strength and the soil-tool friction, e.g. from direct_shear) adds the McKyes horizontal
//   draft per width at this rake, depth and the bed's measured bulk density (wide_blade_theory.hpp),
//   theory_draft_per_width, the ratios draft_to_theory and initial_draft_to_theory, and the rupture
//   angle theory_beta_deg.
// The tool starts outside the bin, its front one diameter behind the start wall (walls do not touch
// walls, so it passes through the wall plane and enters the soil without any initial overlap).
//
// Measurement: the tool force and moment are averaged over every `sample_travel` (default d / 4) of
// travel; the steady window of the Rx samples past min_travel is detected by MSER-5 (steady_window.hpp)
// and every component's mean, std, cv and standard error (from batch means) are taken over that same
// window. Early stop: every `check_every` (default 2 d) of travel past min_travel, the run stops as
// soon as Rx over its window is precise and level (check_steady): its standard error under `precision`
// (default 0.02) x |mean Rx| and its trend (Rx_drift, the change a line through the window predicts)
// within 2 x precision. MSER alone takes a slow rise for a window; the standard error alone then
// stops on it. Status at max_travel: "drifting" when the window's trend is beyond that bound and
// clearly there (|Rx_drift_t| >= 3; a trend within its noise is not called one, so that a precision
// set out of reach to cover a fixed travel gives "not_converged", not "drifting"), "complete" when the
// window meets both tests at the end, else "not_converged"; all keep the numbers. When MSER finds no
// steady window (the trace still drifts), the statistics are over the samples past min_travel and
// "status" is "no_steady_window".
// Saving of choice (draft_prune.hpp): "prune": {"enabled", "behind", "every"} removes spheres more
// than `behind` (default max(2 depth, 10 d)) behind the tool's rear, every `every` (default
// max(depth, 5 d)) of travel; on by default, "prune": false turns it off.
// "output": {"csv": trace of travel and the six components per sample, "vtk": {"dir", "every"}}.
// "cost": wall seconds and steps of bed preparation plus travel; "particles" is the mean sphere count
// over the travel steps (pruning lowers it), "travel_particle_steps" the exact sum.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kernel/geometry/triangle_mesh.hpp"
#include "kernel/scenes/draft_furrow.hpp"
#include "kernel/scenes/bed.hpp"
#include "kernel/scenes/scene_parts.hpp"
#include "kernel/scenes/steady_window.hpp"
#include "kernel/scenes/tillage_tools.hpp"

namespace demcal {

struct DraftBin {
  double width = 0.0, length = 0.0, bed_depth = 0.0;  // [m]
  double y_lo = 0.0;                                   // bin's -y wall [m]
};

struct DraftForceScene {
  std::string file;
  System base;  // materials, model, settings (time step resolved), floor and bin walls
  BedSpec bed;
  ToolSpec tool;
  int tool_material = 0;
  DraftBin bin;
  int side_material = 0;  // the side walls' (a frictionless twin of the bin's for a wide blade)
  // The wide blade's comparison with theory ("theory"); has_theory false when not asked for.
  bool has_theory = false;
  double theory_phi_deg = 0.0, theory_cohesion = 0.0, theory_delta_deg = 0.0, theory_adhesion = 0.0;
  double depth = 0.0, speed = 1.0;                     // [m], [m/s]
  double precision = 0.02;                             // relative standard error of Rx
  double min_travel = 0.0, max_travel = 0.0;           // [m]
  double sample_travel = 0.0, check_every = 0.0;       // [m]
  bool prune = true;
  double prune_behind = 0.0, prune_every = 0.0;        // [m]
  double critical_time_step = 0.0;
  int threads = 0;
  SceneOutputSpec output;
  DraftFurrow furrow;  // an open furrow to the right of the tool's cut (draft_furrow.hpp)
  // Tool-frame extents of the tool mesh [m].
  Vec3 tool_lo = Vec3::Zero(), tool_hi = Vec3::Zero();
};

DraftForceScene read_draft_force(const nlohmann::json& root, const std::string& file);
nlohmann::json run_draft_force(const DraftForceScene& scene);
// The names a run of `scene` reports under "measurements" (scene_table.hpp): the six components'
// statistics (Rx.mean, ..., Mz.standard_error), the angles and ratios (null where undefined), the
// rest, and for a wide blade its draft per width (and the theory's, when asked for).
std::vector<std::string> draft_force_measurement_names(const nlohmann::json& scene);
// The "status" of a stable run from the check of its Rx trace where the travel stopped (the header's
// "Status"): "complete" (precise and level), "drifting" (a trend beyond 2 x precision with |t| >= 3),
// "not_converged" (any other window) or "no_steady_window".
std::string draft_travel_status(const SteadyCheck& check);

}  // namespace demcal
