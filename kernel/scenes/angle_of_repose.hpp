#pragma once
// The `angle_of_repose` scene: a lifting-cylinder test. A cylinder standing on a rough base is filled
// with a settled bed, then lifted at `lift_speed`; the released material slumps into a heap whose
// angle is fitted from its free surface (surface_fit.hpp).
//
// Geometry (d = mean particle diameter; every default is overridable in "cylinder" and "base"):
//  - cylinder: inside diameter D = 20 d, bed fill height = D (aspect 1; the settled bed is struck off
//    or topped up to it, bed.hpp), wall height 1.5 x fill height;
//  - rough base: a square lattice of fixed spheres of the bed's material and mean radius, touching,
//    resting on a plane z = 0, over a disk of radius 1.5 D (a 20-degree heap of this volume spreads to
//    about 1.3 D); the plane beyond catches what runs off. The base is rough by geometry, with the same
//    interaction as the bed, so no extra material is needed;
//  - lift: the cylinder moves up at lift_speed (default 0.05 m/s) until its bottom edge is one particle
//    diameter above the highest particle, then the heap runs until at rest: kinetic energy of the
//    particles over the base below `rest.ke_fraction` (default 1e-4) of their potential energy above
//    the base, or `rest.max_time` (default lift time + 3 s).
// Measurement: the particle tops seen from above (surface_fit.hpp), a line fitted per azimuth sector (8)
// through those in 25 %-75 % of the heap radius (heap radius: where the mean surface drops to one
// diameter above the base; profile bins of d). Reports repose_angle_deg (mean), repose_angle_std_deg (over sectors), heap_height,
// heap_radius, and the bed's bulk density and porosity before the lift.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kernel/scenes/bed.hpp"
#include "kernel/scenes/scene_parts.hpp"
#include "kernel/scenes/surface_fit.hpp"

namespace demcal {

struct AngleOfReposeScene {
  std::string file;
  System base;               // materials, model, settings (time step resolved), walls, fixed base spheres
  BedSpec bed;
  int cylinder_wall = 0;     // index in base.walls
  double lift_speed = 0.05;  // [m/s]
  double base_z = 0.0;       // top of the rough base [m]
  double base_radius = 0.0;  // [m]
  double rest_ke_fraction = 1e-4;
  double max_time = 0.0;     // [s] after the lift starts
  SurfaceFitOptions fit;
  double critical_time_step = 0.0;
  int threads = 0;
  SceneOutputSpec output;
};

AngleOfReposeScene read_angle_of_repose(const nlohmann::json& root, const std::string& file);
nlohmann::json run_angle_of_repose(const AngleOfReposeScene& scene);
// The numbers a complete run reports under "measurements" (scene_table.hpp).
std::vector<std::string> angle_of_repose_measurement_names();

}  // namespace demcal
