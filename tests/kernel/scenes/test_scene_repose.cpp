// The lifting-cylinder repose test on a tiny bed (about 900 spheres in a cylinder of 10 diameters):
// frictionless spheres without rolling resistance slump to a low heap, frictional ones stand steeper,
// and wet ones (capillary bridges) steeper than dry ones.
#include <gtest/gtest.h>

#include "kernel/scenes/scene_table.hpp"
#include "tests/kernel/scenes/scene_test_support.hpp"

namespace demcal {
namespace {

nlohmann::json repose_scene(double friction, double rolling_friction) {
  return {{"test", "angle_of_repose"},
          {"materials", {{"soil", {{"density", 2600}, {"young", 5e6}, {"poisson", 0.3}}}}},
          {"interactions", {{{"between", {"soil", "soil"}}, {"restitution", 0.3}, {"friction", friction},
                             {"rolling_friction", rolling_friction}}}},
          {"model", {{"rolling", "constant_torque"}}},
          {"particles", {{"material", "soil"}, {"radius_range", {0.0045, 0.0055}}}},
          {"cylinder", {{"diameter", 0.1}, {"lift_speed", 0.1}}},
          {"seed", 3},
          {"cache", false}};
}

// The two runs are separate tests so each stays well under 30 s; their thresholds leave a gap of
// 3 degrees between them, so together they say that friction raises the angle.
TEST(AngleOfRepose, SmoothSpheresGiveALowAngle) {
  const nlohmann::json smooth = run_scene_file(repose_scene(0.0, 0.0), "smooth.json");
  ASSERT_NE(smooth["status"], "unstable") << smooth.dump(1);
  // Smooth spheres may spread too thin to leave a flank at all; that counts as angle zero.
  const double angle = smooth["status"] == "complete" ? smooth["measurements"]["repose_angle_deg"].get<double>() : 0.0;
  EXPECT_LT(angle, 14.0);
  EXPECT_LT(smooth["measurements"]["heap_height"].get<double>(), 0.04);
}

TEST(AngleOfRepose, FrictionRaisesTheAngle) {
  const nlohmann::json rough = run_scene_file(repose_scene(0.5, 0.1), "rough.json");
  ASSERT_EQ(rough["status"], "complete") << rough.dump(1);
  EXPECT_GT(rough["measurements"]["repose_angle_deg"].get<double>(), 17.0);
  EXPECT_GT(rough["measurements"]["heap_height"].get<double>(), 0.04);
  // The heap stands on the base inside its disk and the result carries the common shape.
  EXPECT_LT(rough["measurements"]["heap_radius"].get<double>(), 0.15 + 1e-9);
  for (const char* key : {"wall_seconds", "steps", "particles", "particle_steps_per_second"})
    EXPECT_TRUE(rough["cost"].contains(key)) << key;
  EXPECT_GT(rough["time_step"].get<double>(), 0.0);
  testing::expect_declared_measurements(repose_scene(0.5, 0.1), rough);
}

// Capillary bridges (moisture 2 %) on the same spheres at the same friction stand a steeper heap than
// dry ones. The surface tension is seven times water's, so that a bridge pulls about as hard as a
// sphere weighs (water's bridges between 1 cm spheres pull 0.15 of the weight, and raise this heap by
// about 1 degree, within its packing noise). Measured: 24.9 deg dry, 34.0 deg wet.
TEST(AngleOfRepose, WetSpheresStandSteeperThanDryOnes) {
  nlohmann::json dry = repose_scene(0.3, 0.05);
  dry["model"]["adhesion"] = "capillary";
  nlohmann::json wet = dry;
  wet["interactions"][0]["moisture_content"] = 0.02;
  wet["interactions"][0]["surface_tension"] = 0.5;
  const nlohmann::json dry_heap = run_scene_file(dry, "dry.json"), wet_heap = run_scene_file(wet, "wet.json");
  ASSERT_EQ(dry_heap["status"], "complete") << dry_heap.dump(1);
  ASSERT_EQ(wet_heap["status"], "complete") << wet_heap.dump(1);
  EXPECT_GT(wet_heap["measurements"]["repose_angle_deg"].get<double>(),
            dry_heap["measurements"]["repose_angle_deg"].get<double>() + 4.0);
}

TEST(AngleOfRepose, UnknownKeyIsAnError) {
  nlohmann::json scene = repose_scene(0.5, 0.1);
  scene["cylinder"]["diamter"] = 0.1;
  EXPECT_THROW(run_scene_file(scene, "typo.json"), std::exception);
}

}  // namespace
}  // namespace demcal
