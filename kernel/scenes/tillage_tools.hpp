#pragma once
// Parametric tillage tool meshes for the draft_force scene, each a union of closed, outward-wound
// solids (thickened surface patches) in the tool frame: x = travel direction, z up, y to the left of
// travel (the land side of a right-hand plow). The origin is the tool's reference point, the lowest
// leading point of the working edge: the tine's bottom front edge at mid-width, the strip-till
// point's tip, the plow's share point (front end of the share edge, on the landside). Lengths in m,
// angles in degrees.
//
// tine: a flat blade of `width` (along y) and `thickness`, raked `rake_deg` from vertical (0 =
//   vertical; positive leans the top back, so the face lifts the soil), `height` along z.
// wide_blade: a flat blade spanning the soil bin from side wall to side wall, for plane flow (the
//   McKyes/Reece wide-blade case, wide_blade_theory.hpp): the tine's plate with the rake given as
//   `rake_angle_deg`, the blade's angle to the horizontal in front of it (McKyes' alpha: 90 = vertical,
//   smaller leans the top back), `thickness` and `height`. Its width is the bin's, so the draft_force
//   scene builds its mesh once the bin is sized (ToolSpec::spans_bin).
// strip_till_shank: seed 000 names the strip-till working body but prints no dimensions (only the
//   soil, the particle shapes and the speeds), so the proportions are those of common strip-till
//   row-unit shanks, every one a parameter: a 25 mm thick shank and a 50 mm wide, 120 mm long point
//   lifted 20 deg from the horizontal. Kept: the narrow point leading a narrow shank, the point's lift
//   angle, the shank's backward sweep. Simplified: the curved shank is two straight segments (the
//   lower one swept back `shank_rake_deg` from vertical for `lower_height`, the upper one vertical),
//   no fertiliser tube, no row cleaners, coulter or closing discs.
// plow_body: seed 001's semi-screw body. The working surface is a ruled surface of horizontal
//   generatrices: the generatrix at height z starts on the landside edge at (x_L(z), 0, z) and runs
//   back and to the right at the angle theta(z) to the furrow wall (the -x direction) until it is
//   `width` to the right (y = -width). The landside edge x_L(z) is a circular arc in the plane y = 0
//   whose slope to the furrow bottom turns from `share_lift_deg` (27 deg: the share angle to the
//   furrow bottom) at z = 0 to `top_lift_deg` at z = `height`. theta(z) = `share_edge_deg` (40 deg:
//   the share angle to the furrow wall) up to `share_height` (the share), then rises quadratically to
//   `top_edge_deg` at the top: a semi-screw body (cylindrical: constant theta; screw: a large rise).
//   The surface is thickened by `thickness` behind its working face; a landside plate (`landside_length`
//   x `landside_height` x `thickness`) lies on the plane y = 0 behind the share point.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "kernel/geometry/triangle_mesh.hpp"
#include "kernel/json/json_reader.hpp"

namespace demcal {

struct TineShape {
  double width = 0.05, thickness = 0.01, rake_deg = 0.0, height = 0.2;
};

struct StripTillShape {
  double point_width = 0.05, point_length = 0.12, point_lift_deg = 20.0, point_thickness = 0.012;
  double shank_thickness = 0.025, shank_chord = 0.06, shank_rake_deg = 30.0, lower_height = 0.15;
  double height = 0.45;  // of the shank top above the point tip
};

struct PlowShape {
  double width = 0.35;           // working width, along y
  double share_lift_deg = 27.0;  // share angle to the furrow bottom
  double share_edge_deg = 40.0;  // share angle to the furrow wall
  double top_lift_deg = 100.0;   // slope of the landside edge at the top (past vertical: the top overhangs)
  double top_edge_deg = 50.0;    // generatrix angle to the furrow wall at the top
  double share_height = 0.08, height = 0.42, thickness = 0.01;
  double landside_length = 0.45, landside_height = 0.12;
  int rows = 16, columns = 8;    // facets of the ruled surface: up the landside edge, along the generatrices
};

geometry::TriangleMesh tine_mesh(const TineShape& s);
geometry::TriangleMesh strip_till_shank_mesh(const StripTillShape& s);
geometry::TriangleMesh plow_body_mesh(const PlowShape& s);

// Point of the plow's working surface at height fraction u in [0, 1] (z = u height) and fraction v
// in [0, 1] along the generatrix (v = 1: y = -width), in the tool frame. Exposed for the tests.
Vec3 plow_surface_point(const PlowShape& s, double u, double v);

// A tool read from "tool": {"type": ...}: its mesh in the tool frame, for the draft_force scene.
// Each builder reads its own keys; `depth` sets the default height so the tool stands clear of the
// surface, `scene_dir` resolves an STL path. Errors go to `r` with their JSON paths.
struct ToolSpec {
  std::string type;
  geometry::TriangleMesh mesh;
  bool symmetric = false;  // mirror-symmetric about y = 0 (the tine): mean Ry is zero in expectation
  double throw_right = 0.0;  // [m] the tool moves soil this far sideways to the right (-y): a plow's slice
  // [m] y of the right (-y) edge of the soil the tool cuts, in its frame: a plow body's share wing tip
  // at -width; unset for the others, whose cut ends where their mesh does.
  std::optional<double> cut_right;
  // The draft_force scene's default travel, past the tool's own length, in working depths
  // (draft_force.hpp): the load cannot be steady before `transient_depths` (min_travel), and the travel
  // stops at `cap_depths` (max_travel). A plow body's are longer: its mouldboard fills with soil first.
  double transient_depths = 2.0, cap_depths = 3.0;
  // A wide blade: no mesh yet; the scene sets blade.width from the bin and builds tine_mesh(blade).
  bool spans_bin = false;
  TineShape blade;
  nlohmann::json parameters;  // what was built, echoed in the result
};
ToolSpec read_tool(JsonReader& r, const nlohmann::json& tool, const std::string& path, double depth,
                   const std::string& scene_dir);

}  // namespace demcal
