// A scene's "coarse_graining" block (kernel/scenes/coarse_graining_scene.hpp): what it scales, that
// factor 1 changes nothing, and its error messages (file, JSON path, what was expected).
#include <gtest/gtest.h>

#include <cmath>

#include "kernel/common/input_error.hpp"
#include "kernel/contact/coarse_graining.hpp"
#include "kernel/json/json_reader.hpp"
#include "kernel/scenes/coarse_graining_scene.hpp"
#include "kernel/scenes/scene_table.hpp"

namespace demcal {
namespace {

using nlohmann::json;

json bed_scene() {
  return {{"test", "angle_of_repose"},
          {"materials", {{"soil", {{"density", 1400.0}, {"young", 1e7}, {"poisson", 0.3}}}}},
          {"interactions",
           {{{"between", {"soil", "soil"}}, {"friction", 0.6}, {"restitution", 0.4}, {"normal_stiffness", 3e4},
             {"adhesion_force", 0.01}, {"surface_energy", 0.2}, {"rolling_friction", 0.3}}}},
          {"particles",
           {{"material", "soil"},
            {"fractions", {{{"radius", 0.004}, {"mass_fraction", 0.5}}, {{"radius_range", {0.003, 0.005}}, {"mass_fraction", 0.5}}}},
            {"count", 1000}}}};
}

std::string message_of(const json& scene) {
  try {
    apply_coarse_graining(scene, "scene.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CoarseGrainingScene, WithoutABlockTheSceneIsUntouched) {
  const CoarseGrainedScene cg = apply_coarse_graining(bed_scene(), "scene.json");
  EXPECT_EQ(cg.scene, bed_scene());
  EXPECT_TRUE(cg.record.is_null());
}

TEST(CoarseGrainingScene, FactorOneIsTheIdentityBitForBit) {
  json scene = bed_scene();
  scene["coarse_graining"] = {{"factor", 1}};
  const CoarseGrainedScene cg = apply_coarse_graining(scene, "scene.json");
  EXPECT_EQ(cg.scene.dump(), bed_scene().dump());  // every number written back is the same double
  EXPECT_EQ(cg.record["factor"], 1.0);
  EXPECT_TRUE(cg.record["scaled"].empty());
}

TEST(CoarseGrainingScene, ScalesSizesCountAndParametersByTheirRules) {
  json scene = bed_scene();
  scene["coarse_graining"] = {{"factor", 2}};
  const json out = apply_coarse_graining(scene, "scene.json").scene;
  EXPECT_FALSE(out.contains("coarse_graining"));
  const json& p = out["particles"];
  EXPECT_EQ(p["fractions"][0]["radius"], 0.008);
  EXPECT_EQ(p["fractions"][1]["radius_range"], json({0.006, 0.010}));
  EXPECT_EQ(p["count"], 125.0);  // 1000 / 2^3: the bed keeps its volume
  const json& in = out["interactions"][0];
  for (const char* key : {"friction", "restitution", "normal_stiffness", "adhesion_force", "surface_energy", "rolling_friction"})
    EXPECT_EQ(in[key], contact::coarse_grained_value(key, bed_scene()["interactions"][0][key].get<double>(), 2.0)) << key;
  EXPECT_EQ(in["normal_stiffness"], 6e4);
  EXPECT_EQ(in["adhesion_force"], 0.04);
  EXPECT_EQ(in["surface_energy"], 0.4);
  EXPECT_EQ(in["friction"], 0.6);
  // Defaults the rules change are written in: the bond stiffnesses (1e10 N/m^3 when absent) / s.
  EXPECT_EQ(in["bond_normal_stiffness"], 5e9);
  EXPECT_EQ(out["materials"], bed_scene()["materials"]);  // density, E and nu are kept
}

TEST(CoarseGrainingScene, ComposesWithASizeAlreadyPatched) {
  json scene = bed_scene();
  scene["particles"].erase("fractions");
  scene["particles"]["radius"] = 0.004 * 1.5;  // a fidelity level's size multiplier, applied first
  scene["coarse_graining"] = {{"factor", 2}};
  EXPECT_DOUBLE_EQ(apply_coarse_graining(scene, "scene.json").scene["particles"]["radius"].get<double>(), 0.012);
}

TEST(CoarseGrainingScene, BadInputNamesFilePathAndWhatWasExpected) {
  json scene = bed_scene();
  scene["coarse_graining"] = {{"factor", 0}};
  EXPECT_EQ(message_of(scene), "scene.json: /coarse_graining/factor: must be > 0, got 0");
  scene["coarse_graining"] = {{"factor", -2}};
  EXPECT_EQ(message_of(scene), "scene.json: /coarse_graining/factor: must be > 0, got -2");
  scene["coarse_graining"] = {{"factor", "two"}};
  EXPECT_EQ(message_of(scene), "scene.json: /coarse_graining/factor: expected a number, got a string (\"two\")");
  scene["coarse_graining"] = {{"factor", 2}, {"factr", 2}};
  EXPECT_EQ(message_of(scene), "scene.json: /coarse_graining/factr: unknown key 'factr'; known: factor");
  scene["coarse_graining"] = json::object();
  EXPECT_EQ(message_of(scene), "scene.json: /coarse_graining: expected 'factor': the particle size multiplier s > 0");
  scene["coarse_graining"] = 2;
  EXPECT_EQ(message_of(scene), "scene.json: /coarse_graining: expected an object {\"factor\": s} with s > 0, got a number (2)");
  json custom = {{"test", "custom"}, {"particles", json::array()}, {"coarse_graining", {{"factor", 2}}}};
  EXPECT_NE(message_of(custom).find("scene.json: /coarse_graining: the 'custom' test cannot be coarse-grained"), std::string::npos)
      << message_of(custom);
  json lining = {{"test", "lining"}, {"soil", json::object()}, {"coarse_graining", {{"factor", 2}}}};
  EXPECT_NE(message_of(lining).find("scale its gravel with soil/diameter_scale"), std::string::npos) << message_of(lining);
}

// The scene table applies the block before the scene's reader, which would refuse the key itself.
TEST(CoarseGrainingScene, TheSceneTableReadsCoarseGrainedScenes) {
  const std::string file = std::string(DEMCAL_SOURCE_DIR) + "/studies/scenes/repose_small.json";
  json scene = JsonReader::parse_file(file);
  const SceneEntry& entry = *find_scene("angle_of_repose");
  scene["coarse_graining"] = {{"factor", 2}};
  EXPECT_NO_THROW(check_entry(entry, scene, file));
  EXPECT_THROW(entry.check(scene, file), InputError);  // the reader alone does not know the key
  scene["coarse_graining"] = {{"factor", -1}};
  EXPECT_THROW(check_entry(entry, scene, file), InputError);
}

}  // namespace
}  // namespace demcal
