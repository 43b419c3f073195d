// The example studies in studies/ read and check as `demcal validate` would (scenes included), so an
// edit to the study or scene keys that breaks one fails here rather than in a user's evening.
#include <gtest/gtest.h>

#include "calibration/study/study.hpp"

namespace demcal::calibration {
namespace {

TEST(ExampleStudies, ReposeNloptIsAnOptimizerStudy) {
  const Study s = load_study(DEMCAL_SOURCE_DIR "/studies/repose_nlopt.json");
  ASSERT_TRUE(s.optimizer);
  EXPECT_EQ(s.optimizer->method, "nlopt:LN_BOBYQA");
  EXPECT_EQ(s.range_parameters().size(), 1u);
  EXPECT_EQ(s.targets.size(), 1u);
}

TEST(ExampleStudies, PlowBodyComparesEveryValidCombination) {
  const Study s = load_study(DEMCAL_SOURCE_DIR "/studies/plow_body_contact_models.json");
  // 3 normal x 4 tangential x 4 adhesion x 3 rolling = 144, of which the combination rule keeps 84
  // (Mindlin tangential models and JKR need the Hertz normal model).
  EXPECT_EQ(s.combinations.size() + s.skipped_combinations.size(), 144u);
  EXPECT_EQ(s.combinations.size(), 84u);
  EXPECT_EQ(s.replicates, 3);
  ASSERT_TRUE(s.criterion);
  EXPECT_EQ(s.criterion->ranges.size(), 3u);
  EXPECT_EQ(s.targets.size(), 3u);
}

}  // namespace
}  // namespace demcal::calibration
