#pragma once
// The `penetration` scene: a 30-degree cone penetrometer (ASABE S313: 30-degree included angle, base
// diameter 20.27 mm with a 15.88 mm shaft, or 12.83 mm with a 9.53 mm shaft; any other base diameter may
// be given, the shaft then being 0.78 of it) pushed down at `speed` (default 0.03 m/s) into a settled bed.
//
// Container: a cylinder on a floor, diameter max(4 x cone base diameter, cone base diameter + 12 d)
// (d = mean particle diameter) so the cone's disturbed zone (a few base diameters in granular beds)
// stays clear of the wall while tiny test beds stay small; bed fill height = cone length + max_depth +
// 6 d, so the cone stops at least 6 d above the floor. Both are overridable ("container").
// The cone starts with its apex one particle diameter above the bed surface (mean column top, see
// bed.hpp), or a quarter diameter above the highest sphere if that is higher, and travels until its base is `max_depth` (default 1 base diameter) below the surface.
// Recorded: the wall force's z component (the soil's resistance, force on the cone) against the depth of
// the apex and of the cone base below the surface, averaged over every `sample_depth` (default d / 4)
// of travel. cone_index_kPa = mean force over the base-depth window (default [0, max_depth]: cone fully
// inserted) / base area / 1000; max_force [N] over the whole curve. "output": {"csv": path} writes the curve.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kernel/geometry/triangle_mesh.hpp"
#include "kernel/scenes/bed.hpp"
#include "kernel/scenes/scene_parts.hpp"

namespace demcal {

// Closed cone-and-shaft surface, apex at the origin pointing down (-z), base at z = cone length,
// shaft up to z = cone length + shaft_length; `segments` facets around. Outward winding.
geometry::TriangleMesh cone_penetrometer_mesh(double base_diameter, double shaft_diameter, double shaft_length,
                                              double included_angle_deg = 30.0, int segments = 32);

struct PenetrationScene {
  std::string file;
  System base;  // materials, model, settings (time step resolved), floor and container walls
  BedSpec bed;
  double base_diameter = 0.02027, shaft_diameter = 0.01588;  // [m]
  double cone_length = 0.0;   // [m], apex to base
  double speed = 0.03;        // [m/s]
  double max_depth = 0.0;     // of the cone base below the surface [m]
  double window_lo = 0.0, window_hi = 0.0;  // base-depth window of the cone index [m]
  double sample_depth = 0.0;  // [m] of travel per curve point
  int tool_material = 0;
  double critical_time_step = 0.0;
  int threads = 0;
  SceneOutputSpec output;
};

PenetrationScene read_penetration(const nlohmann::json& root, const std::string& file);
nlohmann::json run_penetration(const PenetrationScene& scene);
// The numbers a complete run reports under "measurements" (scene_table.hpp).
std::vector<std::string> penetration_measurement_names();

}  // namespace demcal
