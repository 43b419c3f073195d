// Enumerating studies into points and trials: counts, order, and hashes that identify the same
// point again (resume) and a different one whenever anything that determines it changes.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <utility>

#include "calibration/study/plan.hpp"
#include "study_fixture.hpp"

namespace demcal::calibration {
namespace {

using testing::tiny_study;

TEST(Plan, CombinationsTimesDesignTimesReplicates) {
  auto s = tiny_study();
  s["models"]["rolling"] = {"none", "constant_torque"};
  s["parameters"]["restitution"] = {{"path", "/interactions/0/restitution"}, {"low", 0.3}, {"high", 0.9}};
  s["design"] = {{"type", "full_factorial"}, {"levels", {3, 2}}};
  s["replicates"] = 3;
  const Plan plan = plan_campaign(read_study(s, "study.json"));
  EXPECT_EQ(plan.points.size(), 2u * 2u * 6u);
  EXPECT_EQ(plan.trials.size(), 2u * 2u * 6u * 3u);
  // Combination-major, the design's odometer order inside: last parameter fastest.
  EXPECT_EQ(plan.points[0].models.tangential, "mindlin");
  EXPECT_EQ(plan.points[0].models.rolling, "none");
  EXPECT_DOUBLE_EQ(plan.points[0].values.at("friction"), 0.2);
  EXPECT_DOUBLE_EQ(plan.points[0].values.at("restitution"), 0.3);
  EXPECT_DOUBLE_EQ(plan.points[1].values.at("restitution"), 0.9);
  EXPECT_DOUBLE_EQ(plan.points[2].values.at("friction"), 0.4);
  EXPECT_EQ(plan.points[6].models.rolling, "constant_torque");
  EXPECT_EQ(plan.trials[4].point, 1u);
  EXPECT_EQ(plan.trials[4].replicate, 2);

  std::set<std::string> points, trials;
  std::set<std::int64_t> seeds;
  for (const auto& p : plan.points) points.insert(p.hash);
  for (const auto& t : plan.trials) {
    trials.insert(t.hash);
    seeds.insert(t.seed);
    EXPECT_GE(t.seed, 0);
  }
  EXPECT_EQ(points.size(), plan.points.size());
  EXPECT_EQ(trials.size(), plan.trials.size());
  EXPECT_EQ(seeds.size(), plan.trials.size());
}

TEST(Plan, CommonRandomNumbersGiveReplicateRTheSameSeedAtEveryPointOfACombination) {
  auto s = tiny_study();
  s["models"]["rolling"] = {"none", "constant_torque"};
  s["replicates"] = 2;
  s["common_random_numbers"] = true;
  const Plan plan = plan_campaign(read_study(s, "study.json"));
  std::map<std::pair<std::string, int>, std::set<std::int64_t>> seeds;  // (combination, replicate) -> seeds
  std::set<std::string> trials;
  for (const auto& t : plan.trials) {
    const ModelCombination& m = plan.points[t.point].models;
    seeds[{m.tangential + "/" + m.rolling, t.replicate}].insert(t.seed);
    trials.insert(t.hash);
  }
  ASSERT_EQ(seeds.size(), 8u);  // 2 tangential x 2 rolling models x 2 replicates
  for (const auto& [key, set] : seeds) EXPECT_EQ(set.size(), 1u) << key.first << " replicate " << key.second;
  const auto seed = [&](const char* combination, int replicate) { return *seeds[{combination, replicate}].begin(); };
  EXPECT_NE(seed("mindlin/none", 1), seed("mindlin/none", 2));
  EXPECT_NE(seed("mindlin/none", 1), seed("mindlin/constant_torque", 1));
  EXPECT_EQ(trials.size(), plan.trials.size());  // still one trial per point and replicate

  // Off (a design's default), every trial draws its own seed, and the switch is part of the study.
  s.erase("common_random_numbers");
  const Study own = read_study(s, "study.json");
  EXPECT_FALSE(own.common_random_numbers);
  std::set<std::int64_t> own_seeds;
  for (const auto& t : plan_campaign(own).trials) own_seeds.insert(t.seed);
  EXPECT_EQ(own_seeds.size(), plan.trials.size());
  s["common_random_numbers"] = true;
  EXPECT_NE(read_study(s, "study.json").hash, own.hash);
}

TEST(Plan, SameStudySameHashesAndSceneChangesThem) {
  const Plan a = plan_campaign(read_study(tiny_study(), "study.json"));
  const Plan b = plan_campaign(read_study(tiny_study(), "elsewhere/study.json"));
  ASSERT_EQ(a.trials.size(), b.trials.size());
  for (std::size_t i = 0; i < a.trials.size(); ++i) EXPECT_EQ(a.trials[i].hash, b.trials[i].hash);

  auto s = tiny_study();
  s["tests"][0]["duration"] = 0.005;
  const Plan c = plan_campaign(read_study(s, "study.json"));
  EXPECT_NE(a.points[0].hash, c.points[0].hash);
}

TEST(Plan, FixedParametersGiveOnePointPerCombination) {
  auto s = tiny_study();
  s["parameters"]["friction"] = {{"path", "/interactions/0/friction"}, {"value", 0.4}};
  s.erase("design");
  const Plan plan = plan_campaign(read_study(s, "study.json"));
  ASSERT_EQ(plan.points.size(), 2u);
  EXPECT_DOUBLE_EQ(plan.points[1].values.at("friction"), 0.4);
  EXPECT_DOUBLE_EQ(plan.points[1].values.at("restitution"), 0.5);
}

TEST(Plan, DesignSizes) {
  auto s = tiny_study();
  s["design"] = {{"type", "lhs"}, {"points", 7}, {"seed", 3}};
  EXPECT_EQ(plan_campaign(read_study(s, "study.json")).points.size(), 14u);
  s["design"] = {{"type", "sobol"}, {"points", 8}};
  EXPECT_EQ(plan_campaign(read_study(s, "study.json")).points.size(), 16u);
  s["design"] = {{"type", "list"}, {"points", {{{"friction", 0.25}}, {{"friction", 0.5}}, {{"friction", 0.6}}}}};
  const Plan list = plan_campaign(read_study(s, "study.json"));
  ASSERT_EQ(list.points.size(), 6u);
  EXPECT_DOUBLE_EQ(list.points[1].values.at("friction"), 0.5);
  s["design"] = {{"type", "ccd"}, {"center_points", 2}};
  EXPECT_EQ(plan_campaign(read_study(s, "study.json")).points.size(), 2u * (2u + 2u + 2u));
}

TEST(Plan, LogRangesSpreadInDecades) {
  auto s = tiny_study();
  s["parameters"]["stiffness"] = {{"path", "/interactions/0/normal_stiffness"}, {"low", 1e3}, {"high", 1e5},
                                  {"scale", "log"}};
  s["models"]["normal"] = {"linear_spring_dashpot"};
  s["models"]["tangential"] = {"linear_spring_coulomb"};
  s["design"] = {{"type", "full_factorial"}, {"levels", {1, 3}}};
  const Plan plan = plan_campaign(read_study(s, "study.json"));
  ASSERT_EQ(plan.points.size(), 3u);
  EXPECT_NEAR(plan.points[1].values.at("stiffness"), 1e4, 1e-6);
}

}  // namespace
}  // namespace demcal::calibration
