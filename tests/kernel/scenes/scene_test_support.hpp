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

}  // namespace demcal::testing
