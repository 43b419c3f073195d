// A study can use the draft_force scene as a test: it validates (the scene reads with every model
// combination and parameter end), its nested measurements arrive flattened ("Rx.mean"), and the
// criterion block can name them. No DEM run: the result is in the draft scene's output shape.
#include <gtest/gtest.h>

#include "calibration/scoring/measurements.hpp"
#include "calibration/scoring/scoring.hpp"
#include "study_fixture.hpp"

namespace demcal::calibration {
namespace {

nlohmann::json draft_scene() {
  return nlohmann::json::parse(R"({"test": "draft_force",
    "materials": {"soil": {"density": 1400, "young": 1e7, "poisson": 0.3}, "steel": {"density": 7800, "young": 2e11, "poisson": 0.3}},
    "interactions": [{"between": ["soil", "soil"], "restitution": 0.3, "friction": 0.5},
                     {"between": ["soil", "steel"], "restitution": 0.3, "friction": 0.4}],
    "particles": {"material": "soil", "radius": 0.02},
    "tool": {"type": "plow_body", "material": "steel"},
    "depth": 0.27, "speed": 1.0, "threads": 1, "cache": false})");
}

TEST(DraftStudy, CriterionNamesDraftMeasurements) {
  auto s = testing::tiny_study();
  s["tests"] = nlohmann::json::array({draft_scene()});
  s.erase("targets");
  s["criterion"] = {{"forces", {"Rx.mean", "Ry.mean", "Rz.mean"}},
                    {"signs", {1, 1, -1}},
                    {"ranges", {{"upsilon_deg", {10, 28}}, {"psi_deg", {-12, 12}}, {"xi_deg", {-45, 45}}}}};
  EXPECT_EQ(testing::study_errors(s), "");
  const Study study = read_study(s, "study.json");

  // The scene's nested measurements come out flattened with dots.
  const auto values = scene_measurements(nlohmann::json::parse(R"({"test": "draft_force", "status": "complete",
    "measurements": {"Rx": {"mean": 612.71, "std": 40.0, "cv": 0.065, "standard_error": 5.0},
                     "Ry": {"mean": 182.075, "std": 11.6, "cv": 0.064, "standard_error": 2.0},
                     "Rz": {"mean": -125.78, "std": 13.1, "cv": 0.104, "standard_error": 3.0},
                     "upsilon_deg": 16.55, "travel": 1.2, "stopped_on_precision": 1}})"));
  EXPECT_EQ(values.at("Rx.mean"), 612.71);
  EXPECT_EQ(values.at("Rz.cv"), 0.104);
  EXPECT_EQ(values.at("stopped_on_precision"), 1);

  // Seed 001's forces (its Rz a downward magnitude, hence the sign -1) score inside its ranges.
  const PointScores p = score_point(study, {{db::TrialStatus::complete, 1.0, values}});
  ASSERT_EQ(p.scores.size(), 3u);
  EXPECT_EQ(p.scores[0].name, "criterion.upsilon_deg");
  EXPECT_NEAR(*p.scores[0].value, 16.550, 1e-3);
  EXPECT_NEAR(*p.scores[1].value, 11.601, 1e-3);
  EXPECT_NEAR(*p.scores[2].value, 34.637, 1e-3);
  EXPECT_EQ(p.summary.criteria_passed, 3);
}

}  // namespace
}  // namespace demcal::calibration
