// Fidelity levels: reading the "fidelity" block (and its mistakes, with file, JSON path and what
// was expected), applying a level's patches, planning points per level, softening E with the
// restitution kept, and the speed-against-error arithmetic on hand-made trials.
#include <gtest/gtest.h>

#include <cmath>

#include "calibration/analysis/speed_error.hpp"
#include "calibration/study/fidelity.hpp"
#include "calibration/study/plan.hpp"
#include "calibration/study/scene_runner.hpp"
#include "study_fixture.hpp"

namespace demcal::calibration {
namespace {

using nlohmann::json;
using testing::study_errors;
using testing::tiny_study;

json ladder() {
  return json::parse(R"({"levels": [
    {"name": "reference"},
    {"name": "short", "patches": [{"path": "/duration", "set": 0.002}]},
    {"name": "soft", "patches": [{"path": "/materials/glass/young", "multiply": 0.1}]}]})");
}

json ladder_study() {
  json s = tiny_study();
  s["fidelity"] = ladder();
  return s;
}

TEST(FidelityStudy, ReadsLevelsAndPatches) {
  const Study s = read_study(ladder_study(), "study.json");
  ASSERT_TRUE(s.fidelity);
  EXPECT_EQ(s.fidelity->mode, FidelityMode::ladder);
  ASSERT_EQ(s.fidelity->levels.size(), 3u);
  EXPECT_EQ(s.fidelity->levels[1].name, "short");
  ASSERT_EQ(s.fidelity->levels[2].patches.size(), 1u);
  EXPECT_EQ(s.fidelity->levels[2].patches[0].paths, std::vector<std::string>{"/materials/glass/young"});
  EXPECT_DOUBLE_EQ(*s.fidelity->levels[2].patches[0].multiply, 0.1);
  EXPECT_FALSE(s.fidelity->levels[2].patches[0].set);
}

TEST(FidelityStudy, ReadsAScreen) {
  json j = ladder_study();
  j["fidelity"]["mode"] = "screen";
  j["fidelity"]["screen"] = {{"level", "soft"}, {"promote", {{"best", 2}}}};
  const Study s = read_study(j, "study.json");
  EXPECT_EQ(s.fidelity->mode, FidelityMode::screen);
  EXPECT_EQ(s.fidelity->screen_level, 2);
  EXPECT_EQ(s.fidelity->promote_best, 2);
  EXPECT_FALSE(s.fidelity->promote_passing);
}

TEST(FidelityStudy, RefusesANonPositiveFactor) {
  json j = ladder_study();
  j["fidelity"]["levels"][2]["patches"][0]["multiply"] = -2;
  EXPECT_EQ(study_errors(j), "study.json: /fidelity/levels/2/patches/0/multiply: expected a factor > 0, got -2");
}

TEST(FidelityStudy, RefusesMultiplyingWhatIsNotThere) {
  json j = ladder_study();
  j["fidelity"]["levels"][2]["patches"][0]["path"] = "/materials/glass/stiffness";
  EXPECT_EQ(study_errors(j), "study.json: /fidelity/levels/2/patches/0/path: '/materials/glass/stiffness' does not "
                             "exist in the scene; \"multiply\" needs a number there");
}

TEST(FidelityStudy, RefusesAPatchWithBothSetAndMultiply) {
  json j = ladder_study();
  j["fidelity"]["levels"][1]["patches"][0]["multiply"] = 2;
  EXPECT_EQ(study_errors(j),
            "study.json: /fidelity/levels/1/patches/0: expected either \"set\" (a value) or \"multiply\" (a factor), "
            "got both");
}

TEST(FidelityStudy, RefusesAScreenLevelThatDoesNotExist) {
  json j = ladder_study();
  j["fidelity"]["mode"] = "screen";
  j["fidelity"]["screen"] = {{"level", "coarse"}, {"promote", {{"best", 2}}}};
  EXPECT_EQ(study_errors(j), "study.json: /fidelity/screen/level: unknown level 'coarse'; known: reference, short, soft");
}

TEST(FidelityStudy, RefusesALevelWhoseSceneDoesNotRead) {
  json j = ladder_study();
  j["fidelity"]["levels"][1]["patches"][0]["set"] = "fast";
  const std::string e = study_errors(j);
  EXPECT_NE(e.find("study.json: /fidelity/levels/1: the scene at this level does not read: "), std::string::npos) << e;
  EXPECT_NE(e.find("/duration"), std::string::npos) << e;
}

TEST(FidelityStudy, RefusesASingleLevel) {
  json j = ladder_study();
  j["fidelity"]["levels"] = json::array({{{"name", "reference"}}});
  EXPECT_EQ(study_errors(j), "study.json: /fidelity/levels: expected at least two levels (level 0, the reference, and "
                             "a cheaper one), got 1");
}

TEST(FidelityLevels, SetAndMultiplyApplyToTheNamedTestOnly) {
  FidelityLevel level;
  level.name = "coarse";
  level.patches.push_back({{"/a/b", "/c"}, std::nullopt, 3.0, ""});
  level.patches.push_back({{"/d"}, json("x"), std::nullopt, "other"});
  const json scene = {{"a", {{"b", 2.0}}}, {"c", 0.5}};
  const json out = apply_level(scene, level, "t0");
  EXPECT_DOUBLE_EQ(out["a"]["b"].get<double>(), 6.0);
  EXPECT_DOUBLE_EQ(out["c"].get<double>(), 1.5);
  EXPECT_FALSE(out.contains("d"));
  EXPECT_EQ(apply_level(scene, level, "other")["d"], "x");
  EXPECT_THROW(apply_level(json{{"a", {{"b", "s"}}}, {"c", 1}}, level, "t0"), std::invalid_argument);
}

TEST(FidelityPlan, LadderRunsEveryPointAtEveryLevelWithTheSameSeeds) {
  json j = ladder_study();
  j["replicates"] = 2;
  const Study s = read_study(j, "study.json");
  const Plan plan = plan_campaign(s);
  ASSERT_EQ(plan.points.size(), 6u * 3u);
  ASSERT_EQ(plan.trials.size(), 6u * 3u * 2u);
  for (std::size_t i = 0; i < plan.points.size(); ++i) EXPECT_EQ(plan.points[i].fidelity_level, int(i % 3));
  EXPECT_NE(plan.points[0].hash, plan.points[1].hash);
  EXPECT_EQ(plan.points[0].values, plan.points[2].values);
  // Trials 0, 1 are point 0's replicates; 2, 3 point 1's (the same design point at level 1).
  EXPECT_EQ(plan.trials[0].seed, plan.trials[2].seed);
  EXPECT_EQ(plan.trials[1].seed, plan.trials[3].seed);
  EXPECT_NE(plan.trials[0].seed, plan.trials[1].seed);
  EXPECT_NE(plan.trials[0].hash, plan.trials[2].hash);
}

TEST(FidelityPlan, AStudyWithoutLevelsKeepsItsHashes) {
  const Study s = read_study(tiny_study(), "study.json");
  const Plan plan = plan_campaign(s);
  for (const PlannedPoint& p : plan.points) {
    EXPECT_EQ(p.fidelity_level, 0);
    EXPECT_TRUE(p.seed_hash.empty());
  }
  const Plan again = plan_campaign(read_study(ladder_study(), "study.json"));
  EXPECT_NE(plan.points[0].hash, again.points[0].hash);  // the level is part of a fidelity study's points
}

// Two spheres meeting head on at 1 m/s, no gravity: e = relative speed after / before. The time
// step is a tenth of the usual factor: at 0.2 x Rayleigh a contact at E/100 gets ~9 steps (the
// Rayleigh step grows as E^-1/2, the Hertz contact time only as E^-2/5) and the integrator itself
// loses 4 % of e, which is the time step's doing, not the softening's.
double head_on_restitution(double young_factor) {
  json scene = json::parse(R"({"test": "custom", "duration": 0.01, "gravity": [0,0,0], "threads": 1,
    "time_step": {"factor": 0.02},
    "materials": {"glass": {"density": 2500, "young": 5e7, "poisson": 0.25}},
    "interactions": [{"between": ["glass","glass"], "restitution": 0.5, "friction": 0.3}],
    "model": {"normal": "hertz", "tangential": "mindlin", "adhesion": "none", "rolling": "none"},
    "particles": [{"material": "glass", "radius": 0.005, "position": [0,0,0], "velocity": [0.5,0,0]},
                  {"material": "glass", "radius": 0.005, "position": [0.011,0,0], "velocity": [-0.5,0,0]}],
    "walls": []})");
  FidelityLevel soft{"soft", {{{"/materials/glass/young"}, std::nullopt, young_factor, ""}}, json()};
  const json result = run_scene(apply_level(scene, soft, ""), "head_on.json");
  const double v0 = result["particles"][0]["velocity"][0].get<double>();
  const double v1 = result["particles"][1]["velocity"][0].get<double>();
  return (v1 - v0) / 1.0;
}

TEST(FidelityLevels, SofteningYoungsModulusKeepsTheRestitution) {
  const double stiff = head_on_restitution(1.0);
  const double soft = head_on_restitution(0.01);
  EXPECT_NEAR(stiff, 0.5, 0.02);
  EXPECT_NEAR(soft / stiff, 1.0, 0.01) << "e at E: " << stiff << ", at E/100: " << soft;
}

LevelTrial trial(const std::string& point, int level, double wall, double value) {
  LevelTrial t;
  t.point = point;
  t.level = level;
  t.wall_seconds = wall;
  t.particle_steps = 100 * wall;
  t.values["force"] = value;
  return t;
}

TEST(SpeedError, ParetoFrontOfAHandMadeSet) {
  // (wall, error): 3 is dominated by 1, 4 by 2; 0 (free, huge error) stays.
  const std::vector<std::pair<double, double>> ce{{0.1, 0.9}, {1.0, 0.1}, {2.0, 0.0}, {1.5, 0.2}, {3.0, 0.0}};
  EXPECT_EQ(pareto_front(ce), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(cheapest_within(ce, 0.05), 2u);
  EXPECT_EQ(cheapest_within(ce, 0.15), 1u);
  EXPECT_EQ(cheapest_within(ce, 0.0), 2u);
  EXPECT_FALSE(cheapest_within({{1.0, 0.5}}, 0.05));
}

TEST(SpeedError, ErrorIsTheLargestOverPointsOfTheRelativeDifferenceOfMeans) {
  std::vector<LevelTrial> trials{trial("a", 0, 4.0, 10.0), trial("a", 0, 4.0, 12.0),  // mean 11, se 1
                                 trial("b", 0, 4.0, 20.0), trial("b", 0, 4.0, 20.0),  // mean 20, se 0
                                 trial("a", 1, 1.0, 11.33), trial("b", 1, 1.0, 20.2),  // 3 %, 1 %
                                 trial("a", 2, 0.5, 13.2), trial("b", 2, 0.5, 20.0)};  // 20 %, 0 %
  const SpeedErrorAnalysis a = speed_error(trials, {"reference", "half", "quarter"}, 0.05);
  ASSERT_EQ(a.measurements.size(), 1u);
  const MeasurementSpeedError& m = a.measurements[0];
  ASSERT_EQ(m.levels.size(), 3u);
  EXPECT_DOUBLE_EQ(*m.levels[0].error, 0.0);
  EXPECT_NEAR(*m.levels[1].error, 0.33 / 11.0, 1e-12);
  EXPECT_NEAR(*m.levels[2].error, 2.2 / 11.0, 1e-12);
  EXPECT_NEAR(*m.levels[1].reference_noise, 1.0 / 11.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.levels[0].wall_seconds, 4.0);
  EXPECT_DOUBLE_EQ(m.levels[2].particle_steps, 50.0);
  EXPECT_FALSE(m.levels[2].cpu_seconds);
  EXPECT_TRUE(m.levels[0].pareto && m.levels[1].pareto && m.levels[2].pareto);
  EXPECT_EQ(m.cheapest_within, 1);
  EXPECT_EQ(m.levels[1].name, "half");
  EXPECT_EQ(speed_error(trials, {}, 0.25).measurements[0].cheapest_within, 2);
  EXPECT_EQ(speed_error(trials, {}, 0.01).measurements[0].cheapest_within, 0);
}

// Two replicates at each level: Welch's interval of the difference uses the t quantile for the
// degrees of freedom the two spreads give (here equal spreads, so dof = 2: t = 4.303), not 1.96.
TEST(SpeedError, ErrorIntervalIsWelchsTIntervalFromTheReplicates) {
  std::vector<LevelTrial> trials{trial("a", 0, 4.0, 10.0), trial("a", 0, 4.0, 12.0),  // mean 11, se 1
                                 trial("a", 1, 1.0, 11.5), trial("a", 1, 1.0, 13.5)};  // mean 12.5, se 1
  const SpeedErrorAnalysis a = speed_error(trials, {}, 0.05);
  const LevelRow& row = a.measurements[0].levels[1];
  EXPECT_NEAR(*row.error, 1.5 / 11.0, 1e-12);
  const double t = 0.95 / std::sqrt(2 * 0.975 * 0.025);  // the 0.975 quantile at 2 degrees of freedom
  EXPECT_NEAR(*row.error_interval, t * std::sqrt(2.0) / 11.0, 1e-9);
  EXPECT_LT(*row.error, *row.error_interval);  // 13.6 % against +-55 %: not told from noise
  // One replicate at the level: no interval.
  trials.pop_back();
  EXPECT_FALSE(speed_error(trials, {}, 0.05).measurements[0].levels[1].error_interval);
}

TEST(SpeedError, SaysSoWithoutAReference) {
  const SpeedErrorAnalysis a = speed_error({trial("a", 1, 1.0, 1.0)}, {}, 0.05);
  EXPECT_TRUE(a.measurements.empty());
  EXPECT_NE(a.note.find("no complete trial at level 0"), std::string::npos);
}

}  // namespace
}  // namespace demcal::calibration
