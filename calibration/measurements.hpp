#pragma once
// Flattening a scene's result JSON into the named scalars that targets and criteria refer to.
//
// A scene that reports a "measurements" object (angle_of_repose: repose_angle_deg, heap_height,
// ...; penetration) gives each number in it under its own name, nested objects joined with dots.
//
// The custom scene reports, for every wall NAME and axis A in x, y, z:
//   walls.NAME.force.A, walls.NAME.torque.A             final step [N], [N m]
//   walls.NAME.mean_force.A, walls.NAME.mean_torque.A   averaged over all steps
// and
//   contacts.count                 contact episodes recorded (0 when the scene disables them)
//   contacts.max_normal_force      largest normal force of any episode [N] (0 without contacts)
//   contacts.max_overlap           largest overlap of any episode [m] (0 without contacts)
//   particles.count
//   particles.mean_z, particles.min_z, particles.max_z          final positions [m]
//   particles.mean_speed, particles.max_speed                   final speeds [m/s]
//   time, time_step, critical_time_step                         [s]
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "db/records.hpp"

namespace demcal::calibration {

std::map<std::string, double> scene_measurements(const nlohmann::json& result);

// A scene's "series" object (draft_force: force_trace; penetration: force_depth), one record per
// member holding its arrays, named `prefix` + member name.
std::vector<db::SeriesRecord> scene_series(const nlohmann::json& result, const std::string& prefix);

// The wall-dependent and fixed names above for a custom scene with these wall names.
std::vector<std::string> custom_measurement_names(const std::vector<std::string>& walls);

}  // namespace demcal::calibration
