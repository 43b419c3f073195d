// The oedometer on a tiny bed (about 370 spheres of 6 mm in a ring 10 grains across), loaded to 3, 10
// and 25 kPa and unloaded to 10 and 3: the bed grows denser with every load, unloading is stiffer
// than loading and recovers less than the loading compressed, and bad steps are refused.
#include <gtest/gtest.h>

#include "kernel/common/input_error.hpp"
#include "kernel/scenes/confined_compression.hpp"
#include "kernel/scenes/scene_table.hpp"
#include "tests/kernel/scenes/scene_test_support.hpp"

namespace demcal {
namespace {

using nlohmann::json;

// A smooth ring (no side friction: the lid's stress is the specimen's), E = 2e7 Pa as in the shear box
// test; the ring's 10 d diameter (default 20 d) keeps the test to about two seconds.
json oedometer_scene() {
  return {{"test", "confined_compression"},
          {"materials", {{"soil", {{"density", 2650}, {"young", 2e7}, {"poisson", 0.3}}},
                         {"smooth", {{"density", 7800}, {"young", 2e7}, {"poisson", 0.3}}}}},
          {"interactions", {{{"between", {"soil", "soil"}}, {"restitution", 0.3}, {"friction", 0.5}, {"rolling_friction", 0.1}},
                            {{"between", {"soil", "smooth"}}, {"restitution", 0.3}, {"friction", 0.0}}}},
          {"model", {{"rolling", "constant_torque"}}},
          {"particles", {{"material", "soil"}, {"radius_range", {0.0027, 0.0033}}}},
          {"container", {{"diameter", 0.06}, {"height", 0.03}, {"material", "smooth"}}},
          {"load_stresses", {3e3, 10e3, 25e3}},
          {"seed", 3},
          {"cache", false}};
}

// One test for both checks: ctest runs every test in its own process, so a shared fixture would run
// the bed once per test.
TEST(ConfinedCompression, DensityRisesWithStressUnloadingStiffer) {
  const json result = run_scene_file(oedometer_scene(), "oedometer.json");
  ASSERT_EQ(result["status"], "complete") << result["reason"];
  testing::expect_declared_measurements(oedometer_scene(), result);
  const json& steps = result["measurements"]["steps"];
  ASSERT_EQ(steps.size(), 5u);  // three loads, then the default unloading 10 and 3 kPa
  for (const char* k : {"2", "3"}) {
    const std::string before = std::to_string(std::stoi(k) - 1);
    EXPECT_GT(steps[k]["bulk_density"].get<double>(), steps[before]["bulk_density"].get<double>()) << k;
    EXPECT_LT(steps[k]["void_ratio"].get<double>(), steps[before]["void_ratio"].get<double>()) << k;
  }
  // The servo held each step within its 2 % tolerance.
  const double targets[5] = {3e3, 10e3, 25e3, 10e3, 3e3};
  for (int k = 0; k < 5; ++k)
    EXPECT_NEAR(steps[std::to_string(k + 1)]["stress"].get<double>(), targets[k], 0.02 * targets[k]) << k;
  EXPECT_GT(result["measurements"]["compression_index"].get<double>(), 0.0);

  // Unloading is stiffer than loading.
  const json& m = result["measurements"];
  EXPECT_GT(m["unloading_modulus"].get<double>(), m["loading_modulus"].get<double>());
  EXPECT_LT(m["swelling_index"].get<double>(), m["compression_index"].get<double>());
  // Back at 3 kPa the bed stays denser than it was at 3 kPa on the way up: part of the compression
  // was rearrangement, which unloading does not undo.
  EXPECT_GT(m["steps"]["5"]["bulk_density"].get<double>(), m["steps"]["1"]["bulk_density"].get<double>());
}

TEST(ConfinedCompressionInput, StepsOutOfOrderNameTheirPath) {
  json scene = oedometer_scene();
  scene["load_stresses"] = {3e3, 25e3, 10e3};
  try {
    read_confined_compression(scene, "oedometer.json");
    FAIL() << "accepted loads out of order";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "oedometer.json: /load_stresses/2: expected stresses in increasing order, got 10000.0 after 25000.0");
  }
  scene = oedometer_scene();
  scene["unload_stresses"] = {30e3};
  try {
    read_confined_compression(scene, "oedometer.json");
    FAIL() << "accepted an unloading step above the largest load";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "oedometer.json: /unload_stresses/0: must be below the largest load (25000.0 Pa), got 30000.0");
  }
}

}  // namespace
}  // namespace demcal
