#include "kernel/scenes/custom_measurements.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace demcal {

namespace {

const char* const kAxes[] = {"x", "y", "z"};
const char* const kWallVectors[] = {"force", "torque", "mean_force", "mean_torque"};
const char* const kFixed[] = {"contacts.count",     "contacts.max_normal_force", "contacts.max_overlap",
                              "particles.count",    "particles.mean_z",          "particles.min_z",
                              "particles.max_z",    "particles.mean_speed",      "particles.max_speed",
                              "time",               "time_step",                 "critical_time_step"};

double number_or_nan(const nlohmann::json& j) {
  return j.is_number() ? j.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

std::vector<std::string> custom_measurement_names(const std::vector<std::string>& walls) {
  std::vector<std::string> names;
  for (const auto& w : walls)
    for (const char* v : kWallVectors)
      for (const char* a : kAxes) names.push_back("walls." + w + "." + v + "." + a);
  for (const char* f : kFixed) names.emplace_back(f);
  return names;
}

std::vector<std::string> custom_wall_names(const nlohmann::json& scene) {
  std::vector<std::string> walls;
  if (const auto w = scene.find("walls"); scene.is_object() && w != scene.end() && w->is_array())
    for (std::size_t k = 0; k < w->size(); ++k) {
      // Unnamed walls are called wall<k>, as read_custom_scene names them.
      const auto& wall = (*w)[k];
      if (wall.is_object() && wall.contains("name") && wall["name"].is_string())
        walls.push_back(wall["name"].get<std::string>());
      else
        walls.push_back("wall" + std::to_string(k));
    }
  return walls;
}

std::map<std::string, double> custom_measurements(const nlohmann::json& result) {
  std::map<std::string, double> m;
  if (const auto walls = result.find("walls"); walls != result.end() && walls->is_object())
    for (const auto& [name, w] : walls->items())
      for (const char* v : kWallVectors) {
        if (!w.contains(v) || !w[v].is_array() || w[v].size() != 3) continue;
        for (int a = 0; a < 3; ++a) m["walls." + name + "." + v + "." + kAxes[a]] = number_or_nan(w[v][a]);
      }

  double count = 0, max_force = 0, max_overlap = 0;
  if (const auto c = result.find("contacts"); c != result.end() && c->is_array())
    for (const auto& e : *c) {
      ++count;
      max_force = std::max(max_force, number_or_nan(e.value("max_normal_force", nlohmann::json())));
      max_overlap = std::max(max_overlap, number_or_nan(e.value("max_overlap", nlohmann::json())));
    }
  m["contacts.count"] = count;
  m["contacts.max_normal_force"] = max_force;
  m["contacts.max_overlap"] = max_overlap;

  const double nan = std::numeric_limits<double>::quiet_NaN();
  double n = 0, sum_z = 0, min_z = nan, max_z = nan, sum_speed = 0, max_speed = nan;
  if (const auto p = result.find("particles"); p != result.end() && p->is_array())
    for (const auto& q : *p) {
      const double z = number_or_nan(q["position"][2]);
      const auto& v = q["velocity"];
      const double speed = std::sqrt(std::pow(number_or_nan(v[0]), 2) + std::pow(number_or_nan(v[1]), 2) +
                                     std::pow(number_or_nan(v[2]), 2));
      ++n;
      sum_z += z;
      sum_speed += speed;
      // std::fmin/fmax skip the NaN start value.
      min_z = std::fmin(min_z, z);
      max_z = std::fmax(max_z, z);
      max_speed = std::fmax(max_speed, speed);
    }
  m["particles.count"] = n;
  m["particles.mean_z"] = n > 0 ? sum_z / n : nan;
  m["particles.min_z"] = min_z;
  m["particles.max_z"] = max_z;
  m["particles.mean_speed"] = n > 0 ? sum_speed / n : nan;
  m["particles.max_speed"] = max_speed;
  for (const char* k : {"time", "time_step", "critical_time_step"})
    m[k] = number_or_nan(result.value(k, nlohmann::json()));
  return m;
}

}  // namespace demcal
