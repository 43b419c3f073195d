// Reading study files: a valid study reads, and each kind of mistake gives one message naming the
// file, the JSON path, what was expected and what was found, all mistakes of a file at once.
#include <gtest/gtest.h>

#include <sstream>

#include "calibration/study/plan.hpp"
#include "calibration/study/scene_patch.hpp"
#include "calibration/study/scene_runner.hpp"
#include "kernel/contact/registry.hpp"
#include "study_fixture.hpp"

namespace demcal::calibration {
namespace {

using testing::study_errors;
using testing::tiny_study;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(Study, TinyStudyReads) {
  const Study s = read_study(tiny_study(), "study.json");
  EXPECT_EQ(s.name, "tiny");
  ASSERT_EQ(s.combinations.size(), 2u);
  EXPECT_EQ(s.combinations[1].tangential, "linear_spring_coulomb");
  EXPECT_EQ(s.combinations[1].adhesion, "none");
  EXPECT_EQ(s.combinations[1].rolling, "none");
  ASSERT_EQ(s.range_parameters().size(), 1u);
  EXPECT_EQ(s.range_parameters()[0]->name, "friction");
  EXPECT_EQ(s.hash.size(), 32u);
}

TEST(Study, QuickstartReadsWithItsSceneFile) {
  const Study s = load_study(DEMCAL_SOURCE_DIR "/studies/quickstart.json");
  ASSERT_EQ(s.tests.size(), 1u);
  EXPECT_EQ(s.tests[0].scene["test"], "custom");
  EXPECT_NE(s.tests[0].file.find("custom_blade.json"), std::string::npos);
  EXPECT_EQ(plan_campaign(s).points.size(), 10u);
}

TEST(Study, UnknownModelNameListsKnownOnes) {
  auto s = tiny_study();
  s["models"]["tangential"] = {"mindlin", "mindlen"};
  EXPECT_EQ(study_errors(s), "study.json: /models/tangential/1: unknown tangential model 'mindlen'; known: " +
                                 contact::known_models(contact::Slot::Tangential));
}

TEST(Study, InvalidCombinationsAreSkippedFromTheCrossProductAndRefusedInAList) {
  auto s = tiny_study();
  s["models"]["normal"] = {"hertz", "linear_spring_dashpot"};
  s["models"]["tangential"] = {"mindlin", "linear_spring_coulomb"};
  const Study study = read_study(s, "study.json");
  ASSERT_EQ(study.combinations.size(), 3u);
  ASSERT_EQ(study.skipped_combinations.size(), 1u);
  EXPECT_EQ(study.skipped_combinations[0].rfind("linear_spring_dashpot mindlin none none: ", 0), 0u)
      << study.skipped_combinations[0];

  s["models"] = {{{"normal", "linear_spring_dashpot"}, {"tangential", "mindlin"}}};
  const std::string e = study_errors(s);
  EXPECT_EQ(e.rfind("study.json: /models/0: invalid combination: ", 0), 0u) << e;
}

TEST(Study, RangeWithLowAboveHigh) {
  auto s = tiny_study();
  s["parameters"]["friction"]["low"] = 0.6;
  s["parameters"]["friction"]["high"] = 0.2;
  EXPECT_EQ(study_errors(s), "study.json: /parameters/friction: expected low < high, got low 0.6, high 0.2");
}

TEST(Study, UnknownTestListsKnownOnes) {
  auto s = tiny_study();
  s["tests"][0]["test"] = "repose";
  std::string known;
  for (const auto& t : known_tests()) known += (known.empty() ? "" : ", ") + t;
  EXPECT_EQ(known.rfind("custom, angle_of_repose, penetration", 0), 0u);
  EXPECT_EQ(study_errors(s), "study.json: /tests/0/test: unknown test 'repose'; known: " + known);
}

TEST(Study, ParameterPointerOutsideTheScene) {
  auto s = tiny_study();
  s["parameters"]["friction"]["path"] = "/interactions/5/friction";
  EXPECT_EQ(study_errors(s), "study.json: /parameters/friction/path: '/interactions/5' is not an element "
                             "of the 1-element array at '/interactions'");
  s["parameters"]["friction"]["path"] = "/interactions/0/friction/mu";
  EXPECT_EQ(study_errors(s), "study.json: /parameters/friction/path: '/interactions/0/friction' is a number (0.3), "
                             "not an object or array");
  s["parameters"]["friction"]["path"] = {"/interactions/0/friction", "/interaction/0/friction"};
  EXPECT_EQ(study_errors(s), "study.json: /parameters/friction/path/1: '/interaction' does not exist in the scene");
}

TEST(Study, AParameterCanBeLimitedToSomeTests) {
  // Scene "steel" has a second interaction (a tool's) that scene "box" does not: a parameter on it
  // must name its test, and then leaves the other scene as written.
  auto s = tiny_study();
  nlohmann::json steel = testing::tiny_scene();
  steel["materials"]["steel"] = {{"density", 7800}, {"young", 2e8}, {"poisson", 0.3}};
  steel["interactions"].push_back({{"between", {"glass", "steel"}}, {"restitution", 0.5}, {"friction", 0.4}});
  steel["walls"][0]["material"] = "glass";
  s["tests"] = nlohmann::json::array({{{"name", "box"}, {"scene", testing::tiny_scene()}}, {{"name", "steel"}, {"scene", steel}}});
  s["targets"][0]["measurement"] = "box.walls.floor.mean_force.z";
  s["parameters"]["steel_friction"] = {{"path", "/interactions/1/friction"}, {"value", 0.1}};
  EXPECT_EQ(study_errors(s), "study.json: /parameters/steel_friction/path: '/interactions/1' is not an element of "
                             "the 1-element array at '/interactions' (study.json)");
  s["parameters"]["steel_friction"]["test"] = "steel";
  ASSERT_EQ(study_errors(s), "");
  const Study study = read_study(s, "study.json");
  const std::map<std::string, double> values{{"friction", 0.3}, {"restitution", 0.5}, {"steel_friction", 0.1}};
  const auto box = patched_scene(study.tests[0], study.combinations[0], study.parameters, values, 0);
  const auto tool = patched_scene(study.tests[1], study.combinations[0], study.parameters, values, 0);
  EXPECT_EQ(box["interactions"].size(), 1u);
  EXPECT_DOUBLE_EQ(tool["interactions"][1]["friction"].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(box["interactions"][0]["friction"].get<double>(), 0.3);  // the unlimited one reaches both
  EXPECT_DOUBLE_EQ(tool["interactions"][0]["friction"].get<double>(), 0.3);
  s["parameters"]["steel_friction"]["test"] = {"steel", "plow"};
  EXPECT_EQ(study_errors(s), "study.json: /parameters/steel_friction/test/1: unknown test 'plow'; known: box, steel");
}

TEST(Study, UnknownMeasurementInATarget) {
  auto s = tiny_study();
  s["targets"][0]["measurement"] = "walls.tool.mean_force.x";
  const std::string e = study_errors(s);
  EXPECT_EQ(e.rfind("study.json: /targets/0/measurement: unknown measurement 'walls.tool.mean_force.x'; known: ", 0),
            0u)
      << e;
  EXPECT_NE(e.find("walls.floor.mean_force.x"), std::string::npos);
}

// A study on the cone penetrometer scene (no parameters: nothing to design), targeting `measurement`.
nlohmann::json penetration_study(const std::string& measurement) {
  const nlohmann::json scene = nlohmann::json::parse(R"({"test": "penetration",
    "materials": {"soil": {"density": 2600, "young": 5e6, "poisson": 0.3},
                  "steel": {"density": 7800, "young": 2e11, "poisson": 0.3}},
    "interactions": [{"between": ["soil", "soil"], "restitution": 0.3, "friction": 0.5},
                     {"between": ["soil", "steel"], "restitution": 0.3, "friction": 0.3}],
    "particles": {"material": "soil", "radius_range": [0.0027, 0.0033]},
    "cone": {"material": "steel"}, "container": {"diameter": 0.07}, "max_depth": 0.01, "cache": false})");
  nlohmann::json s;
  s["name"] = "cone";
  s["tests"] = nlohmann::json::array({scene});
  s["models"] = {{"normal", {"hertz"}}, {"tangential", {"mindlin"}}};
  s["targets"] = nlohmann::json::array(
      {{{"name", "ci"}, {"measurement", measurement}, {"value", 100.0}, {"tolerance", 10.0}}});
  return s;
}

TEST(Study, AMeasurementABuiltInSceneDoesNotReportIsRefused) {
  EXPECT_EQ(study_errors(penetration_study("cone_index_kPa")), "");
  EXPECT_EQ(study_errors(penetration_study("cone_index_kpa")),
            "study.json: /targets/0/measurement: unknown measurement 'cone_index_kpa' (did you mean 'cone_index_kPa'?); "
            "known: base_area, bulk_density, "
            "cone_index_kPa, cone_length, max_force, porosity, surface_height, window_points");
}

TEST(Study, TheCriterionsForcesMustBeMeasurements) {
  auto s = penetration_study("max_force");
  s["criterion"] = {{"forces", {"max_force", "Ry.mean", "max_force"}}, {"ranges", {{"m", {0.0, 1.0}}}}};
  EXPECT_EQ(study_errors(s),
            "study.json: /criterion/forces/1: unknown measurement 'Ry.mean'; known: base_area, bulk_density, "
            "cone_index_kPa, cone_length, max_force, porosity, surface_height, window_points");
}

TEST(Study, SeveralTestsPrefixTheirMeasurementsWithTheirNames) {
  auto s = penetration_study("cone.cone_index_kPa");
  s["tests"] = nlohmann::json::array({{{"name", "cone"}, {"scene", s["tests"][0]}}, {{"name", "pair"}, {"scene", testing::tiny_scene()}}});
  s["targets"].push_back({{"measurement", "pair.walls.floor.mean_force.z"}, {"range", {-1.0, 0.0}}});
  EXPECT_EQ(study_errors(s), "");
  s["targets"].push_back({{"measurement", "cone_index_kPa"}, {"range", {0.0, 1.0}}});
  const std::string e = study_errors(s);
  EXPECT_EQ(e.rfind("study.json: /targets/2/measurement: unknown measurement 'cone_index_kPa'; known: cone.base_area, ", 0),
            0u)
      << e;
  EXPECT_NE(e.find(", pair.walls.floor.torque.z"), std::string::npos) << e;
}

TEST(Study, SeveralMistakesAtOnce) {
  auto s = tiny_study();
  s["replicates"] = 0;
  s["desing"] = {{"type", "lhs"}};
  s["design"]["type"] = "latin";
  s["targets"][0].erase("tolerance");
  s["targets"][0]["range"] = {1, 2};
  s["budget"] = {{"stop_at", "25:00"}, {"max_trials", 2.5}};
  const auto got = lines(study_errors(s));
  const std::vector<std::string> want{
      "study.json: /desing: unknown key 'desing'; known: name, description, tests, models, parameters, design, "
      "optimizer, replicates, common_random_numbers, targets, objective, criterion, ranking, budget, jobs, fidelity, conditions",
      "study.json: /design/type: unknown design 'latin'; known: full_factorial, lhs, sobol, ccd, box_behnken, "
      "plackett_burman, list",
      "study.json: /replicates: expected an integer >= 1, got a number (0)",
      "study.json: /targets/0: expected either \"value\" with \"tolerance\" or \"range\": [low, high], got both",
      "study.json: /budget/max_trials: expected an integer >= 1, got a number (2.5)",
      "study.json: /budget/stop_at: expected a local clock time \"HH:MM\" (00:00 to 23:59), got \"25:00\"",
  };
  EXPECT_EQ(got, want);
}

TEST(Study, RangesNeedADesignOrOptimizer) {
  auto s = tiny_study();
  s.erase("design");
  EXPECT_EQ(study_errors(s), "study.json: /design: missing; parameters with ranges need a \"design\" or an \"optimizer\"");
}

TEST(Study, BoxBehnkenNeedsThreeRangeParameters) {
  auto s = tiny_study();
  s["design"] = {{"type", "box_behnken"}};
  const std::string e = study_errors(s);
  EXPECT_EQ(e.rfind("study.json: /design: cannot build this design for 1 range parameters: ", 0), 0u) << e;
}

TEST(Study, OptimizerNamesAreChecked) {
  auto s = tiny_study();
  s.erase("design");
  s["optimizer"] = {{"method", "nlopt:LN_BOBYQA"}, {"max_evaluations", 20}};
  EXPECT_EQ(study_errors(s), "");
  s["optimizer"]["method"] = "nlopt:LN_BOBYQ";
  const std::string e = study_errors(s);
  EXPECT_EQ(e.rfind("study.json: /optimizer/method: unknown NLopt algorithm 'LN_BOBYQ'; known: ", 0), 0u) << e;
  EXPECT_NE(e.find("LN_BOBYQA"), std::string::npos);
  s["optimizer"]["method"] = "ceres";
  EXPECT_EQ(study_errors(s), "");
  s["optimizer"]["method"] = "simplex";
  EXPECT_EQ(study_errors(s), "study.json: /optimizer/method: expected \"nlopt:<ALGORITHM>\" (e.g. \"nlopt:LN_BOBYQA\") "
                             "or \"ceres\", got \"simplex\"");
}

TEST(Study, SceneErrorsAtTheDesignedValuesAreReported) {
  // A friction range reaching below zero makes the scene itself refuse the low end.
  auto s = tiny_study();
  s["parameters"]["friction"]["low"] = -0.5;
  const std::string e = study_errors(s);
  EXPECT_EQ(e.rfind("study.json: /tests: the scene does not read: study.json: /interactions/0/friction: ", 0), 0u) << e;
}

TEST(Study, CriterionRangesAreChecked) {
  auto s = tiny_study();
  s["criterion"] = {{"forces", {"walls.floor.mean_force.x", "walls.floor.mean_force.y", "walls.floor.mean_force.z"}},
                    {"ranges", {{"m", {0.5, 0.1}}, {"mu", {0, 1}}}}};
  const auto got = lines(study_errors(s));
  const std::vector<std::string> want{
      "study.json: /criterion/ranges/mu: unknown key 'mu'; known: upsilon_deg, psi_deg, xi_deg, m, n",
      "study.json: /criterion/ranges/m: expected low <= high, got [0.5, 0.1]",
  };
  EXPECT_EQ(got, want);
}

}  // namespace
}  // namespace demcal::calibration
