// The direct shear box on a tiny bed (about 600 spheres of 6 mm in a box 10 grains across, sheared by
// two grains): frictional spheres are much stronger than frictionless ones, strength grows with the
// normal stress, the residual line does not rise above the peak line, and bad input is refused with
// its JSON path.
#include <gtest/gtest.h>

#include <cmath>

#include "kernel/common/input_error.hpp"
#include "kernel/scenes/direct_shear.hpp"
#include "kernel/scenes/scene_table.hpp"
#include "tests/kernel/scenes/scene_test_support.hpp"

namespace demcal {
namespace {

using nlohmann::json;

// Smooth (frictionless) box walls and lid, so only the soil carries shear. E = 2e7 Pa keeps the
// overlaps at 25 kPa near 5 % of the radius with a time step of 3.4e-5 s; the box is 10 d across
// (the scene's default is 30 d) and the rate 1e-2 (default 1e-3) to keep the test to seconds.
json shear_scene(double friction, const std::vector<double>& stresses) {
  return {{"test", "direct_shear"},
          {"materials", {{"soil", {{"density", 2650}, {"young", 2e7}, {"poisson", 0.3}}},
                         {"smooth", {{"density", 7800}, {"young", 2e7}, {"poisson", 0.3}}}}},
          {"interactions", {{{"between", {"soil", "soil"}}, {"restitution", 0.3}, {"friction", friction},
                             {"rolling_friction", friction > 0.0 ? 0.1 : 0.0}},
                            {{"between", {"soil", "smooth"}}, {"restitution", 0.3}, {"friction", 0.0}}}},
          {"model", {{"rolling", "constant_torque"}}},
          {"particles", {{"material", "soil"}, {"radius_range", {0.0027, 0.0033}}}},
          {"box", {{"length", 0.06}, {"height", 0.036}, {"material", "smooth"}}},
          {"normal_stresses", stresses},
          {"max_inertial_number", 0.01},
          {"max_displacement", 0.012},
          {"seed", 3},
          {"cache", false}};
}

double peak_angle_deg(const json& level) {
  return std::atan(level["tau_peak"].get<double>() / level["sigma_peak"].get<double>()) * 180.0 / M_PI;
}

// One test for all the checks on the two runs: ctest runs every test in its own process, so a
// fixture shared by several would run the beds once per test.
TEST(DirectShear, TinyBedShearsLikeASoil) {
  const json rough = run_scene_file(shear_scene(0.5, {10e3, 25e3}), "rough.json");
  const json smooth = run_scene_file(shear_scene(0.0, {10e3}), "smooth.json");
  ASSERT_EQ(rough["status"], "complete") << rough.dump(1).substr(0, 2000);
  ASSERT_EQ(smooth["status"], "complete") << smooth["reason"];
  testing::expect_declared_measurements(shear_scene(0.5, {10e3, 25e3}), rough);
  testing::expect_declared_measurements(shear_scene(0.0, {10e3}), smooth);
  // One level: the line through the origin, no cohesion and no R^2.
  EXPECT_EQ(smooth["measurements"]["cohesion_peak"].get<double>(), 0.0);
  EXPECT_TRUE(smooth["measurements"]["r_squared_peak"].is_null());
  // The curve is sampled along the whole displacement, one sample per d / 10 (0.6 mm of 12).
  const json& curve = rough["series"]["shear_1"];
  ASSERT_GE(curve["tau"].size(), 20u);
  EXPECT_NEAR(curve["displacement"].back().get<double>(), 0.012, 0.0006);

  // Frictionless spheres shear at a much lower angle.
  // At the same normal stress (10 kPa) and density of packing rules: sliding friction 0.5 with
  // rolling resistance gives 30-40 degrees in DEM, frictionless spheres 5-20 (their packing's
  // geometric interlocking only); 10 degrees apart leaves room for a tiny bed's scatter of 2-3.
  const double rough_deg = peak_angle_deg(rough["measurements"]["levels"]["1"]);
  const double smooth_deg = peak_angle_deg(smooth["measurements"]["levels"]["1"]);
  EXPECT_LT(smooth_deg, rough_deg - 10.0) << smooth_deg << " against " << rough_deg;
  EXPECT_NEAR(smooth["measurements"]["phi_peak_deg"].get<double>(), smooth_deg, 1e-9);

  // A higher normal stress gives a higher strength.
  const json& lv = rough["measurements"]["levels"];
  // 2.5 times the normal stress: a frictional soil's strength grows about in proportion; 1.5 times
  // is well clear of the scatter.
  EXPECT_GT(lv["2"]["tau_peak"].get<double>(), 1.5 * lv["1"]["tau_peak"].get<double>());
  EXPECT_GT(lv["2"]["tau_residual"].get<double>(), 1.5 * lv["1"]["tau_residual"].get<double>());
  // The servo held the load: the normal stress on the shear plane at the peak is the target plus the
  // upper half's weight (about 250 Pa) over an area shrunk by up to a fifth.
  for (const char* k : {"1", "2"}) {
    const double target = lv[k]["sigma_target"].get<double>();
    EXPECT_GT(lv[k]["sigma_peak"].get<double>(), target) << k;
    EXPECT_LT(lv[k]["sigma_peak"].get<double>(), 1.35 * target) << k;
  }
  const double inertial = rough["measurements"]["max_inertial_number"].get<double>();
  EXPECT_NEAR(inertial, 0.01, 1e-12);  // the default speed sits at the bound at the lowest stress

  // The residual does not rise above the peak.
  const json& m = rough["measurements"];
  // The residual is a mean over the last third; the peak the largest smoothed value. The friction
  // angles come from separate fits, so the bound allows for the scatter of a tiny bed (1 degree).
  EXPECT_LE(m["phi_residual_deg"].get<double>(), m["phi_peak_deg"].get<double>() + 1.0);
  for (const char* k : {"1", "2"})
    EXPECT_LE(m["levels"][k]["tau_residual"].get<double>(), m["levels"][k]["tau_peak"].get<double>()) << k;
}

// A dense specimen (consolidated frictionless, sheared at friction 0.5, no rolling resistance, at
// I = 3e-3 over 3 d) dilates, peaks and softens to a lower residual, at a friction angle in the range
// DEM gives dense mu = 0.5 spheres (about 30-36 deg; measured 31.7 peak, 28.6 residual on this 10 d box,
// whose samples scatter by about 0.05 in tau/sigma).
TEST(DirectShear, DenseSpecimenDilatesAndPeaksAboveItsResidual) {
  json scene = shear_scene(0.5, {10e3});
  scene["interactions"][0].erase("rolling_friction");
  scene["model"]["rolling"] = "none";
  scene["consolidation"] = {{"friction", 0.0}};
  scene["max_inertial_number"] = 3e-3;
  scene["max_displacement"] = 0.018;
  const json dense = run_scene_file(scene, "dense.json");
  ASSERT_EQ(dense["status"], "complete") << dense["reason"];
  const json& lv = dense["measurements"]["levels"]["1"];
  const double d = 0.006;
  // Dilation: a dense packing must open up to shear; measured 2.4 mm (0.4 d), 0.1 d is well clear of
  // a loose specimen's contraction.
  EXPECT_GT(lv["dilation_final"].get<double>(), 0.1 * d);
  const double peak = lv["tau_peak"].get<double>() / lv["sigma_peak"].get<double>();
  const double residual = lv["tau_residual"].get<double>() / lv["sigma_residual"].get<double>();
  // Measured 0.616 against 0.545: the 5 % margin is about the samples' scatter.
  EXPECT_GT(peak, 1.05 * residual) << peak << " against " << residual;
  const double phi = dense["measurements"]["phi_peak_deg"].get<double>();
  EXPECT_GT(phi, 25.0);
  EXPECT_LT(phi, 40.0);
}

// Interface shear: the lower half is a steel plate (friction 0.3 against the soil). Every contact
// with a flat plate has a vertical normal, so Coulomb's cap bounds the plate's shear by 0.3 times
// its normal load whatever the packing does: tau / sigma at the interface cannot pass 0.3 (5 % for
// the dashpots, which are outside the cap, and the sample means), and a soil whose spheres can roll
// mobilises less than its own 0.6-0.7 (the test above).
TEST(DirectShear, InterfaceWithASteelPlateStaysUnderItsFriction) {
  json scene = shear_scene(0.5, {10e3});
  scene["interactions"][0].erase("rolling_friction");
  scene["model"]["rolling"] = "none";
  scene["materials"]["steel"] = {{"density", 7800}, {"young", 2e11}, {"poisson", 0.3}};
  scene["interactions"].push_back({{"between", {"soil", "steel"}}, {"restitution", 0.3}, {"friction", 0.3}});
  scene["box"] = {{"length", 0.06}, {"height", 0.024}, {"material", "smooth"}, {"lower_plate", "steel"}};
  const json run = run_scene_file(scene, "interface.json");
  ASSERT_EQ(run["status"], "complete") << run["reason"];
  testing::expect_declared_measurements(scene, run);
  EXPECT_EQ(run["box"]["lower_plate"], "steel");
  const json& lv = run["measurements"]["levels"]["1"];
  const double ratio = lv["tau_peak"].get<double>() / lv["sigma_peak"].get<double>();
  EXPECT_LT(ratio, 0.3 * 1.05);
  // It does shear along the plate: measured 0.28 (residual 0.27); a tenth is far below that and far above an
  // interface that slid without load.
  EXPECT_GT(ratio, 0.1);
  // The normal stress on the plate is the lid's plus the specimen's weight (about 150 Pa).
  EXPECT_GT(lv["sigma_peak"].get<double>(), 10e3);
  EXPECT_LT(lv["sigma_peak"].get<double>(), 1.1 * 10e3);
  // The default specimen height of an interface shear is a quarter of the box: 15 mm, under 4 d here.
  scene["box"].erase("height");
  try {
    read_direct_shear(scene, "interface.json");
    FAIL() << "accepted a specimen under 4 diameters";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "interface.json: /box/height: must be at least 4 particle diameters (0.024000 m), "
                                     "got 0.015000 (the default: a quarter of the box length in an interface shear)");
  }
  scene["box"]["height"] = 0.024;
  scene["box"]["lower_plate"] = "brass";
  try {
    read_direct_shear(scene, "interface.json");
    FAIL() << "accepted an unknown plate material";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("interface.json: /box/lower_plate: ", 0), 0u) << e.what();
  }
}

TEST(DirectShearInput, BadNormalStressAndTooFastSpeedNameTheirPaths) {
  json scene = shear_scene(0.5, {10e3});
  scene["normal_stresses"] = {10e3, -5};
  try {
    read_direct_shear(scene, "shear.json");
    FAIL() << "accepted a negative normal stress";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "shear.json: /normal_stresses/1: expected a normal stress > 0 [Pa], got -5");
  }
  scene = shear_scene(0.5, {10e3});
  scene["speed"] = 1.0;
  try {
    read_direct_shear(scene, "shear.json");
    FAIL() << "accepted a speed above the inertial-number bound";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("shear.json: /speed: gives an inertial number of 0.051", 0), 0u) << what;
    EXPECT_NE(what.find("above max_inertial_number 0.010000; use at most 0.194257 m/s"), std::string::npos) << what;
  }
  scene = shear_scene(0.5, {10e3});
  scene["consolidation"] = {{"friction", -0.1}};
  try {
    read_direct_shear(scene, "shear.json");
    FAIL() << "accepted a negative consolidation friction";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("shear.json: /consolidation/friction: ", 0), 0u) << what;
  }
}

}  // namespace
}  // namespace demcal
