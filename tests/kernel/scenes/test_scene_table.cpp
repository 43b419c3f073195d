// The scene table: one entry per virtual test, used by `demcal simulate`, the campaign runner and
// `demcal validate`. Each scene's test checks its declared measurement names against a real run
// (scene_test_support.hpp); here, what needs no run.
#include <gtest/gtest.h>

#include <set>

#include "kernel/common/input_error.hpp"
#include "kernel/scenes/scene_table.hpp"

namespace demcal {
namespace {

using nlohmann::json;

TEST(SceneTable, ListsEveryTestOnceInOrder) {
  EXPECT_EQ(scene_names(), "custom, angle_of_repose, penetration, draft_force, lining, direct_shear, confined_compression");
  for (const SceneEntry& e : scene_table()) {
    EXPECT_EQ(find_scene(e.name), &e);
    const std::vector<std::string> names = e.measurement_names(json::object());
    EXPECT_FALSE(names.empty()) << e.name;
    EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size()) << e.name;
  }
  EXPECT_EQ(find_scene("repose"), nullptr);
}

TEST(SceneTable, UnknownTestNamesTheKnownOnes) {
  try {
    run_scene_file({{"test", "repose"}}, "scene.json");
    FAIL() << "ran an unknown test";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "scene.json: /test: unknown test 'repose'; known: custom, angle_of_repose, "
                                     "penetration, draft_force, lining, direct_shear, confined_compression");
  }
}

TEST(SceneTable, CustomNamesComeFromTheWallsAsWritten) {
  const json scene = {{"test", "custom"},
                      {"walls", json::array({{{"name", "floor"}, {"type", "plane"}}, {{"type", "plane"}}})}};
  const std::vector<std::string> names = find_scene("custom")->measurement_names(scene);
  const std::set<std::string> set(names.begin(), names.end());
  for (const char* n : {"walls.floor.force.x", "walls.floor.mean_torque.z", "walls.wall1.mean_force.y",
                        "contacts.count", "particles.max_speed", "critical_time_step"})
    EXPECT_TRUE(set.count(n)) << n;
  EXPECT_EQ(names.size(), 2u * 4u * 3u + 12u);  // 2 walls x 4 vectors x 3 axes, and the fixed names
}

TEST(SceneTable, LiningNamesEveryMarkerComponent) {
  const std::vector<std::string> names = find_scene("lining")->measurement_names(json::object());
  const std::set<std::string> set(names.begin(), names.end());
  for (int k = 1; k <= 12; ++k)
    for (const char* c : {".dx", ".dy"}) EXPECT_TRUE(set.count("markers." + std::to_string(k) + c)) << k << c;
  EXPECT_FALSE(set.count("markers.13.dx"));
}

TEST(SceneTable, BuiltInMeasurementsAreTheNumbersOfTheirObject) {
  const json result = {{"test", "draft_force"},
                       {"measurements", {{"Rx", {{"mean", 2.0}, {"std", 0.5}}}, {"psi_deg", nullptr},
                                         {"window", {1, 2}}, {"at_rest", true}, {"travel", 0.25}}}};
  const std::map<std::string, double> m = scene_measurements(result);
  EXPECT_EQ(m, (std::map<std::string, double>{{"Rx.mean", 2.0}, {"Rx.std", 0.5}, {"travel", 0.25}}));
}

}  // namespace
}  // namespace demcal
