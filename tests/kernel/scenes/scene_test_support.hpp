#pragma once
// Checks the scene tests share.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "kernel/scenes/scene_table.hpp"

namespace demcal::testing {

// The measurements a run of `scene` reported are exactly those its scene-table entry declares before
// the run: every reported name is declared, and every declared name is reported, or null in the result
// (a value the run leaves undefined, such as a draft angle of a zero force).
inline void expect_declared_measurements(const nlohmann::json& scene, const nlohmann::json& result) {
  const SceneEntry* entry = find_scene(scene.value("test", std::string()));
  ASSERT_NE(entry, nullptr) << scene.value("test", std::string());
  const std::vector<std::string> list = entry->measurement_names(scene);
  const std::set<std::string> declared(list.begin(), list.end());
  EXPECT_EQ(declared.size(), list.size()) << "a name is declared twice";
  const std::map<std::string, double> reported = scene_measurements(result);
  for (const auto& [name, value] : reported) EXPECT_TRUE(declared.count(name)) << "reported, not declared: " << name;
  for (const std::string& name : declared) {
    if (reported.count(name)) continue;
    std::string pointer = "/measurements/" + name;
    for (char& c : pointer)
      if (c == '.') c = '/';
    const nlohmann::json::json_pointer at(pointer);
    EXPECT_TRUE(result.contains(at) && result[at].is_null()) << "declared, not reported: " << name;
  }
}

// The draft tests' vertical blade (tine, 50 mm wide) pulled through a tiny, coarse, soft,
// cohesionless bed of 12 mm spheres (E = 10 MPa) in a bin of the given width, 0.62 m long and
// 0.075 m deep, over 0.25 m of travel on one thread with the precision out of reach (every run
// covers the same travel), beds cached in `cache_dir`. The bin's dimensions are given so that one
// cached bed serves every run of a test.
inline nlohmann::json small_tine_draft_scene(double depth, double speed, const std::string& cache_dir, double bin_width = 0.13) {
  return {{"test", "draft_force"},
          {"materials", {{"soil", {{"density", 2600}, {"young", 1e7}, {"poisson", 0.3}}},
                         {"steel", {{"density", 7800}, {"young", 2e11}, {"poisson", 0.3}}}}},
          {"interactions", {{{"between", {"soil", "soil"}}, {"restitution", 0.3}, {"friction", 0.5}, {"rolling_friction", 0.1}},
                            {{"between", {"soil", "steel"}}, {"restitution", 0.3}, {"friction", 0.3}, {"rolling_friction", 0.05}}}},
          {"model", {{"rolling", "constant_torque"}}},
          {"particles", {{"material", "soil"}, {"radius_range", {0.0054, 0.0066}}}},
          {"tool", {{"type", "tine"}, {"width", 0.05}, {"material", "steel"}}},
          {"bin", {{"width", bin_width}, {"length", 0.62}, {"bed_depth", 0.075}}},
          {"depth", depth},
          {"speed", speed},
          {"max_travel", 0.25},
          {"threads", 1},  // two threads on a loaded 2-core machine spin at every barrier
          {"precision", 1e-6},  // never reached: every run covers the same travel
          {"seed", 5},
          {"cache", {{"dir", cache_dir}}}};
}

}  // namespace demcal::testing
