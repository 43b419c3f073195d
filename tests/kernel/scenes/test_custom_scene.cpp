// The custom scene: the watchdog ends a run whose step is 20x too large with a reason; the same
// input gives the same output; bad input is refused with the file, the JSON path and what was
// expected.
#include <gtest/gtest.h>

#include <random>

#include "kernel/common/input_error.hpp"
#include "kernel/contact/registry.hpp"
#include "kernel/scenes/custom_scene.hpp"
#include "tests/kernel/scenes/scene_test_support.hpp"

namespace demcal {
namespace {

using nlohmann::json;

// A box of `n` soft spheres dropped onto a floor, in JSON.
json falling_box(int n, double step_factor, bool allow_above = false) {
  json scene = {
      {"test", "custom"},
      {"duration", 0.02},
      {"time_step", {{"factor", step_factor}, {"allow_above_critical", allow_above}}},
      {"materials", {{"soil", {{"density", 2600}, {"young", 3e7}, {"poisson", 0.3}}}}},
      {"interactions", json::array({{{"between", {"soil", "soil"}}, {"restitution", 0.3}, {"friction", 0.5}, {"rolling_friction", 0.1}}})},
      {"model", {{"normal", "hertz"}, {"tangential", "mindlin"}, {"adhesion", "none"}, {"rolling", "constant_torque"}}},
      {"walls", json::array({{{"name", "floor"}, {"type", "plane"}, {"point", {0, 0, 0}}, {"normal", {0, 0, 1}}}})},
      {"output", {{"contacts", false}}}};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> jitter(-1e-4, 1e-4);
  json particles = json::array();
  const int side = int(std::ceil(std::cbrt(n)));
  for (int k = 0; k < n; ++k) {
    const double x = (k % side) * 0.0105, y = ((k / side) % side) * 0.0105, z = 0.0051 + (k / (side * side)) * 0.0105;
    particles.push_back({{"material", "soil"}, {"radius", 0.005}, {"position", {x + jitter(rng), y + jitter(rng), z}}, {"velocity", {0, 0, -0.5}}});
  }
  scene["particles"] = particles;
  return scene;
}

TEST(Watchdog, StepTwentyTimesTooLargeEndsUnstableWithReason) {
  const json out = run_custom_scene(read_custom_scene(falling_box(64, 4.0, true), "box.json"));
  EXPECT_EQ(out["status"], "unstable");
  const std::string reason = out["reason"];
  EXPECT_NE(reason.find("particle"), std::string::npos) << reason;
  EXPECT_NE(reason.find("at step"), std::string::npos) << reason;
  for (const auto& p : out["particles"])
    for (const auto& c : p["position"]) EXPECT_TRUE(c.is_number());
}

TEST(TimeStep, ValueAboveCriticalIsRefused) {
  json scene = falling_box(8, 0.2);
  scene["time_step"] = {{"value", 1.0}};
  try {
    read_custom_scene(scene, "box.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("box.json: /time_step/value: time step 1 s is above the critical step"),
              std::string::npos) << e.what();
  }
}

TEST(Determinism, SameInputGivesIdenticalOutput) {
  // Enough particles that the loops run on every thread.
  const json scene = falling_box(4096, 0.2);
  json a = run_custom_scene(read_custom_scene(scene, "box.json"));
  json b = run_custom_scene(read_custom_scene(scene, "box.json"));
  a.erase("cost");
  b.erase("cost");
  EXPECT_EQ(a.dump(), b.dump());
  testing::expect_declared_measurements(scene, a);
}

std::string error_of(const json& scene) {
  try {
    read_custom_scene(scene, "scene.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CustomSceneInput, UnknownModelNameNamesSlotAndKnownModels) {
  json scene = falling_box(1, 0.2);
  scene["model"]["normal"] = "herz";
  EXPECT_EQ(error_of(scene), "scene.json: /model/normal: unknown normal model 'herz'; known: hertz, linear_spring_dashpot, hysteretic_linear_spring");
}

TEST(CustomSceneInput, NegativeRadiusNamesParticle) {
  json scene = falling_box(3, 0.2);
  scene["particles"][2]["radius"] = -0.01;
  EXPECT_EQ(error_of(scene), "scene.json: /particles/2/radius: must be > 0, got -0.01");
}

TEST(CustomSceneInput, MissingStlNamesWallAndFile) {
  json scene = falling_box(1, 0.2);
  scene["walls"].push_back({{"name", "tool"}, {"type", "mesh"}, {"stl", "no_such_tool.stl"}});
  const std::string e = error_of(scene);
  EXPECT_NE(e.find("scene.json: /walls/1/stl: "), std::string::npos) << e;
  EXPECT_NE(e.find("no_such_tool.stl"), std::string::npos) << e;
}

TEST(CustomSceneInput, EveryMistakeIsReportedAtOnce) {
  json scene = falling_box(2, 0.2);
  scene["particles"][0]["radius"] = 0;
  scene["particles"][1]["positon"] = {0, 0, 0};
  scene["model"]["rolling"] = "epsd2";
  const std::string e = error_of(scene);
  // One message, one line per mistake in JSON-path order, each with the file.
  EXPECT_EQ(e, "scene.json: /model/rolling: unknown rolling model 'epsd2'; known: " +
                   contact::known_models(contact::Slot::Rolling) +
                   "\nscene.json: /particles/0/radius: must be > 0, got 0\n"
                   "scene.json: /particles/1/positon: unknown key 'positon'; known: material, radius, position, "
                   "velocity, angular_velocity, fixed");
}

TEST(CustomSceneInput, MissingInteractionIsNamed) {
  json scene = falling_box(1, 0.2);
  scene["materials"]["steel"] = {{"density", 7800}, {"young", 2e11}, {"poisson", 0.3}};
  scene["walls"][0]["material"] = "steel";
  const std::string e = error_of(scene);
  EXPECT_NE(e.find("/interactions: no interaction between 'soil' and 'steel'"), std::string::npos) << e;
}

}  // namespace
}  // namespace demcal
