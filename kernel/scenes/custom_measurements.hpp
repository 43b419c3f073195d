#pragma once
// The measurements of the custom scene: it reports raw states (walls, contact episodes, particles),
// and these are the named scalars targets and criteria refer to. For every wall NAME (unnamed walls
// are wall<k>, k their index in "walls") and axis A in x, y, z:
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

namespace demcal {

// The names above for a custom scene with these wall names.
std::vector<std::string> custom_measurement_names(const std::vector<std::string>& walls);
// The wall names of a custom scene as written (the scene need not read): "name", or wall<k>.
std::vector<std::string> custom_wall_names(const nlohmann::json& scene);

// The values from a custom scene's result (run_custom_scene); a missing number is NaN.
std::map<std::string, double> custom_measurements(const nlohmann::json& result);

}  // namespace demcal
