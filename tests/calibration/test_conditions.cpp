// Conditions (a soil's moisture levels, say) and parameters that follow them through a relation:
// every test runs once per condition under its own name, a condition's targets are prefixed with it,
// a relation's coefficients are the parameters searched, and each condition's scene gets the
// relation's value there. Bad input names the JSON path; a small campaign stores every condition's
// measurements and ranks by all their targets.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <unistd.h>

#include "calibration/analysis/condition_analysis.hpp"
#include "calibration/campaign/campaign.hpp"
#include "calibration/report/report_html.hpp"
#include "calibration/study/scene_patch.hpp"
#include "db/store.hpp"
#include "study_fixture.hpp"

namespace demcal::calibration {
namespace {

namespace fs = std::filesystem;
using testing::study_errors;
using testing::tiny_study;

// The tiny study at two "speed" conditions, friction linear in the speed.
nlohmann::json conditioned_study() {
  nlohmann::json s = tiny_study();
  s["parameters"]["friction"] = {
      {"path", "/interactions/0/friction"},
      {"relation",
       {{"form", "linear"}, {"of", "speed"}, {"coefficients", {{"a", {{"low", 0.1}, {"high", 0.3}}}, {"b", {{"value", 0.5}}}}}}}};
  s["targets"] = nlohmann::json::array();
  s["conditions"] = nlohmann::json::array(
      {{{"name", "slow"}, {"values", {{"speed", 0.2}}},
        {"targets", {{{"name", "floor"}, {"measurement", "walls.floor.mean_force.z"}, {"value", -0.1}, {"tolerance", 0.02}}}}},
       {{"name", "fast"}, {"values", {{"speed", 0.6}}},
        {"targets", {{{"name", "floor"}, {"measurement", "walls.floor.mean_force.z"}, {"range", {-1.0, 0.0}}}}}}});
  return s;
}

TEST(Conditions, EachTestRunsOncePerConditionAndTargetsArePrefixed) {
  const Study s = read_study(conditioned_study(), "study.json");
  ASSERT_EQ(s.conditions.size(), 2u);
  ASSERT_EQ(s.tests.size(), 2u);
  EXPECT_EQ(s.tests[0].name, "slow");
  EXPECT_EQ(s.tests[1].name, "fast");
  EXPECT_EQ(s.tests[1].condition, "fast");
  EXPECT_DOUBLE_EQ(s.tests[1].condition_values.at("speed"), 0.6);
  ASSERT_EQ(s.targets.size(), 2u);
  EXPECT_EQ(s.targets[0].name, "slow.floor");
  EXPECT_EQ(s.targets[0].measurement, "slow.walls.floor.mean_force.z");
  EXPECT_EQ(s.targets[1].measurement, "fast.walls.floor.mean_force.z");
  EXPECT_EQ(s.targets[1].json_path, "/conditions/1/targets/0/measurement");
  // The relation's free coefficient is what the design spans; the fixed one and the relation are not.
  const auto ranges = s.range_parameters();
  ASSERT_EQ(ranges.size(), 1u);
  EXPECT_EQ(ranges[0]->name, "friction.a");

  // Several tests: CONDITION.TEST.
  nlohmann::json two = conditioned_study();
  two["tests"] = {{{"name", "drop"}, {"scene", testing::tiny_scene()}}, {{"name", "long"}, {"scene", testing::tiny_scene(0.006)}}};
  two["conditions"][0]["targets"][0]["measurement"] = "drop.walls.floor.mean_force.z";
  two["conditions"][1]["targets"][0]["measurement"] = "long.walls.floor.mean_force.z";
  const Study t = read_study(two, "study.json");
  ASSERT_EQ(t.tests.size(), 4u);
  EXPECT_EQ(t.tests[0].name, "slow.drop");
  EXPECT_EQ(t.tests[0].base, "drop");
  EXPECT_EQ(t.tests[3].name, "fast.long");
}

TEST(Conditions, ARelationSetsEachConditionsSceneFromItsCoefficients) {
  nlohmann::json j = conditioned_study();
  const std::map<std::string, double> point{{"friction.a", 0.2}, {"friction.b", 0.5}, {"restitution", 0.5}};
  auto friction_in = [&](const nlohmann::json& study, std::size_t test, const std::map<std::string, double>& values) {
    const Study s = read_study(study, "study.json");
    return patched_scene(s.tests[test], s.combinations[0], s.parameters, values, 0)["interactions"][0]["friction"].get<double>();
  };
  EXPECT_DOUBLE_EQ(friction_in(j, 0, point), 0.2 + 0.5 * 0.2);
  EXPECT_DOUBLE_EQ(friction_in(j, 1, point), 0.2 + 0.5 * 0.6);
  // quadratic a + b x + c x^2 and power a x^b.
  j["parameters"]["friction"]["relation"]["form"] = "quadratic";
  j["parameters"]["friction"]["relation"]["coefficients"]["c"] = {{"value", -0.25}};
  std::map<std::string, double> q = point;
  q["friction.c"] = -0.25;
  EXPECT_DOUBLE_EQ(friction_in(j, 1, q), 0.2 + 0.5 * 0.6 - 0.25 * 0.36);
  j["parameters"]["friction"]["relation"]["form"] = "power";
  j["parameters"]["friction"]["relation"]["coefficients"].erase("c");
  EXPECT_DOUBLE_EQ(friction_in(j, 1, point), 0.2 * std::pow(0.6, 0.5));
}

TEST(Conditions, BadConditionsAndRelationsNameTheirPath) {
  nlohmann::json j = conditioned_study();
  j["conditions"][1]["values"] = {{"moisture", 0.2}};
  EXPECT_EQ(study_errors(j), "study.json: /parameters/friction/relation/of: condition 'fast' (/conditions/1) has no "
                             "value 'speed'; it has: moisture");
  j = conditioned_study();
  j["parameters"]["friction"]["relation"]["of"] = "sped";
  EXPECT_EQ(study_errors(j), "study.json: /parameters/friction/relation/of: no condition has a value 'sped'; the first "
                             "has: speed");
  j = conditioned_study();
  j.erase("conditions");
  j["targets"] = tiny_study()["targets"];
  EXPECT_EQ(study_errors(j), "study.json: /parameters/friction/relation/of: a relation needs \"conditions\" whose "
                             "values give 'speed'");
  j = conditioned_study();
  j["parameters"]["friction"]["relation"]["form"] = "cubic";
  EXPECT_NE(study_errors(j).find("/parameters/friction/relation/form: unknown form 'cubic'; known: linear"),
            std::string::npos);
  j = conditioned_study();
  j["parameters"]["friction"]["relation"]["coefficients"].erase("b");
  EXPECT_EQ(study_errors(j), "study.json: /parameters/friction/relation/coefficients/b: missing; a linear relation "
                             "takes coefficients a, b");
  j = conditioned_study();
  j["parameters"]["friction"]["low"] = 0.1;
  EXPECT_NE(study_errors(j).find("/parameters/friction: a parameter with a \"relation\" takes its values"), std::string::npos);
  j = conditioned_study();
  j["conditions"][1]["name"] = "slow";
  EXPECT_NE(study_errors(j).find("/conditions/1/name: duplicate condition name 'slow'"), std::string::npos);
  j = conditioned_study();
  j["conditions"][1]["name"] = "w.21";
  EXPECT_NE(study_errors(j).find("/conditions/1/name: expected a name without '.'"), std::string::npos);
  j = conditioned_study();
  j["conditions"][0]["targets"][0]["measurement"] = "walls.flor.mean_force.z";
  const std::string misspelt = study_errors(j);
  EXPECT_NE(misspelt.find("/conditions/0/targets/0/measurement: unknown measurement 'slow.walls.flor.mean_force.z' "
                          "(did you mean 'slow.walls.floor.mean_force.z'?)"),
            std::string::npos)
      << misspelt;
}

TEST(Conditions, ACampaignStoresEveryConditionsMeasurementsAndRanksByAllTargets) {
  const Study s = read_study(conditioned_study(), "study.json");
  const fs::path dir = fs::temp_directory_path() / ("demcal_conditions_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path db = dir / "conditions.sqlite";
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(db.string() + suffix);
  CampaignOptions o;
  o.db_path = db.string();
  o.jobs = 2;
  o.cores = 2;
  const CampaignReport report = run_campaign(s, o);
  ASSERT_EQ(report.end, CampaignEnd::finished) << report.message;
  EXPECT_EQ(report.counts.complete, 6);  // 3 levels of friction.a x 2 tangential models
  const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
  const auto rows = store.ranking(-1);
  ASSERT_EQ(rows.size(), 6u);
  for (const auto& r : rows) {
    EXPECT_EQ(r.criteria_total, 2);  // one target per condition
    EXPECT_TRUE(r.objective);
  }
  const auto means = store.point_measurement_means();
  ASSERT_FALSE(means.empty());
  EXPECT_TRUE(means.front().means.count("slow.walls.floor.mean_force.z"));
  EXPECT_TRUE(means.front().means.count("fast.walls.floor.mean_force.z"));

  // The store's condition_measurements view: every condition's measurements, unprefixed.
  {
    db::Statement q = store.connection().prepare(
        "SELECT condition, count(*), json_extract(condition_values, '$.speed') FROM condition_measurements "
        "WHERE measurement = 'walls.floor.mean_force.z' GROUP BY condition ORDER BY condition");
    ASSERT_TRUE(q.step());
    EXPECT_EQ(q.column_text(0), "fast");
    EXPECT_EQ(q.column_int64(1), 6);  // one per trial
    EXPECT_DOUBLE_EQ(q.column_double(2), 0.6);
    ASSERT_TRUE(q.step());
    EXPECT_EQ(q.column_text(0), "slow");
    EXPECT_FALSE(q.step());
  }
  // analyze: each condition's best point by its own target, the friction the relation gave it there,
  // the line through the two, and the jointly calibrated relation's coefficients.
  const auto relations = analyze_conditions(store);
  ASSERT_EQ(relations.size(), 2u);  // one per combination
  for (const ConditionRelation& r : relations) {
    EXPECT_EQ(r.parameter, "friction");
    EXPECT_EQ(r.of, "speed");
    ASSERT_EQ(r.best.size(), 2u);
    EXPECT_EQ(r.best[0].condition, "slow");
    for (const ConditionBest& b : r.best) {
      // The stored point's coefficient a, put through the relation at the condition's speed.
      double a = 0.0;
      for (const auto& m : means)
        if (m.point_id == b.point_id) a = m.parameters["friction.a"].get<double>();
      EXPECT_NEAR(b.value, a + 0.5 * b.x, 1e-12);
    }
    ASSERT_FALSE(r.fits.empty());
    EXPECT_EQ(r.fits[0].form, "linear");
    ASSERT_TRUE(r.fits[0].fitted);
    EXPECT_EQ(r.fits[0].dof, 0);  // two conditions, two coefficients: through both
    EXPECT_NEAR(r.fits[0].value(0.2), r.best[0].value, 1e-12);
    EXPECT_EQ(r.joint_form, "linear");
    EXPECT_DOUBLE_EQ(r.joint_coefficients.at("b"), 0.5);
  }
  // The report draws them: a section with one plot per combination and parameter.
  const std::string html = report_html(store);
  const auto section = html.find("<h2>Conditions</h2>");
  ASSERT_NE(section, std::string::npos);
  EXPECT_NE(html.find("friction against speed", section), std::string::npos);
  EXPECT_NE(html.find("<svg class=\"plot\"", section), std::string::npos);
}

}  // namespace
}  // namespace demcal::calibration
