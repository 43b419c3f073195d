#pragma once
// A scene's result JSON as the named scalars that targets and criteria refer to, and its series.
// Which names each scene reports, and how they are taken from its result, is the scene table's
// (kernel/scenes/scene_table.hpp; the custom scene's names: kernel/scenes/custom_measurements.hpp).
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "db/records.hpp"
#include "kernel/scenes/custom_measurements.hpp"

namespace demcal::calibration {

std::map<std::string, double> scene_measurements(const nlohmann::json& result);

// A scene's "series" object (draft_force: force_trace; penetration: force_depth), one record per
// member holding its arrays, named `prefix` + member name.
std::vector<db::SeriesRecord> scene_series(const nlohmann::json& result, const std::string& prefix);

using demcal::custom_measurement_names;

}  // namespace demcal::calibration
