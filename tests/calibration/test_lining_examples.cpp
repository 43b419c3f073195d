// The lining examples say what they are: the twin studies identify the gravel's mu and epsilon of
// the twin scene from targets that scene computes at mu = 0.5, epsilon = 0.6. The cheap claims are
// checked here (the studies' wiring, and one run of the twin scene against its targets file); the
// long ones (the Ceres and grid identifications, the load margin, the seed 002 scene) by
// bench/lining_examples.py, and the numbers in the twin scene's comment by ExampleComments.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "calibration/study/displacement_csv.hpp"
#include "calibration/study/study.hpp"
#include "kernel/scenes/example_record.hpp"
#include "kernel/scenes/scene_table.hpp"

namespace demcal::calibration {
namespace {

using nlohmann::json;

const std::string kStudies = DEMCAL_SOURCE_DIR "/studies/";
const std::string kTwinScene = kStudies + "scenes/lining_twin_small.json";
const std::string kTwinTargets = kStudies + "lining_twin_targets.csv";

json read_json(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

TEST(LiningExamples, TwinStudiesFitTheTwinScenesGravelToItsTargets) {
  const json scene = read_json(kTwinScene);
  // The truth the targets file, the studies' comments and docs/lining.md state.
  EXPECT_EQ(scene["interactions"][0]["between"], json({"gravel", "gravel"}));
  EXPECT_EQ(scene["interactions"][0]["friction"], 0.5);
  EXPECT_EQ(scene["interactions"][0]["rolling_friction"], 0.6);
  EXPECT_EQ(scene["output"]["csv"], "lining_twin_targets.csv");
  for (const char* name : {"lining_twin_ceres.json", "lining_twin_grid.json"}) {
    SCOPED_TRACE(name);
    const Study s = load_study(kStudies + name);
    ASSERT_EQ(s.json["tests"].size(), 1u);
    EXPECT_EQ(s.json["tests"][0]["scene"], "scenes/lining_twin_small.json");
    std::map<std::string, std::vector<std::string>> paths;
    for (const Parameter* p : s.range_parameters()) paths[p->name] = p->paths;
    const std::map<std::string, std::vector<std::string>> expected{
        {"mu", {"/interactions/0/friction"}}, {"epsilon", {"/interactions/0/rolling_friction"}}};
    EXPECT_EQ(paths, expected);
    EXPECT_EQ(s.targets.size(), 24u);  // 12 markers, dx and dy
  }
}

TEST(LiningExamples, TwinTargetsAreWhatTheTwinSceneComputesAtTheTruth) {
  const json scene = read_json(kTwinScene);
  const json result = run_scene_file(example_run_input(scene), kTwinScene);
  ASSERT_EQ(result["status"], "complete") << result.value("reason", std::string());
  std::map<int, MarkerDisplacement> targets;
  for (const MarkerDisplacement& m : read_marker_csv(kTwinTargets)) targets[m.marker] = m;
  ASSERT_EQ(targets.size(), 12u);
  const json& markers = result["measurements"]["markers"];
  // 1e-6 m: the file holds 10 significant digits of this deterministic run (thread count included),
  // so anything above rounding means the scene or the kernel changed and the targets are stale;
  // the studies' tolerance is 5e-4 m.
  for (const auto& [k, m] : targets) {
    const json& got = markers[std::to_string(k)];
    EXPECT_NEAR(got["dx"].get<double>(), m.dx, 1e-6) << "marker " << k << " dx" << "; regenerate the targets and the "
                                                     << "figures: bench/lining_examples.py --write-targets";
    EXPECT_NEAR(got["dy"].get<double>(), m.dy, 1e-6) << "marker " << k << " dy";
  }
}

}  // namespace
}  // namespace demcal::calibration
