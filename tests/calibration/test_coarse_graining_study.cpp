// Coarse graining from a study: a fidelity level that sets a bed scene's "coarse_graining" block is
// checked when the study is read (a bad factor is refused, naming the scene file and the block's
// path), and the level's scene carries the block to the scene table, which applies it.
#include <gtest/gtest.h>

#include <string>

#include "calibration/study/fidelity.hpp"
#include "calibration/study/study.hpp"
#include "kernel/common/input_error.hpp"
#include "kernel/scenes/coarse_graining_scene.hpp"

namespace demcal::calibration {
namespace {

using nlohmann::json;

const std::string kScene = std::string(DEMCAL_SOURCE_DIR) + "/studies/scenes/repose_small.json";

json repose_study(const json& factor) {
  return {{"name", "cg"},
          {"tests", json::array({{{"scene", kScene}}})},
          {"models", {{"normal", {"hertz"}}, {"tangential", {"mindlin"}}, {"rolling", {"constant_torque"}}}},
          {"fidelity",
           {{"levels",
             json::array({{{"name", "reference"}, {"patches", json::array()}},
                          {{"name", "cg_x2"},
                           {"patches", json::array({{{"path", "/coarse_graining"}, {"set", {{"factor", factor}}}}})}}})}}}};
}

TEST(CoarseGrainingStudy, AFidelityLevelSetsTheBlockAndTheSceneTableAppliesIt) {
  const Study s = read_study(repose_study(2), "study.json");
  ASSERT_TRUE(s.fidelity);
  const json scene = apply_level(s.tests[0].scene, s.fidelity->levels[1], s.tests[0].name);
  ASSERT_EQ(scene["coarse_graining"]["factor"], 2);
  const json applied = apply_coarse_graining(scene, kScene).scene;
  EXPECT_EQ(applied["particles"]["radius_range"][0].get<double>(),
            2 * s.tests[0].scene["particles"]["radius_range"][0].get<double>());
}

TEST(CoarseGrainingStudy, ABadFactorInALevelIsRefusedWhenTheStudyIsRead) {
  try {
    read_study(repose_study(-1), "study.json");
    FAIL() << "expected a refusal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(kScene + ": /coarse_graining/factor: must be > 0, got -1"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace demcal::calibration
