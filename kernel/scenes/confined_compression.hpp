#pragma once
// The `confined_compression` scene (oedometer): a settled bed in a rigid cylinder, loaded through a
// servo-controlled lid (lid_servo.hpp) in steps of vertical stress, then unloaded in steps; at each
// step the lid is held until its stress and height are steady, and the bulk density, the void ratio
// e = rho_s / rho_bulk - 1 and the vertical strain from the first step are recorded.
//
// Cylinder (under "container", d = mean particle diameter): `diameter` (default 20 d: ASTM D2435 asks
// for a diameter of at least 2.5 heights and of many grains), specimen `height` (default diameter / 2.5),
// `material` of the cylinder and floor and `lid_material` (default: the soil's). "compact" presses the
// bed to a target bulk density first (bed.hpp).
// Steps: "load_stresses" [Pa] (default 3, 10, 25, 50 kPa: seed 001's overburden at 0.27 m is about
// rho g z = 3 kPa) in increasing order, then "unload_stresses" (default: the loading steps below the
// largest, in reverse) in decreasing order, each below the largest load.
// Results: compression_index Cc = -de / dlog10(sigma), the least-squares slope over the loading steps;
// swelling_index Cs the same over the largest load and the unloading steps; the constrained moduli
// M = dsigma / dstrain of the last loading step (loading_modulus) and of the first unloading step
// (unloading_modulus) [Pa]; the bulk density at the largest load.
// Servo: "servo": {"fraction" 0.05, "tolerance" 0.02, "max_speed" 0.05 m/s, "max_time" 0.5 s per step};
// settled when over one check interval (a tenth of a diameter of lid travel at max_speed) the mean lid
// stress is within the tolerance and the lid moved less than d / 200. A gentler fraction than the
// shear box's: a loose bed under a few kPa creeps, and at 0.2 the lid's mean stress dithered 7 % above
// its target at 3 kPa (a tiny bed, measured), at 0.05 it held within 2 %.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kernel/scenes/bed.hpp"
#include "kernel/scenes/scene_parts.hpp"

namespace demcal {

struct ConfinedCompressionScene {
  std::string file;
  System base;  // materials, model, settings (time step resolved), floor and cylinder
  BedSpec bed;
  double diameter = 0.0, height = 0.0;  // [m]
  int lid_material = 0;
  std::vector<double> load_stresses, unload_stresses;  // [Pa]
  double servo_fraction = 0.05, servo_tolerance = 0.02, servo_max_speed = 0.05, step_max_time = 0.5;
  double particle_density = 0.0;  // [kg/m^3]
  double critical_time_step = 0.0;
  int threads = 0;
  SceneOutputSpec output;
};

ConfinedCompressionScene read_confined_compression(const nlohmann::json& root, const std::string& file);
nlohmann::json run_confined_compression(const ConfinedCompressionScene& scene);
// Fixed names, and steps.K.* for every loading and unloading step as the scene lists them.
std::vector<std::string> confined_compression_measurement_names(const nlohmann::json& scene);

}  // namespace demcal
