#include "calibration/scoring/measurements.hpp"

#include "kernel/scenes/scene_table.hpp"

namespace demcal::calibration {

std::map<std::string, double> scene_measurements(const nlohmann::json& result) {
  return demcal::scene_measurements(result);
}

std::vector<db::SeriesRecord> scene_series(const nlohmann::json& result, const std::string& prefix) {
  std::vector<db::SeriesRecord> out;
  if (const auto s = result.find("series"); s != result.end() && s->is_object())
    for (const auto& [name, data] : s->items()) out.push_back({prefix + name, data});
  return out;
}

}  // namespace demcal::calibration
