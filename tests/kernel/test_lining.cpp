// The `lining` scene (seed 002) on a coarse, small system: it prepares, loads and measures the 12
// markers; a surcharge shortens the lining's vertical diameter and pushes the crown down; a wall too
// weak for the load is reported as a loss of stability; bad input names the file and the JSON path.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kernel/common/input_error.hpp"
#include "kernel/scenes/lining.hpp"

namespace demcal {
namespace {

using nlohmann::json;

// Seed 002's materials and contacts, coarsened: gravel x 4 (8-10 mm discs), a 0.3 m wide box, 40 mm of
// gravel under and over the lining, 6 mm lining discs, a heavy wall (critical step), a short ramp.
json small_lining() {
  json contact = {{"damping_ratio", 0.5}, {"friction", 0.5}, {"tangential_stiffness_ratio", 0.15},
                  {"rolling_friction", 0.3}, {"rolling_stiffness_factor", 50}};
  json scene = {
      {"test", "lining"},
      {"time_step", {{"factor", 0.3}}},
      {"materials",
       {{"gravel", {{"density", 2550}, {"young", 9e6}, {"poisson", 0.15}}},
        {"hdpe", {{"density", 1100}, {"young", 5e8}, {"poisson", 0.45}}}}},
      {"interactions", json::array()},
      {"model", {{"normal", "linear_spring_dashpot"}, {"tangential", "linear_spring_coulomb"}, {"adhesion", "bonded"}, {"rolling", "epsd"}}},
      {"soil", {{"material", "gravel"}, {"diameter_scale", 4}, {"depth_below", 0.04}, {"cover", 0.04}}},
      {"box", {{"width", 0.3}, {"height", 0.3}}},
      {"lining", {{"material", "hdpe"}, {"disc_diameter", 0.006}, {"density_scale", 100}}},
      {"surcharge", {{"force", 400}, {"width", 0.15}, {"ramp_time", 0.05}, {"hold_time", 0.02}}},
      {"settle", {{"ke_fraction", 1e-3}, {"max_time", 0.5}, {"check_every", 0.005}}},
      {"seed", 3}};
  for (const auto& pair : {json{"gravel", "gravel"}, json{"gravel", "hdpe"}}) {
    json in = contact;
    in["between"] = pair;
    scene["interactions"].push_back(in);
  }
  return scene;
}

TEST(LiningScene, SurchargeOvalisesTheLiningAndGivesTwentyFourMarkerComponents) {
  const json out = run_lining(read_lining(small_lining(), "lining.json"));
  ASSERT_EQ(out["status"], "complete") << out.dump(1);
  const json& m = out["measurements"];
  ASSERT_EQ(m["markers"].size(), 12u);
  for (int k = 1; k <= 12; ++k)
    for (const char* c : {"dx", "dy"}) EXPECT_TRUE(std::isfinite(m["markers"][std::to_string(k)][c].get<double>()));
  // A flexible lining under a strip load: the crown goes down and the vertical diameter shortens. These
  // are signs, not magnitudes: the coarse bed (8-10 mm discs around a 90 mm lining) is noisy.
  EXPECT_LT(m["markers"]["1"]["dy"].get<double>(), 0.0);
  EXPECT_LT(m["vertical_diameter_change"].get<double>(), 0.0);
  EXPECT_GT(m["ovalisation"].get<double>(), 0.0);
  // The cover is struck off at 40 mm over the wall's crown; it settles by a fraction of a grain.
  EXPECT_NEAR(m["cover"].get<double>(), 0.04, 0.01);
  EXPECT_EQ(out["preparation"]["cover_settled"], true);
}

TEST(LiningScene, AWallTooWeakForTheLoadIsALossOfStability) {
  json scene = small_lining();
  scene["lining"]["tensile_strength"] = 1e4;  // [Pa]: the gravel's own weight bends it past this
  const json out = run_lining(read_lining(scene, "lining.json"));
  EXPECT_EQ(out["status"], "unstable");
  EXPECT_NE(out["reason"].get<std::string>().find("lining failed during"), std::string::npos) << out["reason"];
}

TEST(LiningScene, BadInputNamesTheFileAndThePath) {
  json scene = small_lining();
  scene["model"]["adhesion"] = "none";
  scene["soil"]["cover"] = 0.001;
  try {
    read_lining(scene, "lining.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("lining.json: /model/adhesion: the lining is made of bonded discs: expected 'bonded', got 'none'"),
              std::string::npos) << what;
  }
  scene["model"]["adhesion"] = "bonded";
  try {
    read_lining(scene, "lining.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lining.json: /soil/cover: must be at least two gravel diameters"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace demcal
